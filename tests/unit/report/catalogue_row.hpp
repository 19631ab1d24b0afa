#pragma once
// Shared by the message-catalogue tests: a message made by the real code path is found as its
// catalogue row and rebuilt from its arguments to the byte.
#include <catch2/catch.hpp>

#include <optional>
#include <string>

#include "runsafe/messages.hpp"

namespace runsafe::test {

/// `text` (after a "file:line: " or field prefix, if any) is catalogue row `id`, and the row's
/// English template rebuilds that part to the byte; returns the part.
inline std::string rebuilt_row(const std::string& text, const std::string& id) {
  std::string part = text;
  std::optional<RecognisedMessage> m = recognise_message(part);
  for (auto colon = text.find(": "); !m && colon != std::string::npos; colon = text.find(": ", colon + 2))
    m = recognise_message(part = text.substr(colon + 2));
  REQUIRE(m);
  CHECK(m->id == id);
  CHECK(message_text(m->id, m->args, Language::en) == part);
  return part;
}

}  // namespace runsafe::test
