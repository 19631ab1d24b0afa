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
#include <fstream>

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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open file to hash it");
  SHA256_CTX ctx;
  if (SHA256_Init(&ctx) != 1) throw Error("SHA-256: OpenSSL init failed");
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    const auto got = in.gcount();
    if (got > 0) SHA256_Update(&ctx, buf.data(), static_cast<std::size_t>(got));
  }
  if (in.bad()) throw Error(file.string() + ": read error while hashing");
  std::array<unsigned char, SHA256_DIGEST_LENGTH> md{};
  SHA256_Final(md.data(), &ctx);
  return to_hex(md);
}

}  // namespace runsafe
