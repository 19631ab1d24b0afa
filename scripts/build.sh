#!/usr/bin/env bash
# Configures and builds runsafe (warnings are errors). BUILD_DIR and CMAKE_ARGS may be set.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build="${BUILD_DIR:-$here/build}"
# shellcheck disable=SC2086
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
      -DRUNSAFE_WARNINGS_AS_ERRORS=ON ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"${JOBS:-$(nproc)}"
