#!/usr/bin/env bash
# Every table the docs quote from a study record is the one
# experiments/readme/refresh.sh writes from that record: refresh.sh's
# record-only parts (verdict, best, published) run over a copy of the
# docs and records, and the copy's Markdown and CSV must equal the
# repository's. A table edited by hand, or a record changed without the
# docs, fails here with the diff. The figures are redrawn too but not
# compared: their pixels depend on the renderer's libraries.
#
#   QuotedTables.sh SOURCE_DIR HOPPERLAB
set -euo pipefail
source_dir="$(realpath "$1")"
bin="$(realpath "$2")"
copy="$(mktemp -d)"
trap 'rm -rf "$copy"' EXIT
cp "$source_dir/README.md" "$copy/"
cp -r "$source_dir/experiments" "$copy/"
rm -rf "$copy/experiments/study"/*/out "$copy/out"
bash "$copy/experiments/readme/refresh.sh" --bin "$bin" --out "$copy/out/verdict_factorial" verdict best published \
  > "$copy/refresh.log" 2>&1 || { cat "$copy/refresh.log"; exit 1; }
# The study's Markdown and CSV files as committed (untracked results
# folders and notes are not the docs); every one outside a git checkout.
study_files() {
  if git -C "$source_dir" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git -C "$source_dir" ls-files -- 'experiments/study/*.md' 'experiments/study/*.csv'
  else
    find experiments/study -path '*/out' -prune -o \( -name '*.md' -o -name '*.csv' \) -print
  fi
}
status=0
while IFS= read -r file; do
  if ! diff -u "$source_dir/$file" "$copy/$file"; then
    echo "QuotedTables: $file differs from what refresh.sh writes from the records" >&2
    status=1
  fi
done < <(cd "$source_dir" && { echo README.md; study_files; } | sort)
((status == 0)) && echo "QuotedTables: README.md and every Markdown and CSV file of experiments/study agree with refresh.sh"
exit "$status"
