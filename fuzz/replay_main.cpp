// A main for the fuzz targets without libFuzzer: feeds every file named on the command line, and
// every file of every folder named there (sorted, not recursive, names starting with '.'
// skipped), to LLVMFuzzerTestOneInput once. This is the fuzz smoke run of the ctest suite
// (fuzz/CMakeLists.txt): the seed corpus and the inputs that once crashed must all pass, with the
// gcc build and, in scripts/sanitize.sh, under AddressSanitizer and UBSan.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

bool run_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", path.c_str());
    return false;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::fprintf(stderr, "replay: %s (%zu bytes)\n", path.c_str(), bytes.size());
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  size_t count = 0;
  bool ok = true;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry& e : fs::directory_iterator(arg, ec))
        if (e.is_regular_file() && e.path().filename().string().front() != '.') files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const fs::path& f : files) ok = run_file(f) && ok, ++count;
    } else if (fs::exists(arg, ec)) {
      ok = run_file(arg) && ok;
      ++count;
    } else {
      std::fprintf(stderr, "replay: no such file or folder %s\n", argv[i]);
      ok = false;
    }
  }
  std::printf("replay: %zu inputs ran\n", count);
  return ok ? 0 : 1;
}
