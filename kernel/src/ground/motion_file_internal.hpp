#pragma once
// The design-motion CSV reader in two halves, so that a caller that also hashes the file reads
// it once (GroundLevel::load_motions: the hash check and the samples from the same bytes).
#include <filesystem>
#include <string>
#include <string_view>

#include "runsafe/ground.hpp"

namespace runsafe {

// The file's bytes (a regular file of bounded size, noted as an input of this run).
std::string read_motion_csv_bytes(const std::filesystem::path& file);
// Parses the bytes of a design-motion CSV named `fname` in messages (as read_motion_csv).
Motion parse_motion_csv(std::string_view text, const std::string& fname, MotionFileHeader* header_out = nullptr);

}  // namespace runsafe
