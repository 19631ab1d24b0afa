#!/usr/bin/env bash
# Regenerates the shipped design motions (G0-G5 x L1, L2-II, 3 each) with the exact commands
# recorded in each level's `generated_by`, then rewrites each level's `motions:` list with the new
# SHA-256 values. Run from the repository root:  ground_classes/regenerate.sh path/to/runsafe
set -euo pipefail
exe=${1:?usage: ground_classes/regenerate.sh path/to/runsafe}
dir=ground_classes
export RUNSAFE_GROUND_DIR=$dir
for yaml in "$dir"/G[0-9].yaml; do
  # Each level's command, exactly as recorded (single-quoted YAML scalar).
  grep -E "^    generated_by: 'runsafe motions generate " "$yaml" | sed -E "s/^    generated_by: '(.*)'$/\1/" |
  while read -r cmd; do
    level=$(sed -E 's/.*--level ([^ ]+).*/\1/' <<<"$cmd")
    out=$("$exe" ${cmd#runsafe })   # word splitting is intended: the recorded command line
    echo "$out" | grep -vE '^  - \{label' >&2
    list=$(echo "$out" | grep -E '^  - \{label' | sed 's/^/    /')
    tmp=$(mktemp)
    LIST="$list" awk -v lvl="$level" '
      /^  - id: / { cur = $3 }
      skip && /^      - \{label/ { next }
      { skip = 0 }
      cur == lvl && /^    motions:/ { print "    motions:"; print ENVIRON["LIST"]; skip = 1; next }
      { print }' "$yaml" > "$tmp"
    mv "$tmp" "$yaml"
  done
done
