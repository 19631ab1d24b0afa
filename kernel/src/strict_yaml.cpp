// Strict YAML loading (see strict_yaml.hpp for the rules and why).
#include "strict_yaml.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include "read_file.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/text.hpp"

namespace runsafe::detail {

YAML::Node parse_yaml_strict(const std::string& text, const std::string& name) {
  try {
    return plugin_common::parse_strict_yaml(text, name);
  } catch (const plugin_common::YamlStrictError& e) {
    throw InputError(e.name(), e.line(), e.message());
  }
}

YamlNode parse_yaml_tree(const std::string& text, const std::string& name) {
  try {
    return plugin_common::parse_strict_tree(text, name);
  } catch (const plugin_common::YamlStrictError& e) {
    throw InputError(e.name(), e.line(), e.message());
  }
}

namespace {
// A data file's text (a regular file of at most kMaxYamlBytes) and, with `sha256`, its hash.
std::string read_yaml_text(const std::filesystem::path& file, const std::string& name, std::string* sha256) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) throw InputError(name, 0, "cannot read the file (it does not exist?)");
  if (!S_ISREG(st.st_mode)) throw InputError(name, 0, "not a regular file");
  if (static_cast<std::size_t>(st.st_size) > kMaxYamlBytes)
    throw InputError(name, 0, fmt::format("the file has {} bytes, more than the {} allowed for a YAML data file",
                                          st.st_size, kMaxYamlBytes));
  std::string text;
  const ReadStatus status = read_file(file, text, kMaxYamlBytes);
  if (status == ReadStatus::open_failed) throw InputError(name, 0, "cannot read the file");
  if (status != ReadStatus::ok) throw InputError(name, 0, read_status_text(status));
  // Checked again on what was read: the file may have grown between stat and read.
  if (text.size() > kMaxYamlBytes)
    throw InputError(name, 0, fmt::format("the file has {} bytes, more than the {} allowed for a YAML data file",
                                          text.size(), kMaxYamlBytes));
  if (sha256) *sha256 = sha256_hex(text);
  return text;
}
}  // namespace

YAML::Node load_yaml_strict(const std::filesystem::path& file, std::string* sha256) {
  const std::string name = file.string();
  return parse_yaml_strict(read_yaml_text(file, name, sha256), name);
}

YamlNode load_yaml_tree(const std::filesystem::path& file, std::string* sha256) {
  const std::string name = file.string();
  return parse_yaml_tree(read_yaml_text(file, name, sha256), name);
}

}  // namespace runsafe::detail
