#pragma once
/// \file hash.hpp  SHA-256 of files and bytes (OpenSSL), hex encoded, for traces and data checks.
#include <filesystem>
#include <string>
#include <string_view>

namespace runsafe {

/// SHA-256 of `bytes`, lower-case hex.
std::string sha256_hex(std::string_view bytes);
/// SHA-256 of the file's contents; throws Error if it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace runsafe
