// Interactive time-history plots: each static SVG figure with data in #seatsim-data is replaced
// (the <img> hidden, kept for print and for browsers without JavaScript) by an SVG drawn here,
// with real <text> so that the page's search finds titles, labels and legends.
// Wheel: zoom time about the pointer; drag: pan; double-click: whole run; click: move the shared
// cursor; hover: values of every shown curve at the pointer. Legend entries toggle their curve.
(function () {
  "use strict";
  const cursor = window.SeatsimCursor;
  const NS = "http://www.w3.org/2000/svg";
  const W = 720, H = 330, L = 70, R = 16, T = 28, B = 44;  // viewBox and margins (px)

  function el(name, attrs, parent, text) {
    const e = document.createElementNS(NS, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  // About six round tick values over [lo, hi] (1, 2, 5 × 10^n steps).
  function ticks(lo, hi) {
    const span = hi - lo || 1;
    const raw = span / 6, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw);
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return out;
  }
  const fmt = (v) => (Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(2) : +v.toPrecision(4) + "");

  // Linear interpolation of a series at x (null outside it or in a gap).
  function valueAt(s, x) {
    const xs = s.x;
    if (!xs.length || x < xs[0] || x > xs[xs.length - 1]) return null;
    let lo = 0, hi = xs.length - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (xs[m] <= x) lo = m; else hi = m; }
    const a = s.y[lo], b = s.y[hi];
    if (a === null || b === null) return null;
    const f = xs[hi] === xs[lo] ? 0 : (x - xs[lo]) / (xs[hi] - xs[lo]);
    return a + f * (b - a);
  }

  function Plot(spec, figure) {
    this.spec = spec;
    this.hidden = spec.series.map(() => false);
    const all = spec.series.flatMap((s) => s.x);
    this.full = [Math.min(...all), Math.max(...all)];
    this.view = this.full.slice();
    const box = document.createElement("div");
    box.className = "iplot";
    figure.insertBefore(box, figure.firstChild);
    const img = figure.querySelector("img");
    if (img) img.hidden = true;
    this.svg = el("svg", { viewBox: "0 0 " + W + " " + H, class: "iplot-svg", role: "img", "aria-label": spec.title }, box);
    this.readout = document.createElement("div");
    this.readout.className = "iplot-readout";
    box.appendChild(this.readout);
    this.legend = document.createElement("ul");
    this.legend.className = "iplot-legend";
    box.appendChild(this.legend);
    spec.series.forEach((s, i) => {
      if (!s.label) return;
      const li = document.createElement("li");
      li.className = "role-" + s.role;
      li.innerHTML = '<span class="swatch"></span>';
      li.firstChild.style.borderTop = "3px " + s.dash + " " + s.color;
      li.appendChild(document.createTextNode(s.label));
      li.title = "Show or hide this curve";
      li.addEventListener("click", () => { this.hidden[i] = !this.hidden[i]; li.classList.toggle("off", this.hidden[i]); this.draw(); });
      this.legend.appendChild(li);
    });
    this.bind();
    this.draw();
    cursor.on((t) => this.moveCursor(t));
    window.addEventListener("seatsim-roles", () => this.draw());
  }

  Plot.prototype.shown = function (i) {
    const role = this.spec.series[i].role;
    return !this.hidden[i] && !document.body.classList.contains("hide-" + role);
  };
  Plot.prototype.X = function (x) { return L + (x - this.view[0]) / (this.view[1] - this.view[0]) * (W - L - R); };
  Plot.prototype.invX = function (px) { return this.view[0] + (px - L) / (W - L - R) * (this.view[1] - this.view[0]); };
  Plot.prototype.Y = function (y) { return T + (this.yr[1] - y) / (this.yr[1] - this.yr[0]) * (H - T - B); };

  // The y range of the shown curves within the time window, zero included like the static plot.
  Plot.prototype.yRange = function () {
    let lo = this.spec.include_zero ? 0 : Infinity, hi = this.spec.include_zero ? 0 : -Infinity;
    this.spec.series.forEach((s, i) => {
      if (!this.shown(i)) return;
      s.x.forEach((x, k) => { const y = s.y[k]; if (y !== null && x >= this.view[0] && x <= this.view[1]) { lo = Math.min(lo, y); hi = Math.max(hi, y); } });
    });
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-12) { hi += 1; lo -= 1; }
    const pad = 0.05 * (hi - lo);
    return [lo - pad, hi + pad];
  };

  Plot.prototype.draw = function () {
    const svg = this.svg, spec = this.spec;
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    this.yr = this.yRange();
    const clipId = "clip-" + spec.figure;
    el("rect", { x: L, y: T, width: W - L - R, height: H - T - B }, el("clipPath", { id: clipId }, el("defs", {}, svg)));
    el("rect", { x: L, y: T, width: W - L - R, height: H - T - B, class: "iplot-frame" }, svg);
    el("text", { x: W / 2, y: 17, class: "iplot-title", "text-anchor": "middle" }, svg, spec.title);
    for (const v of ticks(this.view[0], this.view[1])) {
      el("line", { x1: this.X(v), x2: this.X(v), y1: T, y2: H - B, class: "iplot-grid" }, svg);
      el("text", { x: this.X(v), y: H - B + 15, "text-anchor": "middle", class: "iplot-tick" }, svg, fmt(v));
    }
    for (const v of ticks(this.yr[0], this.yr[1])) {
      el("line", { x1: L, x2: W - R, y1: this.Y(v), y2: this.Y(v), class: v === 0 ? "iplot-zero" : "iplot-grid" }, svg);
      el("text", { x: L - 6, y: this.Y(v) + 4, "text-anchor": "end", class: "iplot-tick" }, svg, fmt(v));
    }
    el("text", { x: (L + W - R) / 2, y: H - 8, "text-anchor": "middle", class: "iplot-label" }, svg, spec.x_label);
    el("text", { x: 16, y: (T + H - B) / 2, "text-anchor": "middle", class: "iplot-label",
                 transform: "rotate(-90 16 " + (T + H - B) / 2 + ")" }, svg, spec.y_label);
    const g = el("g", { "clip-path": "url(#" + clipId + ")" }, svg);
    spec.series.forEach((s, i) => {
      if (!this.shown(i)) return;
      let d = "", pen = false;
      s.x.forEach((x, k) => {
        if (s.y[k] === null) { pen = false; return; }
        d += (pen ? "L" : "M") + this.X(x).toFixed(1) + " " + this.Y(s.y[k]).toFixed(1);
        pen = true;
      });
      const dash = s.dash === "dashed" ? "6 4" : s.dash === "dotted" ? "1.5 3" : "none";
      el("path", { d: d + (s.filled ? "Z" : ""), stroke: s.color, fill: s.filled ? s.color : "none", "fill-opacity": s.filled ? 0.15 : 0,
                   "stroke-dasharray": dash, "stroke-width": s.filled ? 0.8 : 1.6, class: "series role-" + s.role }, g);
    });
    this.cursorLine = el("line", { y1: T, y2: H - B, class: "iplot-cursor" }, svg);
    this.hoverLine = el("line", { y1: T, y2: H - B, class: "iplot-hover", visibility: "hidden" }, svg);
    this.moveCursor(cursor.t);
  };

  // The values of every shown, labelled curve at x (plot units), as "label: value" lines.
  Plot.prototype.values = function (x) {
    const rows = [];
    this.spec.series.forEach((s, i) => {
      if (!s.label || !this.shown(i)) return;
      const v = valueAt(s, x);
      rows.push(s.label + ": " + (v === null ? "—" : fmt(v)));
    });
    return rows;
  };

  Plot.prototype.showValues = function (x, what) {
    this.readout.textContent = what + " " + fmt(x) + " " + this.spec.x_unit + " — " + this.values(x).join(" · ");
  };

  Plot.prototype.moveCursor = function (t) {
    const x = t / this.spec.x_to_s;
    const px = this.X(x);
    this.cursorLine.setAttribute("x1", px);
    this.cursorLine.setAttribute("x2", px);
    this.cursorLine.setAttribute("visibility", x >= this.view[0] && x <= this.view[1] ? "visible" : "hidden");
    this.cursorLine.dataset.x = String(x);
    if (!this.hovering) this.showValues(x, "cursor at");
  };

  // Pointer position in viewBox units.
  Plot.prototype.pointer = function (ev) {
    const r = this.svg.getBoundingClientRect();
    return (ev.clientX - r.left) / r.width * W;
  };

  Plot.prototype.bind = function () {
    const svg = this.svg;
    let drag = null;
    svg.addEventListener("wheel", (ev) => {
      ev.preventDefault();
      const x = this.invX(this.pointer(ev)), f = ev.deltaY > 0 ? 1.25 : 0.8;
      const lo = x - (x - this.view[0]) * f, hi = x + (this.view[1] - x) * f;
      this.view = [Math.max(this.full[0], lo), Math.min(this.full[1], hi)];
      this.draw();
    }, { passive: false });
    svg.addEventListener("pointerdown", (ev) => { drag = { px: this.pointer(ev), view: this.view.slice(), moved: false }; svg.setPointerCapture(ev.pointerId); });
    svg.addEventListener("pointermove", (ev) => {
      const px = this.pointer(ev);
      if (drag) {
        const dx = (px - drag.px) / (W - L - R) * (drag.view[1] - drag.view[0]);
        if (Math.abs(px - drag.px) > 3) drag.moved = true;
        if (drag.moved) {
          const span = drag.view[1] - drag.view[0];
          const lo = Math.min(Math.max(this.full[0], drag.view[0] - dx), this.full[1] - span);
          this.view = [lo, lo + span];
          this.draw();
        }
        return;
      }
      this.hovering = true;
      this.hoverLine.setAttribute("x1", px);
      this.hoverLine.setAttribute("x2", px);
      this.hoverLine.setAttribute("visibility", px >= L && px <= W - R ? "visible" : "hidden");
      this.showValues(this.invX(px), "at");
    });
    svg.addEventListener("pointerup", (ev) => {
      if (drag && !drag.moved) cursor.set(this.invX(this.pointer(ev)) * this.spec.x_to_s);
      drag = null;
    });
    svg.addEventListener("pointerleave", () => { this.hovering = false; this.hoverLine.setAttribute("visibility", "hidden"); this.moveCursor(cursor.t); });
    svg.addEventListener("dblclick", () => { this.view = this.full.slice(); this.draw(); });
  };

  window.SeatsimPlots = cursor.data.plots
    .map((spec) => ({ spec, figure: document.getElementById(spec.figure) }))
    .filter((p) => p.figure)
    .map((p) => new Plot(p.spec, p.figure));
})();
