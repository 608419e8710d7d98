// The shared time cursor of the interactive report: one time (s of crash) that the slider, every
// plot and the 3-D viewer follow. Whoever moves it (slider, plot click, play) calls set(); every
// listener, the mover included, is told, so all views always show the same instant.
(function () {
  "use strict";
  const data = JSON.parse(document.getElementById("seatsim-data").textContent);
  const listeners = [];
  const times = data.snapshot_times;
  const cursor = {
    data: data,
    t: times.length ? times[0] : 0,
    on(fn) { listeners.push(fn); fn(cursor.t); },
    set(t) {
      const lo = data.t_start, hi = data.t_end;
      cursor.t = Math.min(hi, Math.max(lo, t));
      for (const fn of listeners) fn(cursor.t);
    },
    // The snapshot (= frame_NNNN.png, = glb key) nearest t.
    frame(t) {
      let best = 0;
      for (let i = 1; i < times.length; ++i) if (Math.abs(times[i] - t) < Math.abs(times[best] - t)) best = i;
      return best;
    },
  };
  window.SeatsimCursor = cursor;
})();
