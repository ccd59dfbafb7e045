#!/usr/bin/env bash
# Mutation check (issue 17): each tests/mutants/*.mutant breaks one thing on
# purpose; the tests it names must then fail ("killed"). Every mutant is
# applied to a scratch copy of the tree, never to this working tree.
#
#   tests/mutants/run.sh [mutant files...]     (default: all of them)
#   tests/mutants/run.sh --check [mutant files...]   (do they still apply? no build)
#   tests/mutants/run.sh --in-place BUILD [mutant files...]
#
# --in-place (what .ci/mutants uses, in CI's throwaway clone) mutates this
# tree itself, one mutant at a time, and rebuilds in the existing build
# folder BUILD, so only what a mutant touches is compiled again; each file
# is put back (and BUILD rebuilt) after its mutant, also when the script is
# interrupted. It refuses a tree with uncommitted changes to tracked files,
# so `git checkout -- .` always recovers the tree should the script itself
# be killed outright.
#
# Environment: HOPPERLAB_MUTANT_DIR (scratch folder, default
# /tmp/hopperlab-mutants), JOBS (build jobs, default 2), NICE (default 15).
#
# A mutant file has `target:` (the test binary), `tests:` (its gtest
# filter: only those tests run, not the whole suite) and one or more edits,
# each `file:` then the exact text between `@@ find` and `@@ replace`,
# replaced by the text up to `@@ end`. The text must occur exactly once in
# the file, or the mutant "did not apply" and counts as a failure (so an
# anchor that the code moved away from is noticed, not skipped).
set -uo pipefail
shopt -u patsub_replacement 2>/dev/null || true
# The whole script is one function, read before it runs: bash reads a
# script as it goes, so editing this file during a long run would
# otherwise run the new text from the old offset.
main() {
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
scratch="${HOPPERLAB_MUTANT_DIR:-/tmp/hopperlab-mutants}"
jobs="${JOBS:-2}"
nice_level="${NICE:-15}"
check_only=0 in_place="" files=()
if [[ "${1:-}" == "--check" ]]; then check_only=1; shift; fi
if [[ "${1:-}" == "--in-place" ]]; then
  [[ -n "${2:-}" ]] || { echo "run.sh: --in-place needs the build folder" >&2; exit 2; }
  in_place="$(cd "$2" 2>/dev/null && pwd)" || { echo "run.sh: no build folder $2" >&2; exit 2; }
  shift 2
fi
mutants=("$@")
((${#mutants[@]})) || mutants=("$here"/*.mutant)

field() { sed -n "s/^$1: *//p" "$2" | head -1; }

# Parses the edits of mutant $1 into the arrays files/finds/replaces.
parse() {
  files=() finds=() replaces=()
  local state=none line file="" find="" repl=""
  while IFS= read -r line || [[ -n "$line" ]]; do
    case "$state:$line" in
      none:file:*) file="${line#file:}"; file="${file# }" ;;
      none:"@@ find") state=find find="" ;;
      find:"@@ replace") state=replace repl="" ;;
      replace:"@@ end") files+=("$file") finds+=("${find%$'\n'}") replaces+=("${repl%$'\n'}"); state=none ;;
      find:*) find+="$line"$'\n' ;;
      replace:*) repl+="$line"$'\n' ;;
    esac
  done <"$1"
}

# Applies the edits; returns 1 (and says why) if one does not apply.
apply() {
  local k path content rest
  for k in "${!files[@]}"; do
    path="$tree/${files[$k]}"
    [[ -f "$path" ]] || { echo "    no file ${files[$k]}"; return 1; }
    content="$(cat "$path"; printf x)"; content="${content%x}"
    [[ -n "${finds[$k]}" && "$content" == *"${finds[$k]}"* ]] || { echo "    text not found in ${files[$k]}"; return 1; }
    rest="${content#*"${finds[$k]}"}"
    [[ "$rest" != *"${finds[$k]}"* ]] || { echo "    text found more than once in ${files[$k]}"; return 1; }
    mkdir -p "$(dirname "$originals/${files[$k]}")"
    [[ -f "$originals/${files[$k]}" ]] || cp -p "$path" "$originals/${files[$k]}"
    printf '%s' "${content/"${finds[$k]}"/"${replaces[$k]}"}" >"$path"
  done
}

# Puts back the scratch copy's own file (not the working tree's, which may
# have changed since the copy was taken).
restore() {
  local f
  for f in "${files[@]}"; do
    [[ -f "$originals/$f" ]] || continue
    cp -p "$originals/$f" "$tree/$f"
    touch "$tree/$f"
    rm -f "$originals/$f"
  done
}

build_and_test() {  # target filter logfile; 0 when the tests pass
  nice -n "$nice_level" cmake --build "$build" -j"$jobs" --target "$1" >"$3" 2>&1 || return 2
  nice -n "$nice_level" "$build/tests/$1" --gtest_filter="$2" >>"$3" 2>&1 || return 1
  return 0
}

# --check: every mutant still applies to this tree (its files exist, each
# anchor occurs exactly once, in order) and names a known test binary and a
# filter; nothing is built. ctest runs it (Mutants.EveryMutantApplies), so an
# anchor the code has moved away from fails the suite, not the next full run.
if ((check_only)); then
  tree="$(mktemp -d)" originals="$(mktemp -d)"
  trap 'rm -rf "$tree" "$originals"' EXIT
  broken=0
  for m in "${mutants[@]}"; do
    name="$(basename "$m" .mutant)" target="$(field target "$m")"
    parse "$m"
    if [[ "$target" != sim_tests && "$target" != experiment_tests && "$target" != hardening_tests ]]; then
      echo "$name: target '$target' is not sim_tests, experiment_tests or hardening_tests"; broken=1; continue
    fi
    [[ -n "$(field tests "$m")" ]] || { echo "$name: no tests: filter"; broken=1; continue; }
    ((${#files[@]})) || { echo "$name: no edit"; broken=1; continue; }
    for f in "${files[@]}"; do
      [[ -f "$src/$f" ]] || continue
      mkdir -p "$(dirname "$tree/$f")"
      cp -p "$src/$f" "$tree/$f"
    done
    if apply; then echo "$name: applies"; else echo "$name: does not apply"; broken=1; fi
    restore
  done
  exit "$broken"
fi

start=$(date +%s)
if [[ -n "$in_place" ]]; then
  [[ -f "$in_place/CMakeCache.txt" ]] || { echo "run.sh: $in_place is not a configured build folder" >&2; exit 2; }
  git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1 ||
    { echo "run.sh: --in-place needs a git checkout (to be recoverable)" >&2; exit 2; }
  git -C "$src" diff --quiet HEAD -- ||
    { echo "run.sh: --in-place refuses a tree with uncommitted changes (commit them or use a scratch copy)" >&2; exit 2; }
  tree="$src" build="$in_place" log="$(mktemp -d)" originals="$(mktemp -d)"
  # Whatever stops the script, the mutated files go back first.
  trap 'restore; rm -rf "$originals"' EXIT
  trap 'exit 130' INT TERM
  echo "mutating $tree in place, one mutant at a time; building in $build; logs in $log"
else
  tree="$scratch/src" build="$scratch/build" log="$scratch/log" originals="$scratch/originals"
  mkdir -p "$scratch" "$log"
  echo "copying $src to $tree"
  rm -rf "$tree" "$originals"
  mkdir -p "$tree" "$originals"
  if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    (cd "$src" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$tree"
  else
    (cd "$src" && tar --exclude='./build*' -cf - .) | tar -xf - -C "$tree"
  fi
  [[ "$tree" != "$src" ]] || { echo "refusing to mutate the working tree" >&2; exit 2; }

  nice -n "$nice_level" cmake -S "$tree" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$log/configure.txt" 2>&1 ||
    { echo "configure failed, see $log/configure.txt" >&2; exit 2; }
fi

# The killing tests must pass on the unmutated copy, or a kill means nothing.
echo "baseline: the killing tests on the unmutated copy"
declare -A baseline=()
for m in "${mutants[@]}"; do
  key="$(field target "$m") $(field tests "$m")"
  [[ -n "${baseline[$key]:-}" ]] && continue
  build_and_test "$(field target "$m")" "$(field tests "$m")" "$log/baseline.txt"
  baseline[$key]=$?
  if ((baseline[$key] != 0)); then
    echo "  $key: FAILS without a mutant (see $log/baseline.txt)"
  fi
done

killed=0 total=0 bad=()
for m in "${mutants[@]}"; do
  name="$(basename "$m" .mutant)" target="$(field target "$m")" filter="$(field tests "$m")"
  ((total++))
  parse "$m"
  t0=$(date +%s)
  if ! apply; then
    echo "$name: mutant did not apply"
    bad+=("$name (did not apply)")
    restore
    continue
  fi
  build_and_test "$target" "$filter" "$log/$name.txt"
  rc=$?
  restore
  key="$target $filter"
  if ((rc == 2)); then
    echo "$name: mutant did not build (see $log/$name.txt)"
    bad+=("$name (did not build)")
  elif ((baseline[$key] != 0)); then
    echo "$name: killing tests fail without the mutant too"
    bad+=("$name (baseline fails)")
  elif ((rc == 1)); then
    ((killed++))
    echo "$name: killed by $target --gtest_filter=$filter ($(($(date +%s) - t0)) s)"
  else
    echo "$name: SURVIVED $target --gtest_filter=$filter"
    bad+=("$name (survived)")
  fi
done
# Leave the scratch build unmutated for the next run (the targets used only).
targets=()
for m in "${mutants[@]}"; do targets+=("$(field target "$m")"); done
nice -n "$nice_level" cmake --build "$build" -j"$jobs" --target $(printf '%s\n' "${targets[@]}" | sort -u) >/dev/null 2>&1

echo "$killed of $total killed ($(($(date +%s) - start)) s)"
for b in "${bad[@]}"; do echo "  not killed: $b"; done
((killed == total))
}
main "$@"
