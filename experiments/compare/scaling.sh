#!/usr/bin/env bash
# Cost per particle-step against the particle count, and --jobs 1 against
# --jobs 2 (README.md in this folder):
#
#   bash experiments/compare/scaling.sh [--counts "207 414 ..."] [--warmup W] [--duration T]
#                                       [--fill study|F] [--jobs-samples S2] [--jobs-duration T2]
#                                       [--neck W] [--cpu C] [--out DIR] [--refit]
#
# Part 1, one core (taskset -c C): the default scene (theta 30, W 2, D 2,
# H 3) with N discs, timed by scaling_probe (scaling_probe.cpp) over the
# measured window [W, T] of point 0 sample 0 (W = 5 s by default, the
# study's warm-up; a tall box needs longer to reach steady flow: its discs
# fall far before the heap forms), with a census of the closed contacts every
# 0.1 s (Z = closed contacts per disc). Z and the cost in the window's two
# halves are printed too: if they differ, the flow was not steady. The box:
#   --fill study (default): the study's 32 m box up to N = 2185 (its dense
#     case, 84% of the placement capacity) and, above that, a box tall enough
#     that N is at most 80% of the capacity `hopperlab check` reports;
#   --fill F (a fraction, e.g. 0.8): every N in the box whose height (in 1 m
#     steps from 32 m) first brings N to F of the capacity, so every count is
#     about equally dense.
# Then a least-squares fit over the rows of CPU ns per particle-step =
# a + b Z: the cost of a disc and of each of its closed contacts. If the
# engine's cost per unit of work did not depend on N, every row is on that
# line; "measured / fit" says how far each one is.
# --neck W: the neck width (default 2 m, the study's). --neck 0.6 (under two
# disc diameters) clogs at once: every count settles into a static packing of
# the same density (Z ~4, no refills, no rebuilds), which separates the
# engine's cost per particle-step from the flowing scene's changing density.
# --refit: measure nothing, fit and print the rows already in DIR/rows.txt
# (rows measured by several runs, e.g. one per core, concatenated there).
# Where rows.txt holds the same N more than once, the fastest row is kept
# and "runs" says how many there were: on a shared host other tenants only
# ever slow a run down, by up to 30% for minutes at a time (as measured), so
# the fastest of repeated runs is the engine's cost.
# Part 2: the default scene, S2 samples of T2 s, with --jobs 1 and --jobs 2
# (no pinning): samples per hour = S2 * 3600 / wall of the whole run;
# --jobs-samples 0 skips it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cd "$root"

counts="207 414 1000 2185 5000 10000 20000"
duration=10
warmup=5
neck=2
refit=0
jobs_samples=4
jobs_duration=20
cpu=0
fill=study
out="$root/build/compare/scaling"
while (($#)); do
  case "$1" in
    --counts) counts="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --neck) neck="$2"; shift 2 ;;
    --refit) refit=1; shift ;;
    --jobs-samples) jobs_samples="$2"; shift 2 ;;
    --jobs-duration) jobs_duration="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --fill) fill="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,36p "$0"; exit 0 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done
hopperlab="${HOPPERLAB:-$root/build/experiments/hopperlab}"
[[ -x "$hopperlab" ]] || bash "$root/.ci/setup"
probe="$root/build/compare/scaling_probe"
if [[ ! -x "$probe" || "$probe" -ot "$here/scaling_probe.cpp" ]]; then
  cmake -S "$here" -B "$root/build/compare" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$root/build/compare" -j"$(nproc --all)" --target scaling_probe >/dev/null
fi
mkdir -p "$out"

scene_yaml() {  # name height count duration samples [warmup]
  cat <<EOF
name: $1
scene:
  box: {width: 12, height: $2}
  hopper: {neck_width: $neck, angle: 30}
  obstacle: {diameter: 2, height: 3}
  particles: {count: $3, diameter: 0.317, mass: 7.89}
  contact: {kn: 1.0e8, kt_over_kn: 0.1, friction: 0.2, gamma_n: 800, gamma_t: 80}
  gravity: 10
  refill: keep
run: {duration: $4, warmup: ${6:-5}, dt: auto, samples: $5, seed: 1}
outputs: {results: results.h5}
EOF
}

capacity() {  # height
  scene_yaml probe "$1" 10 6 1 >"$out/probe.yaml"
  "$hopperlab" check "$out/probe.yaml" | awk '$1 == "base" {print $NF}'
}

box_height() {  # count -> "Ly capacity" for the chosen --fill
  local n=$1 ly=32 cap
  cap=$(capacity $ly)
  if [[ "$fill" == study ]]; then
    if ((n > 2185)); then
      while ((n * 5 > cap * 4)); do ly=$((ly + 4)); cap=$(capacity $ly); done
    fi
  else
    # capacity grows with Ly: walk 1 m at a time towards fill F and stop at
    # the first height past it (never at one that cannot hold N).
    local want
    want=$(awk -v n="$n" -v f="$fill" 'BEGIN {printf "%d", n / f}')
    if ((cap > want)); then
      while ((ly > 9)); do
        local c2; c2=$(capacity $((ly - 1)))
        ((c2 < n)) && break
        ly=$((ly - 1)); cap=$c2
        ((cap <= want)) && break
      done
    else
      while ((cap < want)); do ly=$((ly + 1)); cap=$(capacity $ly); done
    fi
  fi
  echo "$ly $cap"
}

rows="$out/rows.txt"
if ((refit == 0)); then
  echo "# $(date -Is) $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc --all) cores; load $(cut -d' ' -f1-3 /proc/loadavg); fill $fill; neck $neck m; window [$warmup, $duration] s" | tee "$out/machine.txt"
  : >"$rows"
  for n in $counts; do
    read -r ly cap < <(box_height "$n")
    if ((n > cap)); then echo "N = $n does not fit (capacity $cap)" >&2; continue; fi
    d="$out/n$n"
    mkdir -p "$d"
    scene_yaml "scaling_n$n" "$ly" "$n" "$duration" 1 "$warmup" >"$d/scene.yaml"
    load=$(cut -d' ' -f1 /proc/loadavg)
    taskset -c "$cpu" "$probe" "$d/scene.yaml" >"$d/probe.txt"
    # N dt steps wall cpu ns_wall ns_cpu Z cand/disc steps/rebuild refills
    echo "$ly $cap $load $(tail -1 "$d/probe.txt")" >>"$rows"
  done
fi
# Fit ns_cpu = a + b Z over the rows, then print the table with measured / fit.
[[ -s "$rows" ]] && awk '
  {i = ($4 in row) ? row[$4] : 0
   if (i == 0) {i = row[$4] = ++k; runs[i] = 0}
   ++runs[i]
   if (runs[i] > 1 && $10 >= nsc[i]) next  # keep the fastest run of this N
   ly[i] = $1; cap[i] = $2; load[i] = $3; n[i] = $4; steps[i] = $6; nsw[i] = $9; nsc[i] = $10
   z[i] = $11; cand[i] = $12; spr[i] = $13; z1[i] = $15; z2[i] = $16; ns1[i] = $17; ns2[i] = $18}
  END {
    for (i = 1; i <= k; i++) {sz += z[i]; sy += nsc[i]; szz += z[i] * z[i]; szy += z[i] * nsc[i]}
    den = k * szz - sz * sz
    b = den > 0 ? (k * szy - sz * sy) / den : 0; a = (sy - b * sz) / k
    printf "%7s %7s %9s %5s %9s %6s %8s %8s %10s %10s %8s %8s %6s %13s %15s %4s\n", "N", "Ly (m)", "capacity", "fill",
           "steps", "Z", "cand/disc", "steps/rb", "ns (wall)", "ns (CPU)", "fit", "meas/fit", "load1",
           "Z 1st|2nd", "ns 1st|2nd", "runs"
    for (i = 1; i <= k; i++) {
      f = a + b * z[i]
      printf "%7d %7d %9d %4.0f%% %9d %6.2f %8.2f %8.1f %10.2f %10.2f %8.2f %8.2f %6s %6.2f|%-6.2f %7.2f|%-7.2f %4d\n",
             n[i], ly[i], cap[i], 100 * n[i] / cap[i], steps[i], z[i], cand[i], spr[i], nsw[i], nsc[i], f,
             nsc[i] / f, load[i], z1[i], z2[i], ns1[i], ns2[i], runs[i]
    }
    printf "fit over %d rows: CPU ns per particle-step = %.2f + %.2f Z (Z = closed contacts per disc)\n", k, a, b
  }' "$rows" | tee "$out/scaling.txt"

((jobs_samples > 0 && refit == 0)) || exit 0  # --jobs-samples 0 or --refit: part 1 only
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
