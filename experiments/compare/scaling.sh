#!/usr/bin/env bash
# Cost per particle-step against the particle count, and --jobs 1 against
# --jobs 2 (README.md in this folder):
#
#   bash experiments/compare/scaling.sh [--counts "207 414 ..."] [--duration T] [--samples S]
#                                       [--jobs-samples S2] [--jobs-duration T2] [--cpu C] [--out DIR]
#
# Part 1, one core (taskset -c C, --jobs 1): the default scene (theta 30,
# W 2, D 2, H 3) with N discs, in the 32 m box up to N = 2185 (the study's
# dense case, 84% of the placement capacity) and, above that, a box tall
# enough that N is at most 80% of the capacity `hopperlab check` reports, so
# the large counts are as dense as the 2185 case. Cost = wall / (N * steps),
# wall = /timing/wall_seconds of each sample (warm-up included), and the same
# from the process's CPU seconds (user + sys; with one sample, placement and
# HDF5 included), which a shared machine disturbs less.
# Part 2: the default scene, S2 samples of T2 s, with --jobs 1 and --jobs 2
# (no pinning): samples per hour = S2 * 3600 / wall of the whole run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cd "$root"

counts="207 414 1000 2185 5000 10000 20000"
duration=10
samples=1
jobs_samples=4
jobs_duration=20
cpu=0
out="$root/build/compare/scaling"
while (($#)); do
  case "$1" in
    --counts) counts="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --samples) samples="$2"; shift 2 ;;
    --jobs-samples) jobs_samples="$2"; shift 2 ;;
    --jobs-duration) jobs_duration="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done
hopperlab="${HOPPERLAB:-$root/build/experiments/hopperlab}"
[[ -x "$hopperlab" ]] || bash "$root/.ci/setup"
mkdir -p "$out"

scene_yaml() {  # name height count duration samples
  cat <<EOF
name: $1
scene:
  box: {width: 12, height: $2}
  hopper: {neck_width: 2, angle: 30}
  obstacle: {diameter: 2, height: 3}
  particles: {count: $3, diameter: 0.317, mass: 7.89}
  contact: {kn: 1.0e8, kt_over_kn: 0.1, friction: 0.2, gamma_n: 800, gamma_t: 80}
  gravity: 10
  refill: keep
run: {duration: $4, warmup: 5, dt: auto, samples: $5, seed: 1}
outputs: {results: results.h5}
EOF
}

capacity() {  # height
  scene_yaml probe "$1" 10 6 1 >"$out/probe.yaml"
  "$hopperlab" check "$out/probe.yaml" | awk '$1 == "base" {print $NF}'
}

h5val() {  # file dataset -> values, one a line
  h5dump -y -m %.10g -d "$2" "$1" | awk '/DATA \{/ {on = 1; next} on && /\}/ {exit} on {gsub(/,/, " "); for (i = 1; i <= NF; i++) print $i}'
}

echo "# $(date -Is) $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc --all) cores; load $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$out/machine.txt"
printf "%7s %7s %9s %5s %9s %17s %10s %14s %6s\n" N "Ly (m)" capacity fill steps "particle-steps/s" "ns/p-step" "ns/p-step CPU" load1 | tee "$out/scaling.txt"
for n in $counts; do
  ly=32
  cap=$(capacity $ly)
  if ((n > 2185)); then
    while ((n * 5 > cap * 4)); do ly=$((ly + 4)); cap=$(capacity $ly); done
  fi
  if ((n > cap)); then echo "N = $n does not fit (capacity $cap)" >&2; continue; fi
  d="$out/n$n"
  mkdir -p "$d"
  scene_yaml "scaling_n$n" "$ly" "$n" "$duration" "$samples" >"$d/scene.yaml"
  load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f "%U %S" -o "$d/time.txt" \
    taskset -c "$cpu" "$hopperlab" run "$d/scene.yaml" --out "$d" --jobs 1 --quiet >"$d/run.log" 2>&1
  cpu_s=$(awk '{print $1 + $2}' "$d/time.txt")
  dt=$(h5val "$d/results.h5" /dt | head -1)
  steps=$(awk -v T="$duration" -v dt="$dt" 'BEGIN {printf "%d", T / dt + 0.5}')
  h5val "$d/results.h5" /timing/wall_seconds | while read -r wall; do
    awk -v n="$n" -v ly="$ly" -v cap="$cap" -v s="$steps" -v w="$wall" -v c="$cpu_s" -v k="$samples" -v l="$load" \
      'BEGIN {printf "%7d %7d %9d %4.0f%% %9d %17.4g %10.2f %14.2f %6s\n", n, ly, cap, 100 * n / cap, s, n * s / w, 1e9 * w / (n * s), 1e9 * c / (k * n * s), l}'
  done | tee -a "$out/scaling.txt"
done

echo
echo "# --jobs 1 vs --jobs 2: default scene, $jobs_samples samples of $jobs_duration s" | tee "$out/jobs.txt"
scene_yaml jobs 32 414 "$jobs_duration" "$jobs_samples" >"$out/jobs.yaml"
declare -A sph
for j in 1 2 1 2; do
  load=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S %P" -o "$out/jobs$j.time" \
    "$hopperlab" run "$out/jobs.yaml" --out "$out/jobs$j" --jobs "$j" --quiet >"$out/jobs$j.log" 2>&1
  t1=$(date +%s.%N)
  rate=$(awk -v s="$jobs_samples" -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", s * 3600 / (b - a)}')
  echo "--jobs $j: $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", b - a}') s wall, $rate samples/hour, CPU use $(awk '{print $3}' "$out/jobs$j.time") (load before: $load)" | tee -a "$out/jobs.txt"
  sph[$j]="${sph[$j]:-} $rate"
done
awk -v a="${sph[1]}" -v b="${sph[2]}" 'BEGIN {n = split(a, x, " "); split(b, y, " "); for (i = 1; i <= n; i++) {s1 += x[i]; s2 += y[i]}; printf "samples/hour ratio jobs 2 / jobs 1: %.2f (target >= 1.8)\n", s2 / s1}' | tee -a "$out/jobs.txt"
