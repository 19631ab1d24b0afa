#pragma once
// "Did you mean": after a failed parse, the command line is walked again against the registered
// commands and options (CLI11 has no suggestions) to name the first unknown word and the nearest
// registered names by edit distance: `chek` → check, `--levl` → --level.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "runsafe/suggest.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace runsafe::cli {

// The rule itself is the kernel's (runsafe/suggest.hpp): an unknown edition id gets the same.
inline std::vector<std::string> nearest(const std::string& word, const std::vector<std::string>& candidates) {
  return nearest_names(word, candidates);
}

namespace detail {
inline std::string command_path(const CLI::App* a) {
  std::vector<std::string> names;
  for (; a != nullptr; a = a->get_parent()) names.push_back(a->get_parent() ? a->get_name() : "runsafe");
  std::reverse(names.begin(), names.end());
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}
using runsafe::or_list;
}  // namespace detail

/// After a parse error: the first unknown command or option of `args` (argv without the program
/// name) with the nearest registered names, as the lines to print on stderr; nullopt when every
/// word is known (the parse failed for another reason, CLI11's own message then says which).
inline std::optional<std::string> diagnose_unknown(CLI::App& app, const std::vector<std::string>& args) {
  CLI::App* cur = &app;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") break;
    if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.') {
      const std::string name = a.substr(0, a.find('='));
      const CLI::Option* opt = nullptr;
      for (CLI::App* p = cur; p != nullptr && opt == nullptr; p = p->get_parent()) opt = p->get_option_no_throw(name);
      if (opt == nullptr && name.size() > 2 && name[1] != '-') {  // "-qv": short flags together
        bool all = true;
        for (std::size_t k = 1; k < name.size() && all; ++k) all = cur->get_option_no_throw(std::string{'-', name[k]}) != nullptr;
        if (all) continue;
      }
      if (opt == nullptr) {
        std::vector<std::string> names;
        for (CLI::App* p = cur; p != nullptr; p = p->get_parent())
          for (const CLI::Option* o : p->get_options()) {
            for (const auto& l : o->get_lnames()) names.push_back("--" + l);
            for (const auto& s : o->get_snames()) names.push_back("-" + s);
          }
        const auto near = nearest(name, names);
        return fmt::format("{}: unknown option '{}'{}\nrun '{} --help' for its options\n", detail::command_path(cur), name,
                           near.empty() ? std::string() : fmt::format(" (did you mean {}?)", detail::or_list(near)),
                           detail::command_path(cur));
      }
      if (a.find('=') == std::string::npos && opt->get_items_expected_min() > 0) ++i;  // its value
      continue;
    }
    CLI::App* sub = nullptr;
    for (CLI::App* s : cur->get_subcommands([](CLI::App*) { return true; }))
      if (s->check_name(a)) sub = s;
    if (sub != nullptr) {
      cur = sub;
      continue;
    }
    const auto subs = cur->get_subcommands([](CLI::App*) { return true; });
    const bool positional = !cur->get_options([](const CLI::Option* o) { return o->get_positional(); }).empty();
    if (!subs.empty() && !positional) {
      std::vector<std::string> names;
      for (const CLI::App* s : subs) names.push_back(s->get_name());
      const auto near = nearest(a, names);
      return fmt::format("{}: unknown command '{}'{}\ncommands: {}\n", detail::command_path(cur), a,
                         near.empty() ? std::string() : fmt::format(" (did you mean {}?)", detail::or_list(near)),
                         fmt::join(names, ", "));
    }
  }
  return std::nullopt;
}

}  // namespace runsafe::cli
