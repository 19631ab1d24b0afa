#pragma once
// The rows of the message catalogue (runsafe/messages.hpp), in two files by subject:
// messages.cpp holds the engine's verdict texts, warnings and common input errors;
// messages_data.cpp the data files' schema errors, path refusals and plugin failures;
// messages_system.cpp the texts runsafe quotes from outside itself; messages_output.cpp the
// commands' ordinary output (compare's table frame, batch's stderr lines, grounds, paths, spectrum).
#include <span>

namespace runsafe::detail {

/// One message: stable id, English template (the engine's text exactly), Japanese template.
struct MessageEntry {
  const char* id;
  const char* en;
  const char* ja;
};

/// The rows of messages_data.cpp, searched after those of messages.cpp.
std::span<const MessageEntry> data_file_messages();
/// The rows of messages_system.cpp (texts quoted from libyaml, yaml-cpp, the C library; the output
/// writer's refusals and the plugin guard's reports), searched last.
std::span<const MessageEntry> system_messages();
/// The rows of messages_output.cpp (the words of the commands' ordinary output), searched after all others.
std::span<const MessageEntry> output_messages();

}  // namespace runsafe::detail
