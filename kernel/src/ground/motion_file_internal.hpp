#pragma once
#include <sys/stat.h>

// The design-motion CSV reader in two halves, so that a caller that also hashes the file reads
// it once (GroundLevel::load_motions: the hash check and the samples from the same bytes).
#include <filesystem>
#include <string>
#include <string_view>

#include "runsafe/ground.hpp"

namespace runsafe {

// The file's bytes (a regular file of bounded size, noted as an input of this run).
std::string read_motion_csv_bytes(const std::filesystem::path& file);
// The same, when the caller's own stat of `file` found a regular file of at most
// kMaxTraceBytes: that stat stands for the checks by name (one instead of three).
std::string read_motion_csv_bytes(const std::filesystem::path& file, const struct stat& checked);
// Whether `st` (a stat of a design-motion file) passes the checks by name of read_motion_csv_bytes.
bool motion_file_ok(const struct stat& st);
// Parses the bytes of a design-motion CSV named `fname` in messages (as read_motion_csv).
Motion parse_motion_csv(std::string_view text, const std::string& fname, MotionFileHeader* header_out = nullptr);
// One number of a design-motion CSV field: blanks (space, tab, CR) trimmed, one leading '+'
// allowed, then exactly what std::from_chars reads (finite); false otherwise. Plain decimals take
// a faster exact path with the same bits (tested against from_chars).
bool parse_motion_number(std::string_view field, double& v);

}  // namespace runsafe
