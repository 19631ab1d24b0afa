#!/usr/bin/env bash
# The main job: install what is missing, build what a check needs (the CLI with the kernel and
# the built-in plugins — not the plugin modules, tests, benchmarks or Python package), and run a
# default assessment — the structure T_eq = 0.8 s on ground class G3, level L1, under the default
# edition — printing the verdict with its trace summary. Extra arguments go to `runsafe check`
# (e.g. --teq 1.2 --ground G5).
# The build's progress goes to stderr, the assessment to stdout.
# Exits 0 when the assessment ran (whatever the verdict), non-zero on an error.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" --cli >&2
if [ ! -f "$build/CMakeCache.txt" ]; then
  # A fresh folder gets the tools-only configuration; a folder already configured (e.g. by
  # scripts/test.sh) keeps its options, and only the tools' targets are brought up to date.
  echo "main: configuring $build (the CLI, the kernel and the built-in plugins; tests, benchmarks and Python off)" >&2
  log="$(mktemp)"
  # shellcheck disable=SC2086
  if ! cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
         -DRUNSAFE_WARNINGS_AS_ERRORS=ON -DRUNSAFE_BUILD_TESTS=OFF -DRUNSAFE_BUILD_BENCH=OFF \
         -DRUNSAFE_PYTHON=OFF ${CMAKE_ARGS:-} >"$log" 2>&1; then
    cat "$log" >&2; rm -f "$log"; exit 3
  fi
  rm -f "$log"
fi
# Only the `runsafe` executable (the kernel, the built-in plugins and the HTTP service inside):
# the plugin modules would compile the plugins' sources a second time for the same check (the
# built-ins are the same sources); scripts/test.sh and the package build them.
echo "main: building runsafe (the CLI with the kernel and the built-in plugins) in $build (${JOBS:-$(nproc)} jobs)" >&2
cmake --build "$build" -j"${JOBS:-$(nproc)}" --target runsafe >&2
echo "main: default assessment" >&2
rc=0
"$build/cli/runsafe" check --ground G3 --level L1 --teq 0.8 "$@" || rc=$?
# 1 (fail) and 2 (not applicable) are verdicts, not errors of the job.
[ "$rc" -le 2 ] && exit 0
exit "$rc"
