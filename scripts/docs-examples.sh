#!/usr/bin/env bash
# Regenerates the worked examples of docs/cli.md and README.md by running the commands they show, or
# (--check) fails when a shown output differs from what the tool prints now.
#
#   scripts/docs-examples.sh            # rewrite the examples in place
#   scripts/docs-examples.sh --check    # exit 1 and print a diff if any example is stale
#
# An example is a fenced block between marker comments:
#
#   <!-- example -->
#   ```console
#   $ runsafe check --ground G3 --teq 0.8
#   (output, regenerated)
#   $ echo $?
#   1
#   ```
#   <!-- /example -->
#
# Only lines starting with "$ " are kept; everything else in the block is the commands' output
# (stdout and stderr, as a terminal shows them). The commands run in a scratch directory holding
# copies of provisions/ and docs/examples/ (so they read as typed at the top of the tree, and
# whatever they write or edit stays in the scratch directory), with the build's runsafe first on
# PATH. Outputs are
# made machine-independent: the source tree's path is replaced by "." and wall times by "…".
# RUNSAFE (the executable) and BUILD_DIR may be set.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
exe="${RUNSAFE:-$build/cli/runsafe}"
mode="write"
[[ "${1:-}" == "--check" ]] && mode="check"
if [[ ! -x "$exe" ]]; then
  echo "docs-examples: runsafe not found at $exe (build first, or set RUNSAFE)" >&2
  exit 3
fi

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/bin" "$scratch/work"
ln -s "$exe" "$scratch/bin/runsafe"
# The commands are written as typed at the top of the source tree: the files they name by a
# relative path are copied there (copies, not links: an example may edit its copy).
mkdir -p "$scratch/work/docs"
cp -r "$here/provisions" "$scratch/work/provisions"
cp -r "$here/docs/examples" "$scratch/work/docs/examples"
mkdir -p "$scratch/work/data"
cp -r "$here/data/records" "$scratch/work/data/records"

# Runs one shown command line in the scratch directory; prints its output, normalised.
run_one() {
  local cmd="$1"
  (cd "$scratch/work" && PATH="$scratch/bin:$PATH" bash -c "$cmd" 2>&1; echo "__rc=$?") |
    sed -e "s#$here/#./#g" -e "s#$here#.#g" -e "s#$scratch/work/##g" -e "s#$scratch/work#.#g" \
        -E -e 's/(distinct requests? assessed, )[0-9.]+ s/\1… s/' \
           -e 's/(crest responses, )[0-9.]+ s/\1… s/'
}

regen() {
  local file="$1" in_example=0 in_fence=0 last_rc=0
  while IFS= read -r line || [[ -n "$line" ]]; do
    if [[ "$line" == "<!-- example -->" ]]; then
      in_example=1; printf '%s\n' "$line"; continue
    fi
    if [[ "$line" == "<!-- /example -->" ]]; then
      in_example=0; in_fence=0; printf '%s\n' "$line"; continue
    fi
    if (( in_example )); then
      if [[ "$line" == '```'* ]]; then
        in_fence=$(( 1 - in_fence )); printf '%s\n' "$line"; continue
      fi
      if (( in_fence )) && [[ "$line" == '$ '* ]]; then
        printf '%s\n' "$line"
        local cmd="${line#\$ }"
        if [[ "$cmd" == 'echo $?' ]]; then
          printf '%s\n' "$last_rc"
          continue
        fi
        local out
        out="$(run_one "$cmd")"
        last_rc="${out##*__rc=}"
        out="${out%__rc=*}"
        out="${out%$'\n'}"
        [[ -n "$out" ]] && printf '%s\n' "$out"
        continue
      fi
      (( in_fence )) && continue  # old output: dropped, regenerated above
    fi
    printf '%s\n' "$line"
  done < "$file"
}

status=0
for doc in docs/cli.md README.md; do
  src="$here/$doc"
  new="$scratch/$(basename "$doc").new"
  regen "$src" > "$new"
  if [[ "$mode" == "check" ]]; then
    if ! diff -u "$src" "$new" > "$scratch/diff" ; then
      echo "docs-examples: $doc is stale (regenerate with scripts/docs-examples.sh):" >&2
      cat "$scratch/diff" >&2
      status=1
    fi
  else
    cp "$new" "$src"
  fi
done
exit $status
