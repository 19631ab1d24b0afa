// Data status: the closed list and the words of an indicative verdict.
#include "runsafe/data_status.hpp"

#include <fmt/format.h>

namespace runsafe {

namespace {
constexpr DataStatus kAll[] = {DataStatus::printed,       DataStatus::digitised, DataStatus::transcribed_unverified,
                               DataStatus::reconstructed, DataStatus::derived,   DataStatus::fixture};
}  // namespace

const char* to_string(DataStatus s) noexcept {
  switch (s) {
    case DataStatus::printed: return "printed";
    case DataStatus::digitised: return "digitised";
    case DataStatus::transcribed_unverified: return "transcribed-unverified";
    case DataStatus::reconstructed: return "reconstructed";
    case DataStatus::derived: return "derived";
    case DataStatus::fixture: return "fixture";
  }
  return "fixture";
}

std::optional<DataStatus> parse_data_status(std::string_view text) noexcept {
  for (DataStatus s : kAll)
    if (text == to_string(s)) return s;
  return std::nullopt;
}

std::string data_status_names() {
  std::string o;
  for (DataStatus s : kAll) o += (o.empty() ? "" : ", ") + std::string(to_string(s));
  return o;
}

bool design_grade(DataStatus s) noexcept { return s == DataStatus::printed || s == DataStatus::digitised; }

std::string limit_status_reason(DataStatus s) {
  switch (s) {
    case DataStatus::printed:
    case DataStatus::digitised: return {};
    case DataStatus::transcribed_unverified:
      return "limit transcribed by a third party, not verified against the printed standard";
    case DataStatus::reconstructed: return "limit reconstructed by runsafe from the method, not the printed curve";
    case DataStatus::derived: return "limit derived by runsafe, not the printed standard";
    case DataStatus::fixture: return "limit is test data, not design data";
  }
  return {};
}

std::string spectrum_status_reason(DataStatus s, const std::string& ground_class, const std::string& level) {
  const std::string what = fmt::format("{} {} design spectrum", ground_class, level);
  switch (s) {
    case DataStatus::printed:
    case DataStatus::digitised: return {};
    case DataStatus::transcribed_unverified:
      return what + " transcribed by a third party, not verified against the printed standard";
    case DataStatus::reconstructed: return what + " reconstructed, not the printed standard";
    case DataStatus::derived: return what + " derived by runsafe, not the printed standard";
    case DataStatus::fixture: return what + " is test data, not design data";
  }
  return {};
}

}  // namespace runsafe
