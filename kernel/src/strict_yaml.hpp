#pragma once
// The one strict YAML loader of every data file (editions, defaults, ground classes, motion sets;
// the rules live in plugins/common/strict_yaml.hpp, shared with the vehicle plugin's files): before a node tree is built, the parser's event stream is checked, so that
// - a duplicate key is an error naming both lines (yaml-cpp 0.7 keeps both silently),
// - anchors and aliases are refused (an alias bomb fails on its first anchor, in bounded memory),
// - a complex (non-scalar) key is refused, and only one document is allowed,
// - nesting depth, node count and file size are capped (docs/security.md, "Input limits"),
// - the text is valid UTF-8 (a leading byte-order mark is allowed).
// Every error is an InputError "file:line: what was expected".
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <string>

#include "../../plugins/common/strict_tree.hpp"
#include "../../plugins/common/strict_yaml.hpp"

namespace runsafe::detail {

using plugin_common::kMaxYamlBytes;
using plugin_common::kMaxYamlDepth;
using plugin_common::kMaxYamlNodes;

/// Parses YAML text strictly (see above); `name` stands for the file in messages.
YAML::Node parse_yaml_strict(const std::string& text, const std::string& name);

/// Reads `file` (a regular file of at most kMaxYamlBytes) and parses it strictly. With `sha256`,
/// also the SHA-256 of the bytes read (one read per file: the hash is of the text parsed).
YAML::Node load_yaml_strict(const std::filesystem::path& file, std::string* sha256 = nullptr);

/// The light read-only tree of the cold check's files (plugins/common/strict_tree.hpp).
using YamlNode = plugin_common::StrictNode;

/// As parse_yaml_strict, into the light tree: the same checks, values, marks and messages.
YamlNode parse_yaml_tree(const std::string& text, const std::string& name);

/// As load_yaml_strict, into the light tree.
YamlNode load_yaml_tree(const std::filesystem::path& file, std::string* sha256 = nullptr);

}  // namespace runsafe::detail
