#!/usr/bin/env bash
# The README's figures, measured on this machine and printed as Markdown on stdout: the machine,
# the main rows of `cgstep bench --quick`, `cgstep bench --ui`, bench/recorder_bench's ratios,
# `cgstep export all` in both languages and the start to the first frame. Several minutes; the
# figures go into the README's "Figures" section by hand. Run with the machine otherwise idle.
#   scripts/figures.sh [RUNS] > figures.md     RUNS: export and startup runs each (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
cgstep=build/app/cgstep
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export QT_QPA_PLATFORM=offscreen CGSTEP_SETTINGS="$work/settings.ini"

cmake --preset default >/dev/null
nice cmake --build build --target cgstep recorder_bench >/dev/null

# The median of the numbers on stdin, one a line.
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# An aligned table (columns two or more spaces apart) as a Markdown table, header first.
markdown() { awk -F'  +' '{ gsub(/ +$/, ""); line = "|"; for (i = 1; i <= NF; ++i) line = line " " $i " |"; print line
                            if (NR == 1) { line = "|"; for (i = 1; i <= NF; ++i) line = line " --- |"; print line } }'; }

echo "Measured $(date -u +%F) on $(nproc) cores of $(lscpu | sed -n 's/^Model name: *//p'), $(. /etc/os-release; echo "$PRETTY_NAME"),"
echo "$(g++ --version | head -1), Qt $(dpkg-query -W -f '${Version}' qt6-base-dev 2>/dev/null | cut -d+ -f1), release build; load average $(cut -d' ' -f1 /proc/loadavg) at the start."
echo

echo "**cgstep bench --quick**, the main rows (the full list: \`cgstep bench --quick\`):"
echo
nice "$cgstep" bench --quick > "$work/bench.txt"
awk -F'  +' 'NR == 1 { print "stage  method  case  median_ms  error  error_unit"; next }
  function keep() {
    if ($1 == "sphere") return $8 ~ /light_phi=135 light_theta=-45 view_phi=90 view_theta=0/
    if ($1 == "shading") return $2 == "exact" || $8 ~ /rings=30 /
    if ($1 == "hidden") return $7 != "not_run" && $8 ~ /polygons=(100|1000)( |$)/
    if ($1 == "intersection") return $8 ~ /distance=(1e-15|0)( |$)/
    if ($1 == "containment") return $8 ~ /distance=(1e-11|0) near_vertex=0/
    if ($1 == "depth") return $8 ~ /K2=1e\+06/
    return 1
  }
  keep() { gsub(/ +$/, "", $8); print $1 "  " $2 "  " $8 "  " $3 "  " $6 "  " $7 }' "$work/bench.txt" | markdown
echo

for lang in en th; do
  echo "**cgstep bench --ui --lang $lang** (every step at 1920×1080, 7 runs each; the target is p95 ≤ 16 ms):"
  echo
  nice "$cgstep" bench --ui --lang "$lang" | markdown
  echo
done

echo "**bench/recorder_bench**, one run, 5 repetitions interleaved, medians of CPU time:"
echo
nice build/bench/recorder_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null > "$work/recorder.csv"
awk -F, '$1 ~ /_median"$/ { name = $1; gsub(/"|BM_|_median/, "", name); cpu[name] = $4 / ($5 == "ns" ? 1000 : 1) }
  function row(what, a, b, target) {
    printf "| %s | %.4g µs | %.4g µs | %.3g× | %s |\n", what, cpu[a], cpu[b], cpu[a] / cpu[b], target }
  END {
    print "| comparison | measured | against | ratio | target |"
    print "| --- | --- | --- | --- | --- |"
    row("clipSegment silent / plain Cohen–Sutherland inlined, 4,096 segments", "ClipSilentPath", "ClipPlainCohenSutherland", "≤ 1.3×")
    row("for scale: the plain one through a call / inlined", "ClipPlainCalled", "ClipPlainCohenSutherland", "")
    row("L02 silent run / clipSegment over its 1,000 segments", "L02SilentRun", "L02Direct", "≤ 1.05×")
    split("30 100 300", quads, " ")
    for (k = 1; k <= 3; ++k)
      row("L09 silent run / its chain called directly, " quads[k] " quads", "L09SilentRun/" quads[k], "L09Direct/" quads[k], "≤ 1.05×")
  }' "$work/recorder.csv"
echo

# Wall-clock seconds of a command, its stdout in $work/out.txt.
seconds() { local t; t=$( { TIMEFORMAT=%R; time "$@" > "$work/out.txt" 2>/dev/null; } 2>&1 ); echo "$t"; }
for ((i = 0; i < runs; ++i)); do
  en=$(seconds nice "$cgstep" export all --lang en --out "$work/en")
  th=$(seconds nice "$cgstep" export all --lang th --out "$work/th")
  echo "$en $th" >> "$work/export.txt"
  rm -f "$CGSTEP_SETTINGS" # each start opens L01 as a first start does
  start=$(seconds nice "$cgstep" --measure-startup)
  echo "$start $(sed -n 's/^first frame after \([0-9]*\) ms$/\1/p' "$work/out.txt")" >> "$work/startup.txt"
done
echo "**Export and start-up**, medians of $runs runs (offscreen):"
echo
echo "| what | median | target |"
echo "| --- | --- | --- |"
echo "| \`cgstep export all --lang en\` (1440×900) | $(awk '{ print $1 }' "$work/export.txt" | median) s | |"
echo "| \`cgstep export all --lang th\` (1440×900) | $(awk '{ print $2 }' "$work/export.txt" | median) s | |"
echo "| both languages together | $(awk '{ print $1 + $2 }' "$work/export.txt" | median) s | ≤ 60 s |"
echo "| \`cgstep --measure-startup\`: the process, start to exit | $(awk '{ print $1 }' "$work/startup.txt" | median) s | |"
echo "| \`cgstep --measure-startup\`: start to first frame, as it prints | $(awk '{ print $2 }' "$work/startup.txt" | median) ms | ≤ 1 s |"
