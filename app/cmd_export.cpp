// seatsim export OUT --iso-mme DIR: a finished run's channels as an ISO-MME (ISO/TS 13499) test,
// so that a simulation opens in the tools test labs use (docs/iso-mme-export.md).
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/output_folder.h"
#include "sim/core/error.h"
#include "sim/io/recording_io.h"
#include "sim/testdata/isomme_export.h"

namespace app {

namespace {

namespace fs = std::filesystem;

// The run folder's name as a file stem: letters, digits, '-' and '_' kept, others '_'.
std::string test_name_of(const std::string& out) {
  std::string name = fs::path(out).lexically_normal().filename().string();
  if (name.empty() || name == "." || name == "..") name = fs::absolute(out).lexically_normal().parent_path().filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return name.empty() ? "seatsim" : name;
}

// DIR must be new or an empty folder: export never mixes its files with others'.
void require_free(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw sim::InputError({dir}, "--iso-mme", "expected a new or empty folder, found a file");
  if (!fs::is_empty(dir, ec))
    throw sim::InputError({dir}, "--iso-mme", "expected a new or empty folder, found one holding files (export writes "
                                              "a whole test and mixes it with nothing)");
}

// The whole test is written into a staging folder beside DIR and renamed onto it: DIR appears
// complete or not at all.
void write_whole(const std::string& dir, const sim::IsoMmeTestOut& test) {
  const fs::path target = fs::path(dir).lexically_normal();
  fs::path staging = target;
  staging += ".tmp-" + std::to_string(::getpid());
  try {
    fs::remove_all(staging);
    sim::write_isomme_test(staging, test);
    std::error_code ec;
    fs::remove(target, ec);  // an empty folder (require_free)
    fs::rename(staging, target);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
}

std::string listing(const std::string& dir, const sim::IsoMmeExport& e) {
  std::ostringstream out;
  out << "wrote " << (fs::path(dir) / (e.test.name + ".mme")).string() << " with " << e.test.channels.size()
      << " channel(s), as solved (unfiltered):\n";
  for (const sim::IsoMmeChannelOut& c : e.test.channels) out << "  " << c.code << "  " << c.lab_code << "  [" << c.unit << "]\n";
  if (!e.skipped.empty())
    out << e.skipped.size() << " channel(s) without an ISO/TS 13499 code here not exported (positions, contacts, "
                               "airbag gas, ...)\n";
  for (const std::string& note : e.notes) out << "note: " << note << "\n";
  return out.str();
}

}  // namespace

void add_export_command(CLI::App& root, const GlobalOptions& global, int& exit_code) {
  struct Args {
    std::string out, iso_mme;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("export", "Write a finished run's channels in a test-data format");
  cmd->add_option("OUT", args->out, "Output directory of `seatsim run`")->required();
  cmd->add_option("--iso-mme", args->iso_mme, "New or empty folder for an ISO-MME (ISO/TS 13499) test: "
                                              "<run>.mme, Channel/<run>.chn, Channel/<run>.001 ...")->required();
  cmd->callback([args, &global, &exit_code] {
    exit_code = guarded([&] {
      require_free(args->iso_mme);
      OutputFolder::require_finished(args->out);  // not a run that was killed half-way
      const sim::Recording rec = sim::read_recording(args->out);
      const sim::IsoMmeExport e = sim::isomme_from_recording(rec, test_name_of(args->out), args->out);
      if (e.test.channels.empty())
        throw sim::InputError({args->out}, "", "no channel of this run has an ISO/TS 13499 code here (head, chest, pelvis, "
                                                "neck, lumbar, femur, belts, seat legs, sled; docs/iso-mme-export.md)");
      write_whole(args->iso_mme, e.test);
      if (!global.quiet) std::cerr << "seatsim: " << listing(args->iso_mme, e);
      return kExitOk;
    });
  });
}

}  // namespace app
