// seatsim schema: write the deck reference generated from the schema (docs/deck.schema.json and
// the key tables included in docs/deck.md), and the same for the study file (docs/study.schema.json,
// docs/study-keys.md).
#include <iostream>

#include "app/command.h"
#include "sim/core/atomic_file.h"
#include "sim/deck/schema_export.h"
#include "sim/study/study_schema.h"

namespace app {

void add_schema_command(CLI::App& root, const GlobalOptions&, int& exit_code) {
  auto json_path = std::make_shared<std::string>();
  auto markdown_path = std::make_shared<std::string>();
  auto study_json_path = std::make_shared<std::string>();
  auto study_markdown_path = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("schema", "Write the deck's JSON Schema and Markdown key reference");
  cmd->add_option("--json", *json_path, "Write the JSON Schema here (default: print it)");
  cmd->add_option("--markdown", *markdown_path, "Write the Markdown key tables here");
  cmd->add_option("--study-json", *study_json_path, "Write the study file's JSON Schema here");
  cmd->add_option("--study-markdown", *study_markdown_path, "Write the study file's Markdown key tables here");
  cmd->callback([json_path, markdown_path, study_json_path, study_markdown_path, &exit_code] {
    exit_code = guarded([&] {
      const sim::deck::Schema& study = sim::study::study_schema();
      if (json_path->empty() && markdown_path->empty() && study_json_path->empty() && study_markdown_path->empty())
        std::cout << sim::deck::json_schema_text();
      if (!json_path->empty()) sim::write_file_atomic(*json_path, sim::deck::json_schema_text());
      if (!markdown_path->empty()) sim::write_file_atomic(*markdown_path, sim::deck::markdown_reference());
      if (!study_json_path->empty())
        sim::write_file_atomic(*study_json_path, sim::deck::json_schema_text(study, "seatsim study", "study.schema.json"));
      if (!study_markdown_path->empty()) sim::write_file_atomic(*study_markdown_path, sim::deck::markdown_reference(study));
      return kExitOk;
    });
  });
}

}  // namespace app
