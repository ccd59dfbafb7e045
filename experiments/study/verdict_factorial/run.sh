#!/usr/bin/env bash
# The verdict factorial, part by part (experiments/study/README.md, "The
# verdict factorial").
#
#   run.sh [--bin HOPPERLAB] [--out DIR] PART...   run each part's scan, resumable
#   run.sh [--bin HOPPERLAB] [--out DIR] --confirm  run every confirmation file written so far
#   run.sh [--bin HOPPERLAB] [--out DIR] [--recorded CSV] --summary
#                                                    the cell table and effects into record/
#   run.sh [--bin HOPPERLAB] [--out DIR] --summary PART... --as NAME
#                                                    the same over those parts alone (a smaller
#                                                    full factorial), into record/NAME/
#   run.sh [--bin HOPPERLAB] [--out DIR] [--recorded CSV] --summary --half-fraction minus|plus
#                                                    the effects from the half fraction
#                                                    I = -ABCDE or +ABCDE of every finished
#                                                    cell, into record/half_fraction_<sign>/
#
# A PART is a file name of this folder without .yaml (thick_wall_same_rest,
# ...), four cells, about 1.1 core-hours (35-45 min on 2 cores); or one
# cell of cells/ (cells/thin_wall_0.5_rest_mu0.2_effective, about 0.3
# core-hours): a part's cells one at a time, each file naming its half
# fraction. Run a cell's part file or its cell file, not both (a cell
# measured twice is refused by the summary). Results go
# to DIR/<part>/results.h5 (default DIR: out/verdict_factorial); a killed
# part continues where it stopped when run again. --summary runs
# `hopperlab factorial` over every finished part and confirmation, writes
# DIR/factorial/ (with confirm/<cell>.yaml for the cells still to confirm)
# and copies factorial.md and factorial.csv into record/ beside this script,
# the small summary that experiments/study/README.md quotes
# (experiments/readme/refresh.sh verdict rewrites its tables from it).
# record/factorial.csv is also the table of every cell measured so far: a
# summary (but one of --as) takes from it, as `hopperlab factorial
# --recorded`, the cells whose scans are not in DIR (results files stay out
# of git), and a scan in DIR replaces its cell's row; --recorded CSV reads
# another table instead. With no scan in DIR the summary is redrawn from
# the recorded table alone (its figures as the code draws them now).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
bin="$root/build/experiments/hopperlab"
out="$root/out/verdict_factorial"
parts=()
mode=scan
name=""
fraction=""
recorded="$here/record/factorial.csv"
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --confirm) mode=confirm; shift ;;
    --summary) mode=summary; shift ;;
    --as) name="$2"; shift 2 ;;
    --recorded) recorded="$(realpath -m "$2")"; shift 2
       [[ -f "$recorded" ]] || { echo "run.sh: no table $recorded" >&2; exit 2; } ;;
    --half-fraction) fraction="$2"; shift 2
       [[ "$fraction" == minus || "$fraction" == plus ]] || { echo "run.sh: --half-fraction minus or plus" >&2; exit 2; } ;;
    -h|--help) sed -n '2,36p' "$0"; exit 0 ;;
    *) [[ -f "$here/$1.yaml" ]] || { echo "run.sh: no part '$1' in $here" >&2; exit 2; }
       parts+=("$1"); shift ;;
  esac
done
bin="$(realpath -m "$bin")"
[[ -x "$bin" ]] || { echo "run.sh: no hopperlab at $bin (build first: bash .ci/setup)" >&2; exit 2; }

case "$mode" in
  scan)
    ((${#parts[@]})) || { echo "run.sh: name at least one part" >&2; exit 2; }
    for part in "${parts[@]}"; do
      "$bin" run "$here/$part.yaml" --out "$out/$part" --resume --yes
    done ;;
  confirm)
    shopt -s nullglob
    for f in "$out"/factorial/confirm/*.yaml "$out"/factorial_half_*/confirm/*.yaml; do
      name="$(basename "$f" .yaml)"
      [[ -f "$out/confirm/$name/results.h5" ]] && continue
      "$bin" run "$f" --out "$out/confirm/$name" --resume --yes
    done ;;
  summary)
    # Paths relative to DIR, so the record names parts, not this machine's folders.
    mkdir -p "$out"
    cd "$out"
    shopt -s nullglob
    if ((${#parts[@]})); then
      [[ -n "$name" ]] || { echo "run.sh: --summary PART... needs --as NAME" >&2; exit 2; }
      # A part's cells are confirmed in folders named by their slug:
      # thick_wall_0.5_rest -> rw0.1585_wall0.5_rest_mu*_*.
      scans=() confirmed=()
      for part in "${parts[@]}"; do
        [[ -f "$part/results.h5" ]] || { echo "run.sh: part $part is not finished in $out" >&2; exit 2; }
        scans+=("$part/results.h5")
        IFS=_ read -r thickness _ friction refill <<<"$part"
        [[ "$thickness" == thick ]] && rw=0.1585 || rw=0
        confirmed+=(confirm/rw${rw}_wall${friction}_${refill}_*/results.h5)
      done
      result="factorial_$name" record="$here/record/$name"
    else
      scans=(*/results.h5 cells/*/results.h5)
      confirmed=(confirm/*/results.h5)
      result=factorial record="$here/record"
      if [[ -n "$fraction" ]]; then result="factorial_half_$fraction" record="$here/record/half_fraction_$fraction"; fi
    fi
    # With no scan at hand, the recorded table alone redraws the summary.
    ((${#scans[@]})) || [[ -z "$name" && -f "$recorded" ]] ||
      { echo "run.sh: no finished part in $out, and no recorded table at $recorded" >&2; exit 2; }
    args=()
    ((${#scans[@]})) && args+=("${scans[@]}")
    ((${#confirmed[@]})) && args+=(--confirmed "${confirmed[@]}")
    # The cells measured before, whose scans are not here (not for --as:
    # those parts alone), through a link named as the table's folder, so
    # the report names it record/factorial.csv on every machine.
    if [[ -z "$name" && -f "$recorded" ]]; then
      link="$(basename "$(dirname "$recorded")")"
      [[ -e "$link" && ! -L "$link" ]] && { echo "run.sh: $out/$link is in the way of a link to $(dirname "$recorded")" >&2; exit 2; }
      ln -sfn "$(dirname "$recorded")" "$link"
      args+=(--recorded "$link/$(basename "$recorded")")
    fi
    [[ -n "$fraction" ]] && args+=(--half-fraction "$fraction")
    "$bin" factorial "${args[@]}" --out "$result"
    mkdir -p "$record"
    cp "$result"/factorial.md "$result"/factorial.csv "$record/"
    for png in "$result"/gain_effects.png "$result"/gain_interaction.png; do
      if [[ -f "$png" ]]; then cp "$png" "$record/"; fi
    done ;;
esac
