// libFuzzer target for one record reader (RUNSAFE_FUZZ_FORMAT, set per executable by CMake).
// Contract checked: parse_record either returns a valid Motion or throws runsafe::Error (an
// InputError for malformed bytes). Anything else - another exception, a crash, a sanitizer
// report, a non-finite sample - is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "runsafe/error.hpp"
#include "runsafe/records.hpp"

#ifndef RUNSAFE_FUZZ_FORMAT
#error "RUNSAFE_FUZZ_FORMAT must name the format under test"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The first input byte chooses among option sets the readers treat differently; the bytes
  // still go to the reader whole (the byte is also part of the text).
  const unsigned sel = size ? data[0] : 0u;
  runsafe::RecordOptions o;
  o.format = RUNSAFE_FUZZ_FORMAT;
  static const char* const kComponents[] = {"", "NS", "EW", "UD", "090", "X"};
  o.component = kComponents[sel % 6];
  if (sel & 0x08) o.unit = runsafe::AccelUnit::g;
  if (sel & 0x10) o.dt = 0.01;
  if (sel & 0x20) o.column = 0;
  o.nied_remove_mean = (sel & 0x40) == 0;
  try {
    const runsafe::Motion m = runsafe::parse_record(bytes, "fuzz-input", o);
    if (m.size() < 2 || !(m.dt() > 0.0) || !std::isfinite(m.dt())) std::abort();
    for (double x : m.samples())
      if (!std::isfinite(x)) std::abort();
    if (m.provenance().sha256.size() != 64) std::abort();
  } catch (const runsafe::InputError&) {
    // expected for malformed input
  } catch (const runsafe::Error&) {
    // e.g. Motion's own validation (a scale factor that overflows to inf)
  }
  return 0;
}
