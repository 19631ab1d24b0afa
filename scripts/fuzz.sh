#!/usr/bin/env bash
# Builds the fuzzers with clang + libFuzzer (ASan, UBSan) in a separate build dir and runs each for
# a bounded time: the record readers on tests/fuzz/corpus/<format>/, the other parsers on
# tests/fuzz/corpus/<parser>/ plus the shipped data files of their kind (copied into the working
# corpus at run time, so the tree keeps one copy).
#   FUZZ_SECONDS  seconds per fuzzer (default 20)
#   FUZZ_BUILD    build dir (default <repo>/build-fuzz)
#   FUZZ_TARGETS  space-separated subset of: peer-at2 knet jma-csv cosmos-v2 eqsig-txt plain auto
#                 batch-csv motion-csv trace-json derive-part-json edition-yaml ground-yaml motion-set-yaml
#   CXX           clang++ to use (default clang++-14, else clang++)
# Exits non-zero when a fuzzer finds a crash (the reproducer is kept under $FUZZ_BUILD/artifacts).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FUZZ_BUILD:-$here/build-fuzz}"
seconds="${FUZZ_SECONDS:-20}"
targets="${FUZZ_TARGETS:-peer-at2 knet jma-csv cosmos-v2 eqsig-txt plain auto batch-csv motion-csv trace-json derive-part-json edition-yaml ground-yaml motion-set-yaml}"
cxx="${CXX:-$(command -v clang++-14 || command -v clang++ || true)}"
[[ -n "$cxx" ]] || { echo "fuzz.sh: clang++ not found" >&2; exit 2; }

# The oscillator kernel's vector paths are not what the fuzzers exercise: scalar only keeps the
# instrumented build short (the bit-identical paths are tested by test_sdof in the other builds).
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -DRUNSAFE_SCALAR_ONLY"
cmake -S "$here" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS="$san" -DRUNSAFE_FUZZ=ON -DRUNSAFE_BUILD_TESTS=ON -DRUNSAFE_BUILD_BENCH=OFF \
      -DRUNSAFE_INSTALL=OFF >/dev/null
fuzzers=()
for t in $targets; do fuzzers+=("fuzz_${t//-/_}"); done
cmake --build "$build" -j"${JOBS:-2}" --target "${fuzzers[@]}"

status=0
for t in $targets; do
  exe="$build/tests/fuzz/fuzz_${t//-/_}"
  seeds="$here/tests/fuzz/corpus/$t"
  work="$build/corpus/$t"          # grows while fuzzing; the seeds in the tree stay untouched
  art="$build/artifacts/$t/"
  mkdir -p "$work" "$art"
  extra=()
  [[ -d "$seeds" ]] && extra=("$seeds")
  # Shipped files of the parser's kind seed it too (libFuzzer cuts them to -max_len).
  case "$t" in
    batch-csv) cp "$here"/tests/data/batch/*.csv "$work"/ ;;
    motion-csv) cp "$here"/ground_classes/motions/G3_L1_1.csv "$work"/ ;;
    edition-yaml) cp "$here"/provisions/*.yaml "$work"/ && cp "$here"/tests/data/editions/*.yaml "$work"/ ;;
    ground-yaml) cp "$here"/ground_classes/*.yaml "$work"/ ;;
    motion-set-yaml) cp "$here"/motion_sets/*.yaml "$work"/ ;;
  esac
  echo "== fuzz $t for ${seconds}s"
  if ! UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
       "$exe" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
              -artifact_prefix="$art" -print_final_stats=1 "$work" "${extra[@]}" \
              >"$build/fuzz_$t.log" 2>&1; then
    echo "!! fuzz $t FAILED (log: $build/fuzz_$t.log, reproducer in $art)" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$build/fuzz_$t.log" | head -5 >&2 || true
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz_$t.log" | tail -2 || true
  fi
done
exit $status
