// Tests the study file's generated reference: docs/study.schema.json and docs/study-keys.md are
// what `seatsim schema --study-json/--study-markdown` writes from sim/study/study_schema.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/deck/schema_export.h"
#include "sim/study/study_schema.h"
#include "tests/app/cli_runner.h"

namespace sim::study {
namespace {

const std::filesystem::path kDocs = std::filesystem::path(SEATSIM_SOURCE_DIR) / "docs";

TEST(StudySchemaDocs, JsonSchemaIsUpToDate) {
  const std::string text = deck::json_schema_text(study_schema(), "seatsim study", "study.schema.json");
  EXPECT_EQ(cli_test::read_text(kDocs / "study.schema.json"), text) << "run: seatsim schema --study-json docs/study.schema.json";
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["required"], nlohmann::json::array({"base", "factors", "design", "responses"}));
  EXPECT_TRUE(j["$defs"].contains("factor"));
}

TEST(StudySchemaDocs, MarkdownKeyTablesAreUpToDate) {
  EXPECT_EQ(cli_test::read_text(kDocs / "study-keys.md"), deck::markdown_reference(study_schema()))
      << "run: seatsim schema --study-markdown docs/study-keys.md";
}

}  // namespace
}  // namespace sim::study
