// Drives headless Chromium (puppeteer-core, tools/js) through an interactive report.html opened
// from disk, for tests/samples/interactive_report_test.cpp, and prints what it saw as JSON:
//   node interactive_report_check.mjs NODE_MODULES REPORT_HTML SCREENSHOT_PNG [CHROMIUM]
// The C++ test judges; this script only looks, moves the time slider and clicks a plot.
import { createRequire } from "node:module";
import { pathToFileURL } from "node:url";

const [modules, html, shot, chromium = "/usr/bin/chromium"] = process.argv.slice(2);
const puppeteer = createRequire(modules + "/")("puppeteer-core");

const seen = { requests: [], console_errors: [] };
// SwiftShader: software WebGL, so that the 3-D viewer draws without a GPU.
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--window-size=1400,2000"],
  defaultViewport: { width: 1400, height: 2000 },
});
try {
  const page = await browser.newPage();
  page.on("request", (r) => seen.requests.push(r.url()));
  page.on("console", (m) => { if (m.type() === "error") seen.console_errors.push(m.text()); });
  page.on("pageerror", (e) => seen.console_errors.push(String(e)));
  await page.goto(pathToFileURL(html).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.SeatsimViewer && (SeatsimViewer.loaded || SeatsimViewer.error), { timeout: 60000 });

  seen.page = await page.evaluate(() => ({
    plots: document.querySelectorAll(".iplot svg").length,
    plot_titles: [...document.querySelectorAll(".iplot-title")].map((t) => t.textContent),
    axis_labels: [...document.querySelectorAll(".iplot-label")].map((t) => t.textContent),
    test_curves: document.querySelectorAll(".iplot path.role-test").length,
    static_images_hidden: [...document.querySelectorAll("figure.plot")].filter((f) => f.querySelector(".iplot")).every((f) => getComputedStyle(f.querySelector("img")).display === "none"),
    viewer_loaded: SeatsimViewer.loaded,
    viewer_error: SeatsimViewer.error,
    t_start: SeatsimCursor.data.t_start,
    t_end: SeatsimCursor.data.t_end,
    snapshots: SeatsimCursor.data.snapshot_times.length,
  }));

  // The slider to 60 % of its range: every plot's cursor and the viewer follow.
  seen.after_slider = await page.evaluate(() => {
    const s = document.getElementById("time-slider");
    s.value = String(Math.round(0.6 * Number(s.max)));
    s.dispatchEvent(new Event("input", { bubbles: true }));
    const r = document.getElementById("time-readout");
    return {
      slider: Number(s.value) / Number(s.max),
      time: Number(r.dataset.time),
      frame: Number(r.dataset.frame),
      readout: r.textContent,
      plot_cursor_s: SeatsimPlots.map((p) => Number(p.cursorLine.dataset.x) * p.spec.x_to_s),
      viewer_time: SeatsimViewer.time,
    };
  });

  // Viewer canvas: the spread of its pixel values (0 for a blank canvas).
  seen.viewer_pixel_stddev = await page.evaluate(() => {
    const c = document.getElementById("viewer-canvas");
    if (!SeatsimViewer.loaded) return 0;
    const copy = document.createElement("canvas");
    copy.width = c.width; copy.height = c.height;
    const g = copy.getContext("2d");
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, copy.width, copy.height).data;
    let n = 0, sum = 0, sum2 = 0;
    for (let i = 0; i < px.length; i += 4) { const v = (px[i] + px[i + 1] + px[i + 2]) / 3; sum += v; sum2 += v * v; ++n; }
    return Math.sqrt(Math.max(0, sum2 / n - (sum / n) ** 2));
  });

  // A click at 25 % across the first plot's axes moves the shared cursor (and the slider) there.
  const svg = await page.$(".iplot svg");
  await svg.scrollIntoView();
  const box = await svg.boundingBox();
  await page.mouse.click(box.x + box.width * (70 + 0.25 * (720 - 86)) / 720, box.y + box.height * 0.5);
  seen.after_click = await page.evaluate(() => ({
    slider: Number(document.getElementById("time-slider").value) / Number(document.getElementById("time-slider").max),
    time: SeatsimCursor.t,
    first_plot_x: SeatsimPlots[0].view,
    readout: SeatsimPlots[0].readout.textContent,
  }));

  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: shot });

  // Without JavaScript the page is the static report: SVG images shown, no dead slider or viewer.
  const plain = await browser.newPage();
  await plain.setJavaScriptEnabled(false);
  await plain.goto(pathToFileURL(html).href, { waitUntil: "load" });
  seen.without_js = await plain.evaluate(() => ({
    static_images_shown: [...document.querySelectorAll("figure.plot img")].filter((i) => getComputedStyle(i).display !== "none").length,
    timebar_shown: getComputedStyle(document.getElementById("timebar")).display !== "none",
    viewer_shown: getComputedStyle(document.getElementById("viewer")).display !== "none",
  }));
} finally {
  await browser.close();
}
process.stdout.write(JSON.stringify(seen) + "\n");
