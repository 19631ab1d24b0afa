#!/usr/bin/env bash
# The stability study of SI_L and PV_L (Luo 2008 Fig. 7; issue 21 item 5), regenerated:
# docs/derived/stability-study.md and .svg, from the per-point CSVs of these derivations:
#
#   rigid-rocking, wheel lift 25 mm      provisions/rtri-2006-si-envelope.yaml (absolute PV)
#                                        provisions/rtri-2006-pv-relative.yaml (relative PV)
#   coach, 25 mm lift / 70 mm lateral    provisions/rtri-2006-si-envelope-multibody.yaml
#     (lift governs at every T_eq)       provisions/rtri-2006-pv-relative-multibody.yaml
#   coach, 70 mm lateral only            docs/derived/study/coach-lateral70.yaml (study only:
#                                        lift_limit overridden to 1000 m, i.e. not checked)
#   the same on motion set paper11-plus5 docs/derived/study/*-plus5.* (16 motions)
#   Japanese-type car, 25 mm lift /     provisions/rtri-2006-si-envelope-japanese-type.yaml
#     70 mm lateral                      provisions/rtri-2006-pv-relative-japanese-type.yaml
#   Japanese-type car, 70 mm lateral     docs/derived/study/jp-lateral70.yaml
#     only                               (vehicles/shinkansen-200-type.yaml, issue 21 item 3)
#
# Usage: scripts/stability-study.sh [--rederive] [--only NAME,...] [--only-report]
#   --rederive     rerun every derivation (the shipped editions by their recorded commands), even
#                  when its CSV exists; a multibody derivation takes about 2 min on 2 idle cores
#   --only NAMES   consider only these derivations (comma-separated: an edition id, or a study
#                  input's name such as coach-lateral70, coach-plus5, jp-lateral70); no report
#   --only-report  run no derivation (the CSVs must exist)
# RUNSAFE=path/to/runsafe (default build/cli/runsafe); derivations run under `nice -n 19`.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNSAFE=${RUNSAFE:-build/cli/runsafe}
rederive=0 only_report=0 only=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --rederive) rederive=1 ;;
    --only-report) only_report=1 ;;
    --only) [[ $# -ge 2 ]] || { echo "$0: --only needs a list of names" >&2; exit 2; }
            only=",$2,"; shift ;;
    *) echo "usage: $0 [--rederive] [--only NAME,...] [--only-report]" >&2; exit 2 ;;
  esac
  shift
done
# wanted NAME: whether --only (if given) names NAME
wanted() { [[ -z $only || $only == *",$1,"* ]]; }
MB="--teq-min 0.1 --teq-max 2.5 --teq-step 0.05 --search-max-jump 3 --search-rel-tol 0.002 --search-probes 1.05,1.2"
study=docs/derived/study
mkdir -p "$study"

# derive CSV ARGS...: runs `runsafe derive ARGS` unless CSV exists (or --rederive)
derive() {
  local csv=$1; shift
  [[ $only_report == 1 ]] && return 0
  wanted "$(basename "$csv" .csv)" || return 0
  if [[ $rederive == 1 || ! -f $csv ]]; then
    echo "== runsafe derive $*" >&2
    nice -n 19 "$RUNSAFE" derive "$@" --quiet
  fi
}
# the recorded command of a shipped edition, run as recorded
shipped() {
  local ed=provisions/$1.yaml csv=docs/derived/$1.csv
  [[ $only_report == 1 ]] && return 0
  wanted "$1" || return 0
  if [[ $rederive == 1 || ! -f $csv ]]; then
    local cmd
    cmd=$(sed -n 's/^  command: "\(.*\)"$/\1/p' "$ed" | sed 's/\\"/"/g')
    echo "== $cmd" >&2
    eval "nice -n 19 \"$RUNSAFE\"${cmd#runsafe} --quiet"
  fi
}

shipped rtri-2006-si-envelope
shipped rtri-2006-pv-relative
shipped rtri-2006-si-envelope-multibody
shipped rtri-2006-pv-relative-multibody
derive $study/coach-lateral70.csv --motions motion_sets/paper11.yaml --vehicle multibody \
  --vehicle-config '{"lift_limit": 1000}' --index si --out $study/coach-lateral70.yaml \
  --id study-coach-lateral70 \
  --title "STUDY ONLY (not an edition): SI_L of the multibody coach with the 70 mm lateral criterion alone, motion set paper11" \
  --csv $study/coach-lateral70.csv --report $study/coach-lateral70-report.md $MB
# the motion set's influence: the same vehicles on 16 motions (relative PV from the rigid run)
derive $study/rigid-plus5.csv --motions motion_sets/paper11-plus5.yaml --vehicle rigid-rocking \
  --vehicle-config '{}' --index si --out $study/rigid-plus5.yaml --id study-rigid-plus5 \
  --title "STUDY ONLY (not an edition): rigid-rocking, motion set paper11-plus5" \
  --csv $study/rigid-plus5.csv --report $study/rigid-plus5-report.md \
  --teq-min 0.1 --teq-max 2.5 --teq-step 0.05
derive $study/rigid-plus5-relative.csv --motions motion_sets/paper11-plus5.yaml --vehicle rigid-rocking \
  --vehicle-config '{}' --index pv --pv-velocity relative --out $study/rigid-plus5-relative.yaml \
  --id study-rigid-plus5-relative \
  --title "STUDY ONLY (not an edition): rigid-rocking, relative PV, motion set paper11-plus5" \
  --csv $study/rigid-plus5-relative.csv --report $study/rigid-plus5-relative-report.md \
  --teq-min 0.1 --teq-max 2.5 --teq-step 0.05
if [[ ${STUDY_COACH_PLUS5:-1} == 1 ]]; then
  derive $study/coach-plus5.csv --motions motion_sets/paper11-plus5.yaml --vehicle multibody \
    --vehicle-config '{}' --index si --out $study/coach-plus5.yaml --id study-coach-plus5 \
    --title "STUDY ONLY (not an edition): multibody coach, motion set paper11-plus5" \
    --csv $study/coach-plus5.csv --report $study/coach-plus5-report.md $MB
fi

cases=(
  --case rigid-rocking "wheel lift 25 mm" docs/derived/rtri-2006-si-envelope.csv
  --case-relative rigid-rocking docs/derived/rtri-2006-pv-relative.csv
  --case-report rigid-rocking docs/derived/rtri-2006-si-envelope-report.md
  --case coach "wheel lift 25 mm (with 70 mm lateral; lift governs)" docs/derived/rtri-2006-si-envelope-multibody.csv
  --case-relative coach docs/derived/rtri-2006-pv-relative-multibody.csv
  --case-report coach docs/derived/rtri-2006-si-envelope-multibody-report.md
  --case coach-lateral "lateral 70 mm alone" $study/coach-lateral70.csv
  --case-report coach-lateral $study/coach-lateral70-report.md
)
# the Japanese-type car (issue 21 item 3): its shipped SI envelope and relative-PV editions, and a
# lateral-only study input whose relative PV_L is k x PV_rel of the crest (--relative-crest: k and
# the crest's PV_rel do not depend on the PV reading, test "the absolute and relative PV editions
# share k and the crest SI, and differ in PV"), so no relative derivation of that input is run
jpcfg_lat='{"vehicle_file": "vehicles/shinkansen-200-type.yaml", "lift_limit": 1000}'
JP="Japanese-type car (vehicles/shinkansen-200-type.yaml: calibrated to published behaviour, not a manufacturer's data; it misses the published derailment target of about >= 0.7 Hz and >= 10 cm, reaching 25 mm lift at 2.8-9.3 cm between 0.77 and 1.5 Hz)"
shipped rtri-2006-si-envelope-japanese-type
shipped rtri-2006-pv-relative-japanese-type
derive $study/jp-lateral70.csv --motions motion_sets/paper11.yaml --vehicle multibody --vehicle-config "$jpcfg_lat" \
  --index si --out $study/jp-lateral70.yaml --id study-jp-lateral70 \
  --title "STUDY ONLY (not an edition): SI_L of the $JP with the 70 mm lateral criterion alone, motion set paper11" \
  --csv $study/jp-lateral70.csv --report $study/jp-lateral70-report.md $MB
if [[ -n $only ]]; then echo "--only: no report written" >&2; exit 0; fi
cases+=(
  --case japanese-type "wheel lift 25 mm (with 70 mm lateral)" docs/derived/rtri-2006-si-envelope-japanese-type.csv
  --case-relative japanese-type docs/derived/rtri-2006-pv-relative-japanese-type.csv
  --case-report japanese-type docs/derived/rtri-2006-si-envelope-japanese-type-report.md
  --case japanese-type-lateral "lateral 70 mm alone" $study/jp-lateral70.csv
  --case-report japanese-type-lateral $study/jp-lateral70-report.md
)
python3 scripts/stability-compare.py --out docs/derived/stability-study --bootstrap 2000 --seed 20081012 \
  --relative-crest docs/derived/rtri-2006-pv-relative.csv "${cases[@]}"

plus5=(--case rigid-rocking "wheel lift 25 mm" $study/rigid-plus5.csv
       --case-relative rigid-rocking $study/rigid-plus5-relative.csv
       --case-report rigid-rocking $study/rigid-plus5-report.md)
if [[ -f $study/coach-plus5.csv ]]; then
  plus5+=(--case coach "wheel lift 25 mm (with 70 mm lateral)" $study/coach-plus5.csv
          --case-report coach $study/coach-plus5-report.md)
fi
python3 scripts/stability-compare.py --out docs/derived/stability-study-plus5 --bootstrap 2000 --seed 20081012 \
  --relative-crest $study/rigid-plus5-relative.csv "${plus5[@]}"
