// Every verdict of every sample deck is in its summary.json and in its junit.xml with the same
// value, limit and status (report/summary_json.cpp); a criterion without a limit is a skipped
// "reported" case, never a passed one. The decks run cut to t_end = 20 ms in a copy of samples/
// (what is compared is the two outputs of one run, not the values a full run would give; the
// verdicts a rule lists do not depend on t_end).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "fe_run_util.h"
#include "report/display_units.h"

namespace {

namespace fs = std::filesystem;
using namespace fe_samples;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// samples/ copied to a scratch folder, every deck cut to 20 ms; the decks, relative to it.
std::vector<fs::path> short_sample_decks(const fs::path& scratch) {
  fs::copy(fs::path(SEATSIM_SOURCE_DIR) / "samples", scratch, fs::copy_options::recursive);
  std::vector<fs::path> decks;
  for (const auto& e : fs::recursive_directory_iterator(scratch)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.rfind("deck", 0) != 0 || e.path().extension() != ".yaml") continue;
    std::string text = std::regex_replace(read(e.path()), std::regex(R"(t_end: [0-9.eE+-]+)"), "t_end: 0.02");
    text = std::regex_replace(text, std::regex(R"(\n *strip_times: \[[^\]]*\])"), "");
    std::ofstream(e.path()) << text;
    decks.push_back(e.path());
  }
  std::sort(decks.begin(), decks.end());
  return decks;
}

// The message of junit.xml's test case `name` of suite class `classname`, and its element
// ("failure", "skipped" or "system-out"); empty when there is no such case.
std::pair<std::string, std::string> junit_case(const std::string& junit, const std::string& classname, const std::string& name) {
  const std::string open = "<testcase classname=\"" + classname + "\" name=\"" + name + "\">\n      <";
  const size_t at = junit.find(open);
  if (at == std::string::npos) return {};
  const size_t element = at + open.size();
  const std::string kind = junit.substr(element, junit.find_first_of(" >", element) - element);
  const size_t text = kind == "system-out" ? junit.find('>', element) + 1 : junit.find("message=\"", element) + 9;
  const size_t end = junit.find(kind == "system-out" ? "</system-out>" : "\"", text);
  return {kind, junit.substr(text, end - text)};
}

// The number after `label` in a junit message ("value 1.2430e+04 N"); NaN without one.
double number_after(const std::string& message, const std::string& label) {
  const size_t at = message.find(label);
  if (at == std::string::npos) return std::nan("");
  return std::stod(message.substr(at + label.size()));
}

std::string xml_escaped(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&", "&amp;"}, {"<", "&lt;"}, {">", "&gt;"}, {"\"", "&quot;"}})
    for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

void expect_same_verdicts(const nlohmann::json& summary, const std::string& junit) {
  const sim::UnitSystem units = summary["deck"]["units"] == "english" ? sim::UnitSystem::English : sim::UnitSystem::SI;
  size_t requirements = 0;
  for (const nlohmann::json& v : summary["verdicts"]) {
    const std::string id = v["id"];
    SCOPED_TRACE(id);
    ++requirements;
    const auto [kind, message] = junit_case(junit, "seatsim.requirements", xml_escaped(id));
    ASSERT_FALSE(kind.empty()) << "no junit case for the verdict";
    const std::string status = v["status"];
    EXPECT_EQ(kind, status == "pass" ? "system-out" : status == "fail" ? "failure" : "skipped");
    EXPECT_NE(message.find(": " + status), std::string::npos) << message;
    // format_number(x, 5): five significant digits, in the report's display unit (g, kN or lbf, mm).
    const report::DisplayUnit du = report::display_unit(v["unit"].get<std::string>(), units);
    if (!v["value"].is_null()) EXPECT_NEAR(number_after(message, "value "), v["value"].get<double>() * du.scale,
                                           1e-4 * std::abs(v["value"].get<double>() * du.scale) + 1e-300) << message;
    if (!v["limit"].is_null()) EXPECT_NEAR(number_after(message, "limit "), v["limit"].get<double>() * du.scale,
                                           1e-4 * std::abs(v["limit"].get<double>() * du.scale)) << message;
    if (!v["value"].is_null() && !du.label.empty()) EXPECT_NE(message.find(" " + du.label), std::string::npos) << message;
    EXPECT_EQ(v["pass"].is_null(), status == "not assessed" || status == "reported");
  }
  const std::regex cases(R"(classname="seatsim\.requirements")");
  EXPECT_EQ(static_cast<size_t>(std::distance(std::sregex_iterator(junit.begin(), junit.end(), cases), std::sregex_iterator())),
            requirements);
  // A criterion without a limit is reported: a skipped case of its occupant, and pass null.
  for (const nlohmann::json& o : summary["occupants"])
    for (const nlohmann::json& c : o["criteria"]) {
      if (!c["limit"].is_null()) continue;
      EXPECT_TRUE(c["pass"].is_null()) << c;
      const std::string owner = o["name"].get<std::string>().empty() ? "seat" : o["name"].get<std::string>();
      EXPECT_EQ(junit_case(junit, "seatsim.criteria." + owner, c["id"]).first, "skipped") << c["id"];
    }
}

TEST(VerdictOutputs, EverySampleVerdictIsInSummaryAndJunitWithTheSameValue) {
  const fs::path scratch = fs::temp_directory_path() / ("seatsim_verdict_outputs_" + std::to_string(getpid()));
  fs::remove_all(scratch);
  const std::vector<fs::path> decks = short_sample_decks(scratch);
  EXPECT_GE(decks.size(), 30u);
  int judged = 0;
  for (const fs::path& deck : decks) {
    SCOPED_TRACE(deck.lexically_relative(scratch).string());
    const fs::path out = deck.parent_path() / ("out_" + deck.stem().string());
    const CommandResult r = run_seatsim("--quiet run " + quoted(deck.string()) + " -o " + quoted(out.string()) + " --no-frames --no-report");
    ASSERT_NE(r.exit_code, 2) << r.output;  // 0, or 1 with --fail-on-criteria only
    const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
    expect_same_verdicts(summary, read(out / "junit.xml"));
    judged += summary["verdicts"].empty() ? 0 : 1;
  }
  EXPECT_GE(judged, 9);  // CAMI 3-D and 2-D, 25.562 Tests 1 and 2, the helicopter, three Ford sleds, 25.561
  fs::remove_all(scratch);
}

}  // namespace
