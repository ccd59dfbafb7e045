#!/usr/bin/env bash
# Side by side with the published table, at study fidelity, one part (one
# reading at one hopper angle) at a time (experiments/study/README.md,
# "Side by side with the published table, at study fidelity").
#
#   run.sh [--bin HOPPERLAB] [--out DIR] PART...   measure each part, resumable
#   run.sh [--bin HOPPERLAB] [--out DIR] --summary   every recorded part against the
#                                                    angle, into record/angles/
#
# A PART is a file name of this folder without .yaml: thin_theta26,
# thick_theta26, thin_theta30, thick_theta30 (walls r_w = 0 or d/2, the
# other details at their defaults), 36-48 min each on 2 cores (thin and
# thick walls at 26 deg): the scan's 26 points of 8 samples of 60 s, then the open hopper,
# the best D and the best H measured again with 32 fresh samples each, the
# published study's count, since the verdict hangs on those three points.
# The steps are those of ../parts.sh; results files stay in DIR (default:
# out/published_comparison), out of git.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
case "${1:-}" in -h|--help) sed -n '2,17p' "$0"; exit 0 ;; esac
exec bash "$here/../parts.sh" --folder "$here" --confirm-samples 32 "$@"
