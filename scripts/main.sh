#!/usr/bin/env bash
# The main job: install what is missing, build, and run a default assessment — the structure
# T_eq = 0.8 s on ground class G3, level L1, under the default edition — printing the verdict
# with its trace summary. Extra arguments go to `runsafe check` (e.g. --teq 1.2 --ground G5).
# Exits 0 when the assessment ran (whatever the verdict), non-zero on an error.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/build.sh" >/dev/null
rc=0
"${BUILD_DIR:-$here/build}/cli/runsafe" check --ground G3 --level L1 --teq 0.8 "$@" || rc=$?
# 1 (fail) and 2 (not applicable) are verdicts, not errors of the job.
[ "$rc" -le 2 ] && exit 0
exit "$rc"
