#!/usr/bin/env bash
# The best reading at study fidelity, one part (one reading at one hopper
# angle) at a time (experiments/study/README.md, "The best reading at
# study fidelity").
#
#   run.sh [--bin HOPPERLAB] [--out DIR] PART...   measure each part, resumable
#   run.sh [--bin HOPPERLAB] --summary               every recorded part against the
#                                                    angle, into record/angles/
#
# A PART is a file name of this folder without .yaml: mu0.3_theta26 (the
# verdict factorial's best reading, disc friction 0.3) ... mu0.2_theta55
# (the same with the published friction 0.2), about 1.4 core-hours each
# (40-60 min on 2 cores). For each part, every step resumable and skipped
# once done:
#   1. the scan: DIR/<part>/results.h5 (a killed scan continues where it
#      stopped when run again);
#   2. `hopperlab factorial` over it: the best D and best H of the scan and
#      the confirmation file that measures them again with fresh seeds;
#   3. the confirmation run, DIR/<part>/confirm/results.h5;
#   4. `hopperlab factorial` again, with the confirmation: the gains G_D and
#      G_H from the fresh seeds, each +- its combined standard error.
# The small summary goes to record/<part>/ beside this script: the scan's
# report.md and figures, points.csv (`hopperlab export --per-point`: every
# point's A, A/d, Q +- its standard error), samples.csv and
# confirmation_samples.csv (`hopperlab export`: every sample's flowrate,
# of the scan and of the confirmation), factorial.md and factorial.csv
# (the gains). Results files stay in DIR (default: out/best_reading), out
# of git. --summary runs `hopperlab angles` over every part with a finished
# record (record/<part>/factorial.csv), with the published values of
# published.yaml, into DIR/angles/, and copies angles.md, angles.csv and the
# figures into record/angles/.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
bin="$root/build/experiments/hopperlab"
out="$root/out/best_reading"
parts=()
summary=0
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --summary) summary=1; shift ;;
    -h|--help) sed -n '2,32p' "$0"; exit 0 ;;
    *) [[ -f "$here/$1.yaml" ]] || { echo "run.sh: no part '$1' in $here" >&2; exit 2; }
       parts+=("$1"); shift ;;
  esac
done
bin="$(realpath -m "$bin")"
out="$(realpath -m "$out")"
[[ -x "$bin" ]] || { echo "run.sh: no hopperlab at $bin (build first: bash .ci/setup)" >&2; exit 2; }

if ((summary)); then
  # Paths relative to the repository, so the record names files, not this
  # machine's folders.
  cd "$root"
  rel="experiments/study/best_reading"
  recorded=()
  for f in "$rel"/record/*/factorial.csv; do
    [[ -f "$f" ]] || continue
    part="$(basename "$(dirname "$f")")"
    [[ -f "$rel/$part.yaml" ]] && recorded+=("$rel/$part.yaml")
  done
  ((${#recorded[@]})) || { echo "run.sh: no part has a record in $rel/record yet" >&2; exit 2; }
  "$bin" angles "${recorded[@]}" --references "$rel/published.yaml" --out "$out/angles"
  mkdir -p "$rel/record/angles"
  cp "$out"/angles/angles.md "$out"/angles/angles.csv "$out"/angles/*.png "$rel/record/angles/"
  exit 0
fi
((${#parts[@]})) || { echo "run.sh: name at least one part (run.sh --help)" >&2; exit 2; }

for part in "${parts[@]}"; do
  dir="$out/$part"
  # A finished scan has its results file and no journal left; `run --resume`
  # would measure it again.
  if [[ ! -f "$dir/results.h5" || -f "$dir/results.h5.journal" ]]; then
    "$bin" run "$here/$part.yaml" --out "$dir" --resume --yes
  fi
  # Paths relative to the part's folder, so the record names files, not
  # this machine's folders.
  cd "$dir"
  confirmed=()
  [[ -f confirm/results.h5 && ! -f confirm/results.h5.journal ]] && confirmed=(--confirmed confirm/results.h5)
  "$bin" factorial results.h5 "${confirmed[@]}" --out factorial
  if ((${#confirmed[@]} == 0)); then
    # One cell per part, so one confirmation file.
    files=(factorial/confirm/*.yaml)
    ((${#files[@]} == 1)) || { echo "run.sh: expected one confirmation file in $dir/factorial/confirm" >&2; exit 1; }
    if [[ ! -f confirm/results.h5 || -f confirm/results.h5.journal ]]; then
      "$bin" run "${files[0]}" --out confirm --resume --yes
    fi
    "$bin" factorial results.h5 --confirmed confirm/results.h5 --out factorial
  fi
  record="$here/record/$part"
  mkdir -p "$record"
  # The figures as this folder's file draws them (its plots may carry
  # published values added after the scan ran).
  "$bin" plot results.h5 --plots-from "$here/$part.yaml" >/dev/null
  "$bin" export results.h5 --per-point --out points.csv
  "$bin" export results.h5 --out samples.csv
  "$bin" export confirm/results.h5 --out confirmation_samples.csv
  cp report.md points.csv samples.csv confirmation_samples.csv ./*.png factorial/factorial.md factorial/factorial.csv "$record/"
  cd - >/dev/null
done
