#!/usr/bin/env bash
# Measures a study folder's parts, each a reading of the scene at one hopper
# angle (one YAML file of the folder: the open hopper, a D scan and an H
# scan), and sets the recorded parts against the angle. The folders'
# run.sh call it:
#
#   parts.sh --folder DIR [--bin HOPPERLAB] [--out OUT] [--confirm-samples N] PART...
#   parts.sh --folder DIR [--bin HOPPERLAB] [--out OUT] --summary
#
# DIR is the study folder (experiments/study/best_reading, ...), a PART a
# file name of it without .yaml. OUT (default: out/<folder name>) holds the
# results files, out of git. For each part, every step resumable and
# skipped once done:
#   1. the scan: OUT/<part>/results.h5 (a killed scan continues where it
#      stopped when run again);
#   2. `hopperlab factorial` over it: the best D and best H of the scan and
#      the confirmation file that measures them again with fresh seeds
#      (run.seed + 1000), with the scan's samples or N of them;
#   3. the confirmation run, OUT/<part>/confirm/results.h5;
#   4. `hopperlab factorial` again, with the confirmation: the gains G_D and
#      G_H from the fresh seeds, each +- its combined standard error;
#   5. the record DIR/record/<part>/: the scan's report.md (with its cost)
#      and figures (as the part's file draws them now), the confirmation's
#      report as confirmation_report.md, points.csv (`hopperlab export
#      --per-point`: every point's A, A/d, Q +- its standard error),
#      samples.csv and confirmation_samples.csv (`hopperlab export`: every
#      sample's flowrate, of the scan and of the confirmation),
#      factorial.md and factorial.csv (the gains).
# --summary runs `hopperlab angles` over every part of DIR with a finished
# record (record/<part>/factorial.csv), with the published values of
# experiments/study/published.yaml, into OUT/angles/, and copies angles.md,
# angles.csv and the figures into DIR/record/angles/.
set -euo pipefail
study="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$study/../.." && pwd)"
bin="$root/build/experiments/hopperlab"
folder=""
out=""
confirm_samples=""
parts=()
summary=0
while (($#)); do
  case "$1" in
    --folder) folder="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --confirm-samples) confirm_samples="$2"; shift 2 ;;
    --summary) summary=1; shift ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    -*) echo "parts.sh: unknown flag '$1' (parts.sh --help)" >&2; exit 2 ;;
    *) parts+=("$1"); shift ;;
  esac
done
[[ -n "$folder" && -d "$folder" ]] || { echo "parts.sh: --folder names no folder: '$folder'" >&2; exit 2; }
folder="$(cd "$folder" && pwd)"
[[ "$folder" == "$study"/* ]] || { echo "parts.sh: $folder is not a folder of $study" >&2; exit 2; }
[[ -z "$confirm_samples" || "$confirm_samples" =~ ^[1-9][0-9]{0,3}$ ]] ||
  { echo "parts.sh: --confirm-samples takes a whole number from 1 to 9999, not '$confirm_samples'" >&2; exit 2; }
for part in "${parts[@]}"; do
  [[ -f "$folder/$part.yaml" ]] || { echo "parts.sh: no part '$part' in $folder" >&2; exit 2; }
done
[[ -n "$out" ]] || out="$root/out/$(basename "$folder")"
bin="$(realpath -m "$bin")"
out="$(realpath -m "$out")"
[[ -x "$bin" ]] || { echo "parts.sh: no hopperlab at $bin (build first: bash .ci/setup)" >&2; exit 2; }
# Paths relative to the repository, so records name files, not this
# machine's folders.
rel="${folder#"$root"/}"

if ((summary)); then
  cd "$root"
  recorded=()
  for f in "$rel"/record/*/factorial.csv; do
    [[ -f "$f" ]] || continue
    part="$(basename "$(dirname "$f")")"
    [[ -f "$rel/$part.yaml" ]] && recorded+=("$rel/$part.yaml")
  done
  ((${#recorded[@]})) || { echo "parts.sh: no part has a record in $rel/record yet" >&2; exit 2; }
  "$bin" angles "${recorded[@]}" --references experiments/study/published.yaml --out "$out/angles"
  mkdir -p "$rel/record/angles"
  cp "$out"/angles/angles.md "$out"/angles/angles.csv "$out"/angles/*.png "$rel/record/angles/"
  exit 0
fi
((${#parts[@]})) || { echo "parts.sh: name at least one part, or --summary (parts.sh --help)" >&2; exit 2; }

# A finished run has its results file and no journal left; `run --resume`
# would measure it again.
finished() { [[ -f "$1" && ! -f "$1.journal" ]]; }

for part in "${parts[@]}"; do
  dir="$out/$part"
  finished "$dir/results.h5" || "$bin" run "$folder/$part.yaml" --out "$dir" --resume --yes
  # Paths relative to the part's folder, so the record names files, not
  # this machine's folders.
  cd "$dir"
  if ! finished confirm/results.h5; then
    "$bin" factorial results.h5 --out factorial
    # One cell per part, so one confirmation file.
    files=(factorial/confirm/*.yaml)
    ((${#files[@]} == 1)) || { echo "parts.sh: expected one confirmation file in $dir/factorial/confirm" >&2; exit 1; }
    samples=()
    [[ -n "$confirm_samples" ]] && samples=(--samples "$confirm_samples")
    "$bin" run "${files[0]}" --out confirm --resume --yes "${samples[@]}"
  fi
  "$bin" factorial results.h5 --confirmed confirm/results.h5 --out factorial
  record="$folder/record/$part"
  mkdir -p "$record"
  # The figures as the part's file draws them (its plots may carry
  # published values added after the scan ran).
  "$bin" plot results.h5 --plots-from "$folder/$part.yaml" >/dev/null
  "$bin" export results.h5 --per-point --out points.csv
  "$bin" export results.h5 --out samples.csv
  "$bin" export confirm/results.h5 --out confirmation_samples.csv
  # The confirmation's report (its flowrates and cost), as this build writes it.
  "$bin" plot confirm/results.h5 >/dev/null
  cp confirm/report.md "$record/confirmation_report.md"
  cp report.md points.csv samples.csv confirmation_samples.csv ./*.png factorial/factorial.md factorial/factorial.csv "$record/"
  cd - >/dev/null
done
