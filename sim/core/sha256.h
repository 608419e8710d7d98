#pragma once
// SHA-256 (FIPS 180-4) by OpenSSL's libcrypto, as lowercase hex: the deck hash and the hashes of
// test files in a report's provenance.
#include <filesystem>
#include <string>
#include <string_view>

namespace sim {

// Incremental: update() with each piece, then hex() once.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(std::string_view bytes);
  std::string hex();  // the digest; the object is spent after it

 private:
  void* ctx_;  // EVP_MD_CTX
};

std::string sha256_hex(std::string_view bytes);

// The SHA-256 of a file's bytes. Throws sim::InputError naming the file when it cannot be read.
std::string sha256_of_file(const std::filesystem::path& path);

}  // namespace sim
