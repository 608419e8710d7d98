// Tests sim/study/load_study.cpp: a study file is read into its spec, the base deck relative to
// it, and what the schema cannot check (a factor giving what its design needs, a response with
// one source) is refused at the line and key that are wrong.
#include "sim/study/load_study.h"

#include <gtest/gtest.h>

#include "sim/core/error.h"
#include "tests/app/cli_runner.h"

namespace sim::study {
namespace {

std::filesystem::path write_study(const std::string& text) {
  const std::filesystem::path file = cli_test::fresh_dir("load-study") / "sub" / "s.yaml";
  cli_test::write_text(file, text);
  return file;
}

// The message (with its location and key) that loading `text` throws.
std::string refusal(const std::string& text) {
  try {
    load_study(write_study(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kResponses = "responses: [{name: tip, channel: seat.node.n5.displacement.x}]\n";

TEST(LoadStudy, ReadsFactorsDesignAndResponses) {
  const std::filesystem::path file = write_study(
      "base: ../deck.yaml\n"
      "factors:\n"
      "  - {key: seat.materials.0.E, name: E, normal: {mean: 2e11, sd: 1e10}}\n"
      "  - {key: solver.dt, uniform: {lo: 1e-5, hi: 2e-5}}\n"
      "design: {type: monte_carlo, points: 20, seed: 9}\n"
      "responses:\n"
      "  - {name: tip, channel: seat.node.n5.displacement.x, measure: peak}\n"
      "  - {name: lumbar, criterion: lumbar_load, occupant: center, field: margin}\n");
  const StudySpec s = load_study(file);
  EXPECT_EQ(s.base, (file.parent_path().parent_path() / "deck.yaml").lexically_normal());
  ASSERT_EQ(s.factors.size(), 2u);
  EXPECT_EQ(s.factors[0].name, "E");
  EXPECT_EQ(s.factors[1].name, "solver.dt");
  EXPECT_EQ(s.factors[0].distribution->kind, Distribution::Kind::Normal);
  EXPECT_EQ(s.factors[1].distribution->b, 2e-5);
  EXPECT_EQ(s.design.type, DesignType::MonteCarlo);
  EXPECT_EQ(s.design.points, 20);
  EXPECT_EQ(s.design.seed, 9u);
  EXPECT_EQ(s.responses[0].measure, "peak");
  EXPECT_EQ(s.responses[1].source, Response::Source::Criterion);
  EXPECT_EQ(s.responses[1].occupant, "center");
  EXPECT_EQ(s.responses[1].field, "margin");
}

TEST(LoadStudy, RefusesWhatADesignCannotUse) {
  EXPECT_NE(refusal("base: d.yaml\nfactors:\n  - {key: a.b, levels: [1, 2]}\ndesign: {type: latin_hypercube, points: 4}\n" + kResponses)
                .find("s.yaml:3:5: factors[0]: a factor of a latin_hypercube design needs range (and only that)"),
            std::string::npos);
  EXPECT_NE(refusal("base: d.yaml\nfactors:\n  - {key: a.b, range: [2, 1]}\ndesign: {type: central_composite}\n" + kResponses)
                .find("s.yaml:3:23: factors[0].range: expected [lo, hi] with lo < hi, found [2, 1]"),
            std::string::npos);
  EXPECT_NE(refusal("base: d.yaml\nfactors:\n  - {key: a.b, range: [1, 2]}\ndesign: {type: latin_hypercube}\n" + kResponses)
                .find("s.yaml:4:9: design: a latin_hypercube design needs points"),
            std::string::npos);
  EXPECT_NE(refusal("base: d.yaml\nfactors:\n  - {key: a.b, normal: {mean: 1, sd: 0}}\ndesign: {type: monte_carlo, points: 3}\n" +
                    kResponses)
                .find("s.yaml:3:38: factors[0].normal.sd: expected sd > 0, found '0'"),
            std::string::npos);
}

TEST(LoadStudy, RefusesAResponseWithoutExactlyOneSource) {
  const std::string head = "base: d.yaml\nfactors: [{key: a.b, levels: [1]}]\ndesign: {type: full_factorial}\n";
  EXPECT_NE(refusal(head + "responses: [{name: r, channel: x, verdict: y}]\n")
                .find("responses[0]: a response needs exactly one of channel, criterion, verdict, summary"),
            std::string::npos);
  EXPECT_NE(refusal(head + "responses: [{name: r, summary: run/steps}]\n")
                .find("responses[0].summary: expected a JSON pointer (starting with '/'), found 'run/steps'"),
            std::string::npos);
  EXPECT_NE(refusal(head + "responses: [{name: r, chanel: x}]\n").find("unknown key 'chanel' in response; did you mean 'channel'?"),
            std::string::npos);
}

}  // namespace
}  // namespace sim::study
