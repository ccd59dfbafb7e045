#!/usr/bin/env bash
# hopperlab against LAMMPS on the default hopper scene, one core each,
# alternating sample by sample (README.md in this folder):
#
#   bash experiments/compare/run.sh [--samples S] [--duration T] [--cpu C] [--out DIR] [--first K]
#
# Installs LAMMPS from Debian if `lmp` is missing, builds hopperlab with
# .ci/setup if build/experiments/hopperlab is missing, builds the helpers in
# build/compare, then for each sample k: writes the scene for seed (seed + k),
# runs `hopperlab run` and LAMMPS on it pinned to core C (order swapped every
# sample), and prints particle-steps/s, flowrates and their agreement.
# Runs of the same samples repeat exactly (both codes are deterministic);
# summarize.py A/samples.tsv B/samples.tsv pools runs of different --first.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cd "$root"

samples=4
first=0       # --first K: samples K .. K+S-1 (seeds seed+K ...), to add samples to an earlier run
duration=20
cpu=0
out="$root/build/compare/run"
experiment="$here/default_scene.yaml"
while (($#)); do
  case "$1" in
    --samples) samples="$2"; shift 2 ;;
    --first) first="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --experiment) experiment="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift 2 ;;
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done

# --- LAMMPS -----------------------------------------------------------------
if ! command -v lmp >/dev/null 2>&1; then
  echo "installing LAMMPS (Debian package lammps)" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -qq lammps >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq lammps >/dev/null; }
fi
lmp_bin="$(command -v lmp)"
if [[ ! -x /usr/bin/time ]]; then  # GNU time, for hopperlab's CPU seconds
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq time >/dev/null 2>&1 ||
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq time >/dev/null; }
fi
cores="$(nproc --all)"
# Debian's LAMMPS is an Open MPI program; run as a singleton, one rank, one thread.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self OMP_NUM_THREADS=1

# --- hopperlab and the helpers ------------------------------------------------
hopperlab="${HOPPERLAB:-$root/build/experiments/hopperlab}"
if [[ ! -x "$hopperlab" ]]; then
  bash "$root/.ci/setup"
fi
scene_tool="$root/build/experiments/compare/lammps_scene"   # when the main build includes compare/
if [[ ! -x "$scene_tool" ]]; then
  scene_tool="$root/build/compare/lammps_scene"
  cmake -S "$here" -B "$root/build/compare" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$root/build/compare" -j"$cores" --target lammps_scene >/dev/null
fi

mkdir -p "$out"
rm -f "$out"/*.tsv
echo "# $(date -Is) $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs),  $cores cores; pinned to core $cpu; load $(cut -d' ' -f1-3 /proc/loadavg)" | tee "$out/machine.txt"
if rev=$(git -C "$root" rev-parse --short HEAD 2>/dev/null); then
  git -C "$root" diff --quiet HEAD -- sim 2>/dev/null || rev="$rev + uncommitted sim/ changes"
else
  rev="${HOPPERLAB_REV:-unknown (not a git checkout)}"
fi
echo "# $("$lmp_bin" -h 2>/dev/null | sed -n 's/^Large-scale.*Simulator - /LAMMPS /p' | head -1); hopperlab $rev" | tee -a "$out/machine.txt"

run_hopperlab() {  # dir
  local d="$1"
  /usr/bin/time -f "%U %S" -o "$d/hopperlab.time" \
    taskset -c "$cpu" "$hopperlab" run "$d/hopperlab.yaml" --out "$d/hopperlab" --jobs 1 --quiet >"$d/hopperlab.log" 2>&1
  local wall q cpu_s
  wall=$(h5dump -y -m %.10g -d /timing/wall_seconds "$d/hopperlab/results.h5" | sed -n 's/^ *\([-0-9.e+]*\) *$/\1/p' | head -1)
  q=$(h5dump -y -m %.10g -d /flowrate/samples "$d/hopperlab/results.h5" | sed -n 's/^ *\([-0-9.e+naN]*\) *$/\1/p' | head -1)
  cpu_s=$(awk '{print $1 + $2}' "$d/hopperlab.time")   # the whole process: placement, run, HDF5
  echo -e "hopperlab\t$k\t$N\t$steps\t$wall\t$cpu_s\t$q\t$(cut -d' ' -f1 /proc/loadavg)" >>"$out/samples.tsv"
}

run_lammps() {  # dir
  local d="$1"
  (cd "$d" && taskset -c "$cpu" "$lmp_bin" -in "$here/in.hopper" -var dir "$d" -log "$d/log.lammps" -screen none)
  local loops cpu_s iy0 iy1
  loops=$(awk '/^Loop time of/ {s += $4} END {printf "%.6f", s}' "$d/log.lammps")
  # LAMMPS's own "% CPU use" of each loop: CPU seconds = loop time * share.
  cpu_s=$(awk '/^Loop time of/ {t = $4} /% CPU use/ {s += t * ($1 + 0) / 100} END {printf "%.6f", s}' "$d/log.lammps")
  iy0=$(sed -n 's/^HOPPER_IY_START //p' "$d/log.lammps")
  iy1=$(sed -n 's/^HOPPER_IY_END //p' "$d/log.lammps")
  local q
  q=$(awk -v a="$iy0" -v b="$iy1" -v n="$nrest" -v dt="$dt" 'BEGIN {printf "%.10g", -(b - a) / (n * dt)}')
  echo -e "lammps\t$k\t$N\t$steps\t$loops\t$cpu_s\t$q\t$(cut -d' ' -f1 /proc/loadavg)" >>"$out/samples.tsv"
}

echo -e "code\tsample\tN\tsteps\twall_s\tcpu_s\tflowrate\tload1" >"$out/samples.tsv"
for ((k = first; k < first + samples; k++)); do
  d="$out/sample$k"
  rm -rf "$d"
  mkdir -p "$d"
  info=$("$scene_tool" "$experiment" "$d" --sample "$k" --duration "$duration")
  dt=$(sed -n 's/^variable dt *equal //p' "$d/params.lmp")
  nrest=$(sed -n 's/^variable nrest *equal //p' "$d/params.lmp")
  N=$(sed -n 's/^variable N *equal //p' "$d/params.lmp")
  steps=$(sed -n 's/.* steps=\([0-9]*\).*/\1/p' <<<"$info")
  if ((k % 2 == 0)); then order="hopperlab lammps"; else order="lammps hopperlab"; fi
  for code in $order; do
    "run_$code" "$d"
    tail -1 "$out/samples.tsv" | awk -F'\t' '{printf "sample %d %-9s %6.1f s wall %6.1f s CPU  %.3g particle-steps/s (%.3g per CPU s)  Q = %.2f /s  (load %s)\n", $2, $1, $5, $6, $3 * $4 / $5, $3 * $4 / $6, $7, $8}' >&2
  done
done

python3 "$here/summarize.py" "$out/samples.tsv" | tee "$out/summary.txt"
