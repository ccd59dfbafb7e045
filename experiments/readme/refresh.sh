#!/usr/bin/env bash
# Regenerates what README quotes, with the current build, part by part:
#
#   refresh.sh [--bin HOPPERLAB] PART...
#
#   default   the default experiment: runs experiments/default.yaml (16
#             samples of 40 s; about 2 min on 2 idle cores, 4-6 min on a
#             loaded 2-core machine), rewrites README's table between the
#             "refresh:default" markers with what the run printed, and copies
#             its panel, flowrate and velocity-density figures into
#             assets/readme/.
#   verdict   the verdict factorial's record (README, "The verdict
#             factorial"): experiments/study/verdict_factorial/run.sh --summary
#             over the finished parts in --out (default out/verdict_factorial);
#             seconds, once the parts are run (hours: see that script).
#
# The other measured sections name their own script beside the numbers:
# experiments/compare/run.sh and scaling.sh (Speed, the LAMMPS cross-check),
# `hopperlab accuracy experiments/error_vs_runtime.yaml` (Accuracy and cost),
# the study files of experiments/study/ (Reproduction record), and the
# timed runs (/usr/bin/time -v) quoted under Trajectories and the movie command.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="$root/build/experiments/hopperlab"
out="$root/out/verdict_factorial"
parts=()
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n "2,22p" "$0"; exit 0 ;;
    default|verdict) parts+=("$1"); shift ;;
    *) echo "refresh.sh: unknown part '$1' (default, verdict)" >&2; exit 2 ;;
  esac
done
((${#parts[@]})) || { echo "refresh.sh: name a part: default, verdict" >&2; exit 2; }
bin="$(realpath -m "$bin")"
[[ -x "$bin" ]] || { echo "refresh.sh: no hopperlab at $bin (build first: bash .ci/setup)" >&2; exit 2; }

# Replaces the lines between <!-- refresh:NAME --> and <!-- /refresh:NAME -->
# in README.md with the file $2 (written beside and renamed).
replace_block() {
  local name="$1" body="$2" readme="$root/README.md"
  grep -q "^<!-- refresh:$name -->\$" "$readme" || { echo "refresh.sh: README has no refresh:$name marker" >&2; exit 1; }
  awk -v start="<!-- refresh:$name -->" -v stop="<!-- /refresh:$name -->" -v body="$body" '
    $0 == start { print; while ((getline line < body) > 0) print line; skip = 1; next }
    $0 == stop { skip = 0 }
    !skip { print }' "$readme" > "$readme.new"
  mv "$readme.new" "$readme"
}

for part in "${parts[@]}"; do
  case "$part" in
    default)
      run="$root/out/readme/default"
      log="$(mktemp)"
      start=$(date +%s)
      "$bin" run "$root/experiments/default.yaml" --out "$run" --fresh --yes --quiet > "$log"
      seconds=$(( $(date +%s) - start ))
      {
        echo '```'
        sed -n '/^point /,/^results:/p' "$log" | grep -v '^results:'
        echo '```'
        echo
        echo "Printed by \`$("$bin" --version | head -1)\` on $(date -u +%Y-%m-%d) ($(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at the end; the run took ${seconds} s): \`bash experiments/readme/refresh.sh default\`."
      } > "$log.block"
      replace_block default "$log.block"
      cp "$run/panel_sample000_t0020.000.png" "$root/assets/readme/default_panel.png"
      cp "$run/flowrate_vs_obstacle_diameter.png" "$root/assets/readme/default_flowrate.png"
      cp "$run/velocity_density.png" "$root/assets/readme/default_velocity_density.png"
      rm -f "$log" "$log.block"
      echo "refresh.sh: README's default table and assets/readme/default_*.png regenerated (${seconds} s)" ;;
    verdict)
      bash "$root/experiments/study/verdict_factorial/run.sh" --bin "$bin" --out "$out" --summary ;;
  esac
done
