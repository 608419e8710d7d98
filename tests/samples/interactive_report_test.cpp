// The interactive report.html (issue 20 item 1) of a real run with a test overlaid
// (samples/test-comparison-ford-sled), opened from disk in headless Chromium by puppeteer-core
// (tests/samples/interactive_report_check.mjs): the plots and the 3-D viewer are there, moving
// the time slider moves every plot's cursor, the frame read-out and the viewer's pose time,
// clicking a plot moves the slider, the page and the viewer are not blank, nothing is logged as
// an error, nothing is requested but the report's own files, and without JavaScript the page is
// the static report. Skipped when Chromium, Node.js or puppeteer-core (installed into the build
// by npm ci) is missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "fe_run_util.h"
#include "page_image.h"
#include "report/test_files.h"

namespace fe_samples {
namespace {

namespace fs = std::filesystem;

constexpr const char* kChromium = "/usr/bin/chromium";

// Why the browser check cannot run here; empty when it can.
std::string missing_tool() {
  std::error_code ec;
  if (!fs::exists(kChromium, ec)) return std::string(kChromium) + " is not installed (scripts/install-deps.sh)";
  if (!fs::exists(SEATSIM_NODE, ec)) return "node is not installed";
  if (!fs::exists(fs::path(SEATSIM_JS_MODULES) / "puppeteer-core", ec)) return "puppeteer-core is not in " SEATSIM_JS_MODULES " (npm ci)";
  return "";
}

// Standard deviation of a grey image's pixels: 0 for a blank page.
double pixel_stddev(const report_samples::GrayImage& img) {
  double sum = 0.0, sum2 = 0.0;
  for (uint8_t v : img.pixels) sum += v, sum2 += double(v) * v;
  const double n = double(img.pixels.size());
  return n > 0 ? std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) : 0.0;
}

class InteractiveReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new Shared;
    Shared& s = *shared_;
    s.dir = fs::temp_directory_path() / ("seatsim_interactive_report_" + std::to_string(getpid()));
    fs::remove_all(s.dir);
    s.run = run_seatsim("--quiet run " + quoted(sample_deck("test-comparison-ford-sled")) + " -o " + quoted(s.dir.string()));
    if (!missing_tool().empty() || s.run.exit_code > 1) return;
    const std::string script = std::string(SEATSIM_SOURCE_DIR) + "/tests/samples/interactive_report_check.mjs";
    const CommandResult r = test_command::run_command(quoted(SEATSIM_NODE) + " " + quoted(script) + " " + quoted(SEATSIM_JS_MODULES) + " " +
                                                      quoted((s.dir / "report.html").string()) + " " +
                                                      quoted((s.dir / "screenshot.png").string()) + " " + kChromium + " 2>&1");
    const size_t json_at = r.output.rfind("\n{");
    s.seen = nlohmann::json::parse(r.output.substr(json_at == std::string::npos ? 0 : json_at + 1), nullptr, false);
    if (s.seen.is_discarded()) ADD_FAILURE() << "the browser check printed no JSON:\n" << r.output;
  }
  static void TearDownTestSuite() {
    if (!std::getenv("SEATSIM_KEEP_TEST_OUTPUT")) fs::remove_all(shared_->dir);
    delete shared_;
  }
  void SetUp() override {
    const std::string missing = missing_tool();
    if (!missing.empty()) GTEST_SKIP() << missing;
    // 0 pass, 1 fail (the sample's synthetic test may fail a criterion): both write the report.
    ASSERT_LE(shared_->run.exit_code, 1) << shared_->run.output;
    ASSERT_TRUE(shared_->seen.is_object());
  }
  // The run and what the browser saw, shared by the tests (one run, one browser session).
  struct Shared {
    fs::path dir;
    CommandResult run;
    nlohmann::json seen;
  };
  static Shared* shared_;
};
InteractiveReport::Shared* InteractiveReport::shared_ = nullptr;

TEST_F(InteractiveReport, FindsThePlotsWithTheirLabelsAndTheViewer) {
  const nlohmann::json& p = shared_->seen["page"];
  EXPECT_GE(p["plots"].get<int>(), 5);
  EXPECT_GT(p["test_curves"].get<int>(), 0) << "the test overlay's curves are drawn";
  EXPECT_TRUE(p["static_images_hidden"].get<bool>());
  bool time_axis = false;
  for (const auto& l : p["axis_labels"]) time_axis |= l.get<std::string>() == "Time [ms]";
  EXPECT_TRUE(time_axis) << p["axis_labels"].dump();
  EXPECT_TRUE(p["viewer_loaded"].get<bool>()) << p["viewer_error"];
  EXPECT_GT(p["snapshots"].get<int>(), 10);
  EXPECT_GT(shared_->seen["viewer_pixel_stddev"].get<double>(), 5.0) << "the 3-D viewer is blank";
}

TEST_F(InteractiveReport, TheSliderMovesEveryCursorTheFrameAndThePose) {
  const nlohmann::json& p = shared_->seen["page"];
  const nlohmann::json& a = shared_->seen["after_slider"];
  const double t0 = p["t_start"], t1 = p["t_end"];
  const double expected = t0 + 0.6 * (t1 - t0);
  EXPECT_NEAR(a["time"].get<double>(), expected, 1e-9);
  for (const auto& x : a["plot_cursor_s"]) EXPECT_NEAR(x.get<double>(), expected, 1e-9);
  EXPECT_NEAR(a["viewer_time"].get<double>(), expected, 1e-9);
  // Snapshots every print_interval (5 ms) from t0: the frame nearest 60 % of the run.
  const int frames = p["snapshots"].get<int>() - 1;
  EXPECT_NEAR(a["frame"].get<int>(), 0.6 * frames, 1.0);
  EXPECT_NE(a["readout"].get<std::string>().find("ms · frame " + std::to_string(a["frame"].get<int>())), std::string::npos) << a["readout"];
}

TEST_F(InteractiveReport, ClickingAPlotMovesTheSlider) {
  const nlohmann::json& c = shared_->seen["after_click"];
  EXPECT_NEAR(c["slider"].get<double>(), 0.25, 0.02) << c.dump();
  // The pointer is still over the plot: the read-out shows the values there.
  EXPECT_NE(c["readout"].get<std::string>().find(" ms — "), std::string::npos) << c["readout"];
}

TEST_F(InteractiveReport, NoConsoleErrorsAndNoRequestsButItsOwnFiles) {
  EXPECT_TRUE(shared_->seen["console_errors"].empty()) << shared_->seen["console_errors"].dump(1);
  const std::string own = "file://" + shared_->dir.string() + "/";
  for (const auto& u : shared_->seen["requests"]) {
    const std::string url = u.get<std::string>();
    const bool in_page = url.rfind("data:", 0) == 0 || url.rfind("blob:", 0) == 0;
    EXPECT_TRUE(in_page || url.rfind(own, 0) == 0) << url;
  }
}

TEST_F(InteractiveReport, WithoutJavaScriptItIsTheStaticReport) {
  const nlohmann::json& w = shared_->seen["without_js"];
  EXPECT_GE(w["static_images_shown"].get<int>(), shared_->seen["page"]["plots"].get<int>());
  EXPECT_FALSE(w["timebar_shown"].get<bool>());
  EXPECT_FALSE(w["viewer_shown"].get<bool>());
}

TEST_F(InteractiveReport, TheScreenshotIsNotBlank) {
  const report_samples::GrayImage img = report_samples::read_png_gray(shared_->dir / "screenshot.png");
  ASSERT_FALSE(img.pixels.empty());
  EXPECT_GT(pixel_stddev(img), 10.0);
}

}  // namespace
}  // namespace fe_samples
