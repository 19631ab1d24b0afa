# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: one clang build directory serves both the
# sanitizer test suite and the fuzzers, so CI compiles the project instrumented once, not twice.
# Defines configure_sanitized <build-dir>. CXX/CC may name the clang to use.
configure_sanitized() {
  local here build cxx cc
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  build="$1"
  cxx="${CXX:-$(command -v clang++-14 || command -v clang++ || true)}"
  [[ -n "$cxx" ]] || { echo "sanitized build: clang++ not found (Debian: clang)" >&2; return 2; }
  cc="${CC:-${cxx/clang++/clang}}"
  # AddressSanitizer + UndefinedBehaviorSanitizer (RUNSAFE_SANITIZE) everywhere; libFuzzer's
  # coverage instrumentation (fuzzer-no-link) too, so the fuzz targets of tests/fuzz link against
  # the same kernel the tests run. -O1 keeps the instrumented build and the suite fast enough.
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=None \
        -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" \
        -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only -fsanitize=fuzzer-no-link" \
        -DCMAKE_C_FLAGS="-O1 -gline-tables-only" \
        -DRUNSAFE_SANITIZE=ON -DRUNSAFE_FUZZ=ON -DRUNSAFE_WARNINGS_AS_ERRORS=ON \
        -DRUNSAFE_BUILD_TESTS=ON -DRUNSAFE_BUILD_BENCH=OFF ${CMAKE_ARGS:-} >/dev/null
}
