#!/bin/sh
# The headline performance set of docs/performance.md in one command: runs the benchmarks behind
# its tables and prints the ratios they are read as (each against a baseline or a ceiling measured
# in the same process), with the machine, the kernel path and the load.
#
#   bench/headline.sh [BUILD_DIR] [PATH...]
#
# BUILD_DIR: a Release build with the benchmarks (default: build). PATH: kernel paths to measure
# the oscillator bank on (RUNSAFE_KERNEL_PATH values; default: x86-64-v3 and the CPU's widest
# path). Needs python3. Takes a few minutes; on a shared machine only the ratios are stable.
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
paths=${*:-"x86-64-v3 automatic"}
bench="$build/bench"
for b in bench_spectrum bench_nomogram bench_assess bench_batch; do
  [ -x "$bench/$b" ] || { echo "headline: $bench/$b not built (cmake --build $build --target $b)" >&2; exit 2; }
done
out=$(mktemp -d "${TMPDIR:-/tmp}/runsafe-headline.XXXXXX")
trap 'rm -rf "$out"' EXIT

echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | tr -d ' '), $(nproc) CPUs"
echo "flags:   $(grep -m1 '^flags' /proc/cpuinfo | tr ' ' '\n' | grep -E '^(avx2|fma|avx512f|avx512dq)$' | tr '\n' ' ')"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (start)"

i=0
for p in $paths; do
  i=$((i + 1))
  RUNSAFE_KERNEL_PATH=$p "$bench/bench_spectrum" --benchmark_format=json --benchmark_min_time=0.2 \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_filter='BM_FmaPeak|BM_BankSdOnly_30k|BM_BankSvOnly_30k|BM_Bank_30k|BM_BankPath_30k|BM_ScalarLoop_30k' \
    > "$out/spectrum$i.json" 2>/dev/null
  echo "$p" > "$out/spectrum$i.path"
done
# The whole-job figures on the first path given (the CI machine kind's AVX2 path by default).
first=${paths%% *}
echo "$first" > "$out/jobs.path"
export RUNSAFE_KERNEL_PATH="$first"
"$bench/bench_nomogram" --benchmark_format=json --benchmark_filter='AllClasses' > "$out/nomogram.json" 2>/dev/null
"$bench/bench_assess" --benchmark_format=json --benchmark_filter='BM_ColdCli|BM_CliNomogram' > "$out/assess.json" 2>/dev/null
"$bench/bench_batch" --benchmark_format=json --benchmark_filter='BM_BatchProcess|BM_Batch_WarmEngine/' > "$out/batch.json" 2>/dev/null
# The cold check the way docs/performance.md records it: interleaved rounds, CPU times.
python3 "$(dirname "$0")/cold-rounds.py" --rounds 60 "$build/cli/runsafe" > "$out/cold.txt"
unset RUNSAFE_KERNEL_PATH
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (end)"

python3 - "$out" <<'EOF'
import json, os, sys
out = sys.argv[1]
def load(name):
    with open(os.path.join(out, name)) as f:
        return {b["name"]: b for b in json.load(f)["benchmarks"]}
def med(bs, name):
    return bs.get(name + "_median") or bs.get(name)
def find(bs, name):  # by the name before Google Benchmark's /iterations:N, /real_time suffixes
    for n, b in bs.items():
        if n.split("/iterations")[0].split("/real_time")[0] == name:
            return b
    return None
i = 1
print("\noscillator bank, 241 periods, 30,000 points (CPU time, medians of 3; of_bound: against the lanes the")
print("shifted form executes, 7 for SD or SV, 10 with SA; of_ceiling: against the plain 8-lane update, 10 with SA)")
while os.path.exists(os.path.join(out, f"spectrum{i}.json")):
    bs = load(f"spectrum{i}.json")
    path = open(os.path.join(out, f"spectrum{i}.path")).read().strip()
    fma = med(bs, "BM_FmaPeak")
    print(f"  RUNSAFE_KERNEL_PATH={path}: FMA probe {fma['GFLOPs']:.1f} GFLOP/s ({fma.get('label', '')})")
    for n in ["BM_BankSdOnly_30k", "BM_BankSvOnly_30k", "BM_Bank_30k", "BM_BankPath_30k/0/0", "BM_BankPath_30k/0/2",
              "BM_BankPath_30k/0/1", "BM_BankPath_30k/1/0", "BM_BankPath_30k/1/2", "BM_BankPath_30k/1/1",
              "BM_BankPath_30k/2/0", "BM_BankPath_30k/2/2", "BM_BankPath_30k/2/1", "BM_ScalarLoop_30k"]:
        b = med(bs, n)
        if not b or "osc_steps_per_s" not in b:
            continue
        label = b.get("label", "").split(" (")[0]
        print(f"    {n:24s} {b['osc_steps_per_s']/1e9:6.3f} G osc-steps/s  of_bound {b.get('of_bound', 0):.3f}"
              f"  of_ceiling {b.get('of_ceiling', 0):.3f}  [{label}]")
    i += 1
jp = open(os.path.join(out, 'jobs.path')).read().strip()
tag = f"[path {jp}; a whole job: no FMA ceiling, its target given]"
print(f"\nwhole jobs with RUNSAFE_KERNEL_PATH={jp} (wall times at this load: read the CPU times and ratios)")
bs = load("nomogram.json")
for n, b in bs.items():
    print(f"nomogram curves {n}: {b['real_time']:.0f} ms wall, {b['process_cpu_s']:.2f} s CPU, {b['threads']:.0f} thread(s)  {tag}")
bs = load("assess.json")
v = find(bs, "BM_ColdCliVersion")
for n in ["BM_ColdCliCheck", "BM_ColdCliCheck_G3", "BM_ColdCliCheck_G3_CachedResponses"]:
    b = find(bs, n)
    if b and v:
        print(f"cold {n}: {b['process_cpu_ms']:.1f} ms CPU vs --version {v['process_cpu_ms']:.1f} ms: "
              f"{b['process_cpu_ms']/v['process_cpu_ms']:.2f}x  (target <= 1.5x)  {tag}")
for n in ["BM_CliNomogram_Cold", "BM_CliNomogram_CachedResponses"]:
    b = find(bs, n)
    if b:
        print(f"`runsafe nomogram` {n}: {b['real_time']:.0f} ms wall, {b['process_cpu_ms']:.0f} ms CPU"
              + ("  (target <= 300 ms)" if "Cached" in n else "") + f"  {tag}")
bs = load("batch.json")
for n, b in bs.items():
    if n.startswith("BM_BatchProcess"):
        print(f"batch 100k rows {n} [{b.get('label', '')}]: {b['real_time']:.0f} ms wall, "
              f"{b['items_per_second']/1e3:.1f}k rows/s, {b['process_cpu_s']:.2f} s CPU = {100 / b['process_cpu_s']:.0f}k rows per CPU-second"
              f"  (target >= 100k rows/s, cold)  {tag}")
    elif n.startswith("BM_Batch_WarmEngine"):
        print(f"batch after the bank (warm engine, 100k rows incl. 1,000 traced assessments, {b.get('label', '')}): "
              f"{b['us_per_row_cpu']:.2f} us CPU/row  (target <= 2 us)  {tag}")
print("cold check, interleaved rounds (bench/cold-rounds.py; target <= 1.5x by CPU time):")
for line in open(os.path.join(out, "cold.txt")):
    print("  " + line.rstrip())
EOF
