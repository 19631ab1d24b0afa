#include "runsafe/hash.hpp"

// OpenSSL's SHA256_* functions are marked deprecated since 3.0 in favour of EVP, which fetches
// the digest from a provider. That fetch initialises the default provider's algorithm tables,
// about 1.1 ms of CPU on the first hash of a process: more than all of runsafe's own hashing in
// a cold `check` (issue 13). The low-level functions run the same SHA-256 code (with the CPU's
// SHA extensions where present) and produce the same digests (tests/unit/test_data.cpp checks
// FIPS 180-2's vectors); asking for the 1.1.1 API keeps them declared without the warning.
#define OPENSSL_API_COMPAT 10101
#include <openssl/sha.h>

#include <array>

#include "read_file.hpp"
#include "runsafe/error.hpp"

namespace runsafe {

namespace {
std::string to_hex(const std::array<unsigned char, SHA256_DIGEST_LENGTH>& md) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * md.size());
  for (const unsigned char b : md) {
    out.push_back(hex[b >> 4]);
    out.push_back(hex[b & 0xF]);
  }
  return out;
}
}  // namespace

std::string sha256_hex(std::string_view bytes) {
  // Not the one-shot SHA256(): OpenSSL 3 implements it with EVP_Q_digest, i.e. a provider fetch.
  SHA256_CTX ctx;
  if (SHA256_Init(&ctx) != 1) throw Error("SHA-256: OpenSSL init failed");
  SHA256_Update(&ctx, bytes.data(), bytes.size());
  std::array<unsigned char, SHA256_DIGEST_LENGTH> md{};
  SHA256_Final(md.data(), &ctx);
  return to_hex(md);
}

std::string sha256_file(const std::filesystem::path& file) {
  SHA256_CTX ctx;
  if (SHA256_Init(&ctx) != 1) throw Error("SHA-256: OpenSSL init failed");
  const auto status =
      detail::read_file_blocks(file, [&](const char* data, std::size_t n) { SHA256_Update(&ctx, data, n); });
  if (status == detail::ReadStatus::open_failed) throw Error(file.string() + ": cannot open file to hash it");
  if (status == detail::ReadStatus::read_failed) throw Error(file.string() + ": read error while hashing");
  std::array<unsigned char, SHA256_DIGEST_LENGTH> md{};
  SHA256_Final(md.data(), &ctx);
  return to_hex(md);
}

}  // namespace runsafe
