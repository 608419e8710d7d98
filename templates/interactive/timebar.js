// The time bar: the slider that IS the shared cursor, its read-out (time and frame), a play
// button and the global test/simulation toggles. Shown only with JavaScript (hidden in the HTML).
(function () {
  "use strict";
  const cursor = window.SeatsimCursor;
  const data = cursor.data;
  const bar = document.getElementById("timebar");
  const slider = document.getElementById("time-slider");
  const readout = document.getElementById("time-readout");
  const steps = 1000;
  bar.hidden = false;
  const toT = (v) => data.t_start + (data.t_end - data.t_start) * v / steps;
  const toV = (t) => Math.round((t - data.t_start) / Math.max(1e-12, data.t_end - data.t_start) * steps);
  slider.max = String(steps);
  slider.addEventListener("input", () => cursor.set(toT(Number(slider.value))));
  cursor.on((t) => {
    slider.value = String(toV(t));
    const f = cursor.frame(t);
    readout.textContent = "t = " + (t * 1000).toFixed(1) + " ms · frame " + f + " of " + Math.max(0, data.snapshot_times.length - 1);
    readout.dataset.time = String(t);
    readout.dataset.frame = String(f);
  });

  let playing = null;
  const play = document.getElementById("time-play");
  play.addEventListener("click", () => {
    if (playing) { cancelAnimationFrame(playing); playing = null; play.textContent = "Play"; return; }
    play.textContent = "Pause";
    let last = performance.now();
    if (cursor.t >= data.t_end) cursor.set(data.t_start);
    const step = (now) => {
      // The whole run in about 5 s, whatever its length (crashes last 0.1-0.3 s).
      cursor.set(cursor.t + (now - last) / 5000 * (data.t_end - data.t_start));
      last = now;
      if (cursor.t >= data.t_end) { playing = null; play.textContent = "Play"; return; }
      playing = requestAnimationFrame(step);
    };
    playing = requestAnimationFrame(step);
  });

  // Test/simulation toggles only when some plot has a test curve.
  const hasTest = data.plots.some((p) => p.series.some((s) => s.role === "test"));
  document.getElementById("role-toggles").hidden = !hasTest;
  for (const box of document.querySelectorAll("#role-toggles input")) {
    box.addEventListener("change", () => {
      document.body.classList.toggle("hide-" + box.dataset.role, !box.checked);
      window.dispatchEvent(new Event("seatsim-roles"));
    });
  }
})();
