#!/usr/bin/env bash
# The best reading at study fidelity, one part (one reading at one hopper
# angle) at a time (experiments/study/README.md, "The best reading at
# study fidelity").
#
#   run.sh [--bin HOPPERLAB] [--out DIR] PART...   measure each part, resumable
#   run.sh [--bin HOPPERLAB] [--out DIR] --summary   every recorded part against the
#                                                    angle, into record/angles/
#
# A PART is a file name of this folder without .yaml: mu0.3_theta26 (the
# verdict factorial's best reading, disc friction 0.3) ... mu0.2_theta55
# (the same with the published friction 0.2), about 2.2 core-hours each
# (1 h 10 min on 2 cores: the scan's 400 samples of 60 s and the
# confirmation's 48). The steps (scan, `hopperlab factorial`, the
# confirmation of the best D and best H with 16 fresh samples each, the
# record in record/<part>/) are those of ../parts.sh; results files stay in
# DIR (default: out/best_reading), out of git.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
case "${1:-}" in -h|--help) sed -n '2,17p' "$0"; exit 0 ;; esac
exec bash "$here/../parts.sh" --folder "$here" "$@"
