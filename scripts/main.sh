#!/usr/bin/env bash
# The main job: install what is missing, build, and run a default check with its trace summary.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/build.sh" >/dev/null
exec "${BUILD_DIR:-$here/build}/cli/runsafe" spectrum "$@"
