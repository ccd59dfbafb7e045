#!/usr/bin/env bash
# Regenerates every table and figure that README.md and the study record
# (experiments/study/README.md) quote, with the current build, part by part:
#
#   refresh.sh [--bin HOPPERLAB] [--out DIR] PART...
#
#   default   README, "The default experiment". Runs experiments/default.yaml
#             (2 points x 8 samples of 40 s: about 2 min on 2 idle cores, 3-6
#             min on a loaded 2-core machine), rewrites README's table
#             between the "refresh:default" markers with what the run
#             printed, and copies the run's panel (shown in README), flowrate
#             and velocity-density plots (linked from README) into
#             assets/readme/default_*.png.
#   verdict   experiments/study/README.md, "The verdict factorial". Seconds.
#             First experiments/study/verdict_factorial/run.sh --summary
#             over the finished parts and cells in --out (default
#             out/verdict_factorial) and the cells recorded in
#             record/factorial.csv whose scans are not there (with none
#             in --out, the recorded cells alone), then the same for each
#             half fraction (--half-fraction minus, plus), and over the
#             smaller full factorials listed below whose parts are all
#             finished in --out; this rewrites verdict_factorial/record/
#             (tables and figures); then the tables between the
#             "refresh:verdict..." markers from record/, in README.md
#             too ("What decides the verdict": the effects and the
#             cells). Running the parts themselves takes hours: see run.sh.
#   best      experiments/study/README.md, "The best reading at study
#             fidelity". Seconds: experiments/study/best_reading/run.sh
#             --summary over every recorded part (record/<part>/), which
#             rewrites record/angles/, then the tables between the
#             "refresh:best_reading" markers (from record/angles/angles.csv,
#             in README.md too) and the "refresh:best_reading:samples"
#             markers (from each part's confirmation_samples.csv). Measuring a part takes
#             about 1 h 10 min on 2 cores: see run.sh.
#   published experiments/study/README.md, "Side by side with the
#             published table, at study fidelity". Seconds: the same for
#             experiments/study/published_comparison/ (markers
#             "refresh:published_comparison" and ":samples"), and the
#             published table beside each recorded reading (markers
#             "refresh:published_comparison:published", in README.md
#             too, "Against the published study"). Measuring a
#             part takes 36-48 min on 2 cores: see run.sh.
#
# Every other measured table of the docs names, beside its numbers, the
# command that measured it and how long that took: experiments/compare/
# README.md (accuracy, stability, speed), experiments/study/README.md (the
# study files and their quick versions), experiments/README.md (the costs
# of check, movie and trajectories).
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
    -h|--help) sed -n "2,46p" "$0"; exit 0 ;;
    default|verdict|best|published) parts+=("$1"); shift ;;
    *) echo "refresh.sh: unknown part '$1' (default, verdict, best, published)" >&2; exit 2 ;;
  esac
done
((${#parts[@]})) || { echo "refresh.sh: name a part: default, verdict, best, published" >&2; exit 2; }
bin="$(realpath -m "$bin")"
need_bin() {
  [[ -x "$bin" ]] || { echo "refresh.sh: no hopperlab at $bin (build first: bash .ci/setup)" >&2; exit 2; }
}

# The smaller full factorials of the record: NAME and its parts
# (run.sh --summary PART... --as NAME, into record/NAME/).
subsets=(
  "rest_same_wall thick_wall_same_rest thin_wall_same_rest"
  "rest_thick_wallfriction thick_wall_same_rest thick_wall_0.5_rest"
)

# Replaces the lines between <!-- refresh:NAME --> and <!-- /refresh:NAME -->
# in the file $1 with the file $3 (written beside and renamed).
replace_block() {
  local doc="$1" name="$2" body="$3"
  grep -qxF "<!-- refresh:$name -->" "$doc" || { echo "refresh.sh: ${doc#"$root"/} has no refresh:$name marker" >&2; exit 1; }
  grep -qxF "<!-- /refresh:$name -->" "$doc" || { echo "refresh.sh: ${doc#"$root"/} has no /refresh:$name marker" >&2; exit 1; }
  awk -v start="<!-- refresh:$name -->" -v stop="<!-- /refresh:$name -->" -v body="$body" '
    $0 == start { print; while ((getline line < body) > 0) print line; skip = 1; next }
    $0 == stop { skip = 0 }
    !skip { print }' "$doc" > "$doc.new"
  mv "$doc.new" "$doc"
}

# The cell table of a record's factorial.csv, a row per cell in the order
# of the factors' levels: the scan's open hopper, best D and best H, and
# the confirmation's fresh open hopper and gains; a gain beyond two
# combined standard errors in bold.
cell_table() {
  awk -F, '
    function pm(v, e) { return sprintf("%.2f +- %.2f", v, e) }
    function gain(v, e) { s = sprintf("%+.2f +- %.2f", v, e); return v > 2 * e ? "**" s "**" : s }
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    {
      rw = $col["hopper.wall_thickness"] + 0
      label = rw == 0 ? "r_w = 0" : (rw == 0.1585 ? "r_w = d/2" : "r_w = " rw " m")
      label = label ", wall " $col["contact.wall_friction"] ", " $col["refill"] ", mu " $col["contact.friction"] ", " $col["contact.damping_mass"]
      line = "| " label " | " pm($col["q_open"], $col["q_open_stderr"]) " | " sprintf("%.1f", $col["best_d"]) " | " \
             pm($col["q_best_d_scan"], $col["q_best_d_scan_stderr"]) " | " sprintf("%.1f", $col["best_h"]) " | " \
             pm($col["q_best_h_scan"], $col["q_best_h_scan_stderr"]) " | "
      if ($col["confirmed"] == 1)
        line = line pm($col["q_open_fresh"], $col["q_open_fresh_stderr"]) " | " gain($col["gain_d"], $col["gain_d_stderr"]) " | " gain($col["gain_h"], $col["gain_h_stderr"]) " |"
      else
        line = line "to confirm | to confirm | to confirm |"
      rows[++n] = line
    }
    END {
      print "| cell | Q open, scan | best D | Q there, scan | best H | Q there, scan | Q open, fresh | G_D, fresh | G_H, fresh |"
      print "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
      fflush()
      # In the order of the levels: thin before d/2, 0.5 before same, keep before rest, ...
      for (k = 1; k <= n; k++) print rows[k] | "LC_ALL=C sort"
      close("LC_ALL=C sort")
    }' "$1"
}

# The effects of a record's factorial.md as one table (on the open
# flowrate, on G_D, on G_H), the gains' effects beyond two standard errors
# in bold; or the record's line saying why they are not estimated.
effects_table() {
  awk '
    /^Effects not estimated yet/ { print; exit }
    /^### Effects on the flowrate without obstacle/ { column = 1; next }
    /^### Effects on the gain over D/ { column = 2; next }
    /^### Effects on the gain over H/ { column = 3; next }
    /^#/ { column = 0 }
    column && /^\| / && !/^\| effect \|/ {
      split($0, f, " *\\| *")
      name = f[2]; split(f[3], v, " \\+- ")
      s = sprintf("%+.2f +- %.2f", v[1], v[2])
      if (column > 1 && (v[1] > 2 * v[2] || -v[1] > 2 * v[2])) s = "**" s "**"
      if (!(name in seen)) { seen[name] = 1; order[++n] = name }
      cell[name, column] = s
    }
    END {
      if (!n) exit
      print "| effect | on Q open | on G_D | on G_H |"
      print "| --- | --- | --- | --- |"
      for (k = 1; k <= n; k++) print "| " order[k] " | " cell[order[k], 1] " | " cell[order[k], 2] " | " cell[order[k], 3] " |"
    }' "$1"
}

# The table of a record's angles.csv: per reading and angle the fresh-seed
# open hopper, best D and best H with A/d there, and the gains, a gain
# beyond two combined standard errors in bold. The first column names
# the readings by what sets them apart: $2 is mu (disc friction) or walls
# (r_w).
angles_table() {
  awk -F, -v key="$2" '
    function pm(v, e) { return sprintf("%.2f +- %.2f", v, e) }
    function gain(v, e, verdict) { s = sprintf("%+.2f +- %.2f", v, e); return verdict == "within 2 standard errors" ? s : "**" s "**" }
    function part(slug, prefix) { sub(".*(^|_)" prefix, "", slug); sub(/_.*/, "", slug); return slug }
    NR == 1 {
      for (i = 1; i <= NF; i++) col[$i] = i
      print "| " (key == "mu" ? "μ" : "walls") " | θ (°) | Q open (1/s) | best D (m) (A/d) | Q there (1/s) | G_D | best H (m) (A/d) | Q there (1/s) | G_H |"
      print "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
      next
    }
    {
      if (key == "mu") name = part($col["reading"], "mu")
      else { rw = part($col["reading"], "rw") + 0; name = rw == 0 ? "thin" : (rw == 0.1585 ? "r_w = d/2" : "r_w = " rw " m") }
      print "| " name " | " $col["theta"] " | " pm($col["q_open"], $col["q_open_stderr"]) " | " \
            $col["best_d"] " (" sprintf("%.2f", $col["a_over_d_best_d"]) ") | " pm($col["q_best_d"], $col["q_best_d_stderr"]) " | " \
            gain($col["gain_d"], $col["gain_d_stderr"], $col["verdict_d"]) " | " \
            $col["best_h"] " (" sprintf("%.2f", $col["a_over_d_best_h"]) ") | " pm($col["q_best_h"], $col["q_best_h_stderr"]) " | " \
            gain($col["gain_h"], $col["gain_h_stderr"], $col["verdict_h"]) " |"
    }' "$1"
}

# Per recorded part of a study folder, the fresh-seed samples of its
# open hopper, best D and best H (confirmation_samples.csv): lowest,
# median and highest flowrate, and how many lie above the open hopper's
# highest sample.
spread_table() {
  python3 - "$1" <<'PY'
import csv, glob, os, statistics, sys
print("| part | point | samples | lowest | median | highest | above the open hopper's highest |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*", "confirmation_samples.csv"))):
    part = os.path.basename(os.path.dirname(path))
    by_label = {}
    for row in csv.DictReader(open(path)):
        if row["failed"] == "0":
            by_label.setdefault(row["label"], []).append(float(row["flowrate"]))
    open_high = max(v for k, vs in by_label.items() if k.endswith("= none") for v in vs)
    for label, values in by_label.items():
        above = "-" if label.endswith("= none") else str(sum(v > open_high for v in values))
        print(f"| {part} | {label} | {len(values)} | {min(values):.1f} | {statistics.median(values):.1f} | "
              f"{max(values):.1f} | {above} |")
PY
}

# The published table (experiments/study/published.yaml: its values at
# theta = 26 deg and its verdict) beside each reading of a record's
# angles.csv: the fresh-seed open hopper, best obstacle and gain at 26 deg,
# and each angle's verdict over D and over H.
published_table() {
  python3 - "$1" "$2" <<'PY'
import csv, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
published = {}
section = None
for line in open(sys.argv[2]):
    if re.match(r"^\w+:", line):
        section = line.split(":")[0]
    m = re.search(r'label: "([^"]*)", flowrate: ([-+\d.]+), error: ([\d.]+)', line)
    if m and section in ("optimum", "gain"):
        # "published, θ = 26°: best over D, 77.8" -> "best over D"; "...: G_D = +3.6" -> "G_D"
        name = re.split(r",| =", m.group(1).split(": ")[-1])[0]
        published[(section, name)] = (float(m.group(2)), float(m.group(3)))
def reading(slug):
    rw = float(re.search(r"(?:^|_)rw([\d.]+)", slug).group(1))
    return "thin walls" if rw == 0 else ("walls r_w = d/2" if rw == 0.1585 else f"walls r_w = {rw:g} m")
readings = list(dict.fromkeys(r["reading"] for r in rows))
at = {(r["reading"], float(r["theta"])): r for r in rows}
def pm(v, e): return f"{float(v):.2f} +- {float(e):.2f}"
def gain(v, e, verdict):
    s = f"{float(v):+.2f} +- {float(e):.2f}"
    return s if verdict == "within 2 standard errors" else f"**{s}**"
def ours(slug, what):
    r = at.get((slug, 26.0))
    if r is None: return "not recorded"
    if what == "open": return pm(r["q_open"], r["q_open_stderr"])
    k, where = ("d", f"D = {r['best_d']} m") if what == "d" else ("h", f"H = {r['best_h']} m")
    return f"{pm(r['q_best_' + k], r['q_best_' + k + '_stderr'])} ({where}), gain {gain(r['gain_' + k], r['gain_' + k + '_stderr'], r['verdict_' + k])}"
open_q = published[("optimum", "no obstacle")]
print("| published (θ = 26°, 32 samples of 60 s) | value | " + " | ".join(reading(s) for s in readings) + " |")
print("| --- | --- | " + " | ".join("---" for _ in readings) + " |")
print(f"| no obstacle | {open_q[0]} +- {open_q[1]} | " + " | ".join(ours(s, "open") for s in readings) + " |")
for k, what in (("D", "d"), ("H", "h")):
    q, g = published[("optimum", f"best over {k}")], published[("gain", f"G_{k}")]
    print(f"| best obstacle over {k} ({'H = 3 m' if k == 'D' else 'D = 2 m'}) | {q[0]} +- {q[1]}, gain {g[0]:+.1f} +- {g[1]:.1f} | "
          + " | ".join(ours(s, what) for s in readings) + " |")
for theta in sorted({float(r["theta"]) for r in rows}):
    verdicts = []
    for s in readings:
        r = at.get((s, theta))
        verdicts.append("not recorded" if r is None else f"over D {r['verdict_d']}, over H {r['verdict_h']}")
    print(f"| does the best obstacle raise the flowrate at θ = {theta:g}°? | {'yes (below 40°)' if theta < 40 else 'no (40° and above)'} | "
          + " | ".join(verdicts) + " |")
PY
}

# A study folder's summary (run.sh --summary: record/angles/ from every
# recorded part) and the two tables of experiments/study/README.md quoting
# it, between the "refresh:BLOCK" and "refresh:BLOCK:samples" markers: $1
# the folder, $2 what sets its readings apart (mu, walls), $3 BLOCK.
study_folder_tables() {
  local folder="$root/experiments/study/$1" body
  bash "$folder/run.sh" --bin "$bin" --summary
  body="$(mktemp)"
  angles_table "$folder/record/angles/angles.csv" "$2" > "$body"
  replace_block "$root/experiments/study/README.md" "$3" "$body"
  spread_table "$folder/record" > "$body"
  replace_block "$root/experiments/study/README.md" "$3:samples" "$body"
  rm -f "$body"
}

for part in "${parts[@]}"; do
  case "$part" in
    best)
      need_bin
      study_folder_tables best_reading mu best_reading
      body="$(mktemp)"
      angles_table "$root/experiments/study/best_reading/record/angles/angles.csv" mu > "$body"
      replace_block "$root/README.md" best_reading "$body"
      rm -f "$body"
      echo "refresh.sh: the best reading's tables in experiments/study/README.md and README.md regenerated from best_reading/record/" ;;
    published)
      need_bin
      study_folder_tables published_comparison walls published_comparison
      body="$(mktemp)"
      published_table "$root/experiments/study/published_comparison/record/angles/angles.csv" \
        "$root/experiments/study/published.yaml" > "$body"
      replace_block "$root/experiments/study/README.md" published_comparison:published "$body"
      replace_block "$root/README.md" published_comparison:published "$body"
      rm -f "$body"
      echo "refresh.sh: the side-by-side tables in experiments/study/README.md and the published table in README.md regenerated from published_comparison/record/" ;;
    default)
      need_bin
      run="$root/out/readme/default"
      log="$(mktemp)"
      start=$(date +%s)
      "$bin" run "$root/experiments/default.yaml" --out "$run" --fresh --yes > "$log"
      seconds=$(( $(date +%s) - start ))
      {
        echo '```'
        sed -n '/^point /,/^results:/p' "$log" | grep -v '^results:'
        echo '```'
        echo
        echo "Printed by \`$("$bin" --version | head -1)\` on $(date -u +%Y-%m-%d) ($(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at the end; the run took ${seconds} s): \`bash experiments/readme/refresh.sh default\`."
      } > "$log.block"
      replace_block "$root/README.md" default "$log.block"
      cp "$run/panel_sample000_t0020.000.png" "$root/assets/readme/default_panel.png"
      cp "$run/flowrate_vs_obstacle_diameter.png" "$root/assets/readme/default_flowrate.png"
      cp "$run/velocity_density.png" "$root/assets/readme/default_velocity_density.png"
      rm -f "$log" "$log.block"
      echo "refresh.sh: README's default table and assets/readme/default_*.png regenerated (${seconds} s)" ;;
    verdict)
      factorial="$root/experiments/study/verdict_factorial"
      record="$factorial/record"
      doc="$root/experiments/study/README.md"
      shopt -s nullglob
      finished=("$out"/*/results.h5 "$out"/cells/*/results.h5)
      shopt -u nullglob
      # The whole design and its halves from the scans at hand and
      # record/factorial.csv (the recorded table alone when no scan is here).
      need_bin
      bash "$factorial/run.sh" --bin "$bin" --out "$out" --summary
      for sign in minus plus; do
        bash "$factorial/run.sh" --bin "$bin" --out "$out" --summary --half-fraction "$sign"
      done
      if ((${#finished[@]})); then
        for subset in "${subsets[@]}"; do
          read -r name members <<<"$subset"
          complete=1
          for member in $members; do [[ -f "$out/$member/results.h5" ]] || complete=0; done
          if ((complete)); then
            # shellcheck disable=SC2086
            bash "$factorial/run.sh" --bin "$bin" --out "$out" --summary $members --as "$name"
          else
            echo "refresh.sh: record/$name kept as it is (not every one of its parts is finished in $out: $members)" >&2
          fi
        done
      else
        echo "refresh.sh: no finished part in $out: the smaller factorials of record/ are kept as they are" >&2
      fi
      body="$(mktemp)"
      { cell_table "$record/factorial.csv"; echo; effects_table "$record/factorial.md"; } > "$body"
      replace_block "$doc" verdict "$body"
      # README, "What decides the verdict": the same effects, and the cells folded.
      effects_table "$record/factorial.md" > "$body"
      replace_block "$root/README.md" verdict:effects "$body"
      cell_table "$record/factorial.csv" > "$body"
      replace_block "$root/README.md" verdict:cells "$body"
      for md in "$record"/*/factorial.md; do
        name="$(basename "$(dirname "$md")")"
        if grep -qxF "<!-- refresh:verdict:$name -->" "$doc"; then
          effects_table "$md" > "$body"
          replace_block "$doc" "verdict:$name" "$body"
        else
          echo "refresh.sh: record/$name has no refresh:verdict:$name block in experiments/study/README.md (add one to quote it)" >&2
        fi
      done
      rm -f "$body"
      echo "refresh.sh: the verdict factorial's tables in experiments/study/README.md and README.md regenerated from record/" ;;
  esac
done
