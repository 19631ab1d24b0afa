#include "runsafe/hash.hpp"

#include <array>
#include <fstream>
#include <memory>
#include <openssl/evp.h>

#include "runsafe/error.hpp"

namespace runsafe {

namespace {
struct CtxFree {
  void operator()(EVP_MD_CTX* c) const noexcept { EVP_MD_CTX_free(c); }
};
using Ctx = std::unique_ptr<EVP_MD_CTX, CtxFree>;

Ctx new_ctx() {
  Ctx c(EVP_MD_CTX_new());
  if (!c || EVP_DigestInit_ex(c.get(), EVP_sha256(), nullptr) != 1) throw Error("SHA-256: OpenSSL init failed");
  return c;
}
std::string finish(EVP_MD_CTX* c) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(c, md.data(), &len) != 1) throw Error("SHA-256: OpenSSL final failed");
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * len);
  for (unsigned int i = 0; i < len; ++i) {
    out.push_back(hex[md[i] >> 4]);
    out.push_back(hex[md[i] & 0xF]);
  }
  return out;
}
}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Ctx c = new_ctx();
  EVP_DigestUpdate(c.get(), bytes.data(), bytes.size());
  return finish(c.get());
}

std::string sha256_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open file to hash it");
  Ctx c = new_ctx();
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    const auto got = in.gcount();
    if (got > 0) EVP_DigestUpdate(c.get(), buf.data(), static_cast<std::size_t>(got));
  }
  if (in.bad()) throw Error(file.string() + ": read error while hashing");
  return finish(c.get());
}

}  // namespace runsafe
