#!/usr/bin/env bash
# Where the time of a hopperlab step goes (README.md in this folder):
#
#   bash experiments/compare/profile.sh [--scene FILE.yaml] [--duration T] [--settle S] [--cpu C] [--out DIR]
#
# 1. A sampling profile of `hopperlab run FILE` (one sample, T simulated seconds, warm-up included)
#    with perf (software cpu-clock event: this VM has no hardware counters), or with
#    valgrind --tool=callgrind on a shorter run when perf cannot record.
# 2. stages_bench (Google Benchmark, stages_bench.cpp): each stage of the step timed on
#    the state after S simulated seconds, and the per-step budget with the
#    neighbour rebuild amortised over the measured steps per rebuild.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cd "$root"
scene="$here/default_scene.yaml"
duration=20
settle=10
cpu=0
out="$root/build/compare/profile"
while (($#)); do
  case "$1" in
    --scene) scene="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --settle) settle="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,11p "$0"; exit 0 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done
hopperlab="${HOPPERLAB:-$root/build/experiments/hopperlab}"
[[ -x "$hopperlab" ]] || bash "$root/.ci/setup"
stages="$root/build/experiments/compare/stages_bench"
if [[ ! -x "$stages" ]]; then
  stages="$root/build/compare/stages_bench"
  cmake -S "$here" -B "$root/build/compare" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$root/build/compare" -j"$(nproc --all)" --target stages_bench >/dev/null
fi
mkdir -p "$out"
echo "# $(date -Is) $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc --all) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"

echo "## 1. sampling profile: hopperlab run $(basename "$scene") --samples 1 --duration $duration, core $cpu"
if perf record -e cpu-clock -F 1000 -o "$out/perf.data" -- \
     taskset -c "$cpu" "$hopperlab" run "$scene" --out "$out/run" --jobs 1 --samples 1 --duration "$duration" --quiet \
     >"$out/perf.log" 2>&1; then
  perf report -i "$out/perf.data" --no-children --sort symbol --stdio 2>/dev/null |
    awk '/^ +[0-9.]+%/ {sub(/ +- +- *$/, ""); print}' | head -20 | tee "$out/perf.txt"
else
  echo "(perf cannot record here: callgrind on 6 s instead)"
  valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" \
    "$hopperlab" run "$scene" --out "$out/run" --jobs 1 --samples 1 --duration 6 --quiet >"$out/callgrind.log" 2>&1
  callgrind_annotate "$out/callgrind.out" 2>/dev/null | sed -n '1,40p' | tee "$out/callgrind.txt"
fi

echo
echo "## 2. stages after $settle s of flow (stages_bench, core $cpu)"
taskset -c "$cpu" "$stages" "$scene" --settle "$settle" --benchmark_min_time=1 \
  --benchmark_out="$out/stages.json" --benchmark_out_format=json >"$out/stages.txt" 2>&1
grep '^#' "$out/stages.txt"
python3 - "$out/stages.json" "$out/stages.txt" <<'EOF'
import json, re, sys
bench = {b["name"]: b["cpu_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]}  # ns
header = open(sys.argv[2]).read()
per_rebuild = float(re.search(r"([0-9.]+) steps per neighbour rebuild", header).group(1))
n = int(re.search(r"N = (\d+)", header).group(1))
rows = [
    ("pair forces (disc-disc candidates)", bench["pair_forces"]),
    ("wall forces (segments + corners + obstacle)", bench["segment_forces"] + bench["corner_forces"] + bench["obstacle_forces"]),
    ("skin check (needsRebuild, every step)", bench["needs_rebuild"]),
    (f"neighbour rebuild ({bench['rebuild'] / 1e3:.1f} us, every {per_rebuild:.0f} steps)", bench["rebuild"] / per_rebuild),
    ("integration (2 half-kicks, drift, force reset; replica)", bench["integrate_replica"] - bench["integrate_copy_overhead"]),
]
step = bench["step"]
print(f"\n{'stage':<58} {'ns/step':>9} {'% of step':>9} {'ns/particle-step':>16}")
for name, t in rows:
    print(f"{name:<58} {t:>9.0f} {100 * t / step:>8.1f}% {t / n:>16.2f}")
rest = step - sum(t for _, t in rows)
print(f"{'rest (World::step minus the stages above)':<58} {rest:>9.0f} {100 * rest / step:>8.1f}% {rest / n:>16.2f}")
print(f"{'whole step (World::step)':<58} {step:>9.0f} {100.0:>8.1f}% {step / n:>16.2f}  -> {1e9 * n / step:.3g} particle-steps/s")
EOF
