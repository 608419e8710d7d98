// validation_tables: writes the generated tables of docs/validation.md from fresh runs of the
// decks they read, or checks that the committed ones are still what those runs give.
//   validation_tables write --seatsim EXE [--source DIR] [--scratch DIR] [BLOCK...]
//   validation_tables check --seatsim EXE [--source DIR] [--scratch DIR] [BLOCK...]
//   validation_tables list
// Without BLOCK, every block. `write` rewrites only the blocks' content, between their markers;
// `check` exits 1 and names each stale line (docs/validation.md, "How the tables are made").
// scripts/validate.sh is the driver (Release build, scratch folder).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "tools/validation/blocks.h"
#include "tools/validation/generated_blocks.h"
#include "tools/validation/stale_figures.h"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<const validation::Block*> chosen(const std::vector<std::string>& names) {
  std::vector<const validation::Block*> out;
  if (names.empty())
    for (const validation::Block& b : validation::blocks()) out.push_back(&b);
  for (const std::string& n : names) out.push_back(&validation::block(n));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes or checks the generated tables of docs/validation.md"};
  app.require_subcommand(1);
  std::string seatsim, source = SEATSIM_SOURCE_DIR, scratch = (fs::temp_directory_path() / "seatsim-validation").string();
  std::vector<std::string> names;
  for (CLI::App* sub : {app.add_subcommand("write", "Rerun the decks and rewrite the tables"),
                        app.add_subcommand("check", "Rerun the decks and compare the committed tables (exit 1 when stale)")}) {
    sub->add_option("--seatsim", seatsim, "The seatsim executable")->required();
    sub->add_option("--source", source, "The source tree (docs/, samples/, validation/)");
    sub->add_option("--scratch", scratch, "Where the runs write");
    sub->add_option("blocks", names, "Only these blocks");
  }
  app.add_subcommand("list", "The blocks, one a line");
  CLI11_PARSE(app, argc, argv);
  try {
    if (app.got_subcommand("list")) {
      for (const validation::Block& b : validation::blocks()) std::cout << b.name << "\n";
      return 0;
    }
    const fs::path document = fs::path(source) / validation::kDocument;
    std::string text = read_text(document);
    validation::DeckRuns runs(seatsim, source, scratch);
    const bool writing = app.got_subcommand("write");
    int stale = 0;
    for (const validation::Block* b : chosen(names)) {
      const validation::FigureText table = b->generate(runs);
      if (writing) {
        text = validation::replace_block(text, b->name, table.str());
        continue;
      }
      for (const validation::GeneratedBlock& g : validation::generated_blocks(text))
        if (g.name == b->name)
          for (const validation::StaleFigure& s : validation::stale_figures(std::string_view(text).substr(g.begin, g.end - g.begin), table)) {
            std::cout << validation::kDocument << ":" << g.line + s.line << ": block " << b->name << ": " << s.why << "\n"
                      << "  committed: " << s.committed << "\n  now:       " << s.generated << "\n";
            ++stale;
          }
    }
    if (writing) {
      const fs::path temporary = document.string() + ".tmp";
      std::ofstream(temporary, std::ios::binary) << text;
      fs::rename(temporary, document);
      std::cout << "validation_tables: rewrote " << chosen(names).size() << " table(s) of " << document.string() << "\n";
      return 0;
    }
    if (stale) std::cout << stale << " stale line(s): rerun `bash scripts/validate.sh` and review the change\n";
    return stale ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "validation_tables: " << e.what() << "\n";
    return 2;
  }
}
