#include "runsafe/records.hpp"

#include <fmt/format.h>

#include "runsafe/error.hpp"
#include "runsafe/plain_text.hpp"

namespace runsafe {

std::vector<std::string> record_formats() { return {"plain"}; }

std::string detect_record_format(const std::filesystem::path&) { return "plain"; }

Motion read_record(const std::filesystem::path& file, const RecordOptions& options) {
  const std::string fmt_name = options.format == "auto" ? detect_record_format(file) : options.format;
  if (fmt_name == "plain") {
    PlainTextOptions o;
    if (options.unit) o.unit = *options.unit;
    o.dt = options.dt;
    o.column = options.column;
    return read_plain_text(file, o);
  }
  throw Error(fmt::format("{}: unknown record format '{}' (supported: plain)", file.string(), fmt_name));
}

}  // namespace runsafe
