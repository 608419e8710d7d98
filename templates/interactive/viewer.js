// The 3-D viewer: the run's animation.glb (embedded as base64 by report_assets/animation_glb.js,
// because a page opened from a file may not fetch() its neighbours) drawn by three.js, posed at
// the shared cursor. glTF is Y-up and its key times are crash times × time_scale
// (output.animation_time_scale), so the cursor time t shows the glb at t × time_scale.
(function () {
  "use strict";
  const cursor = window.SeatsimCursor;
  const data = cursor.data;
  const box = document.getElementById("viewer");
  const status = document.getElementById("viewer-status");
  if (!box) return;
  const state = { loaded: false, time: null, error: "" };
  window.SeatsimViewer = state;
  box.hidden = false;

  function fail(why) {
    state.error = why;
    status.textContent = "3-D viewer unavailable: " + why + ". The frames below show the run.";
  }
  if (!data.animation) return fail("there is no animation.glb beside this report (output.animation: false, or a comparison of two runs)");
  if (!window.THREE || !THREE.GLTFLoader || !THREE.OrbitControls) return fail("three.js is missing from report_assets/");
  if (!window.SEATSIM_ANIMATION_GLB) return fail("report_assets/animation_glb.js is missing");

  const canvas = document.getElementById("viewer-canvas");
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    return fail("this browser gives no WebGL");
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f6f8);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 0.9));
  const sun = new THREE.DirectionalLight(0xffffff, 0.8);
  sun.position.set(3, 5, 4);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
  const controls = new THREE.OrbitControls(camera, canvas);
  let mixer = null;

  function draw() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
    renderer.render(scene, camera);
  }
  controls.addEventListener("change", draw);
  window.addEventListener("resize", draw);

  // Frames the model at t = 0 from the front-left, above, like render/'s oblique view.
  function frameModel(root) {
    const b = new THREE.Box3().setFromObject(root);
    const c = b.getCenter(new THREE.Vector3()), size = b.getSize(new THREE.Vector3()).length();
    controls.target.copy(c);
    camera.position.copy(c).add(new THREE.Vector3(0.9, 0.5, 0.9).multiplyScalar(size));
    camera.near = size / 100;
    camera.far = size * 20;
    camera.updateProjectionMatrix();
    controls.update();
  }

  const bytes = Uint8Array.from(atob(window.SEATSIM_ANIMATION_GLB), (ch) => ch.charCodeAt(0));
  new THREE.GLTFLoader().parse(bytes.buffer, "", (gltf) => {
    scene.add(gltf.scene);
    mixer = new THREE.AnimationMixer(gltf.scene);
    for (const clip of gltf.animations) {
      // Played once and held, so that the last key stays shown at the end (a loop would wrap to 0).
      const action = mixer.clipAction(clip);
      action.setLoop(THREE.LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
    }
    mixer.setTime(0);
    frameModel(gltf.scene);
    state.loaded = true;
    status.textContent = "Drag to turn, wheel to zoom, right-drag to pan. The time slider above poses the model.";
    cursor.on((t) => {
      mixer.setTime(t * data.time_scale);
      state.time = t;
      draw();
    });
  }, (err) => fail("animation.glb could not be read (" + (err && err.message ? err.message : err) + ")"));
})();
