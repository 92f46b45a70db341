#!/usr/bin/env bash
# Grades a class's submissions of one lab with one command:
#   bash tutorials/grade.sh LAB SUBMISSIONS OUT
# LAB          the lab's folder as handed out (e.g. tutorials/lab4-trajectories)
# SUBMISSIONS  one folder per student, holding that student's copies of the lab's files
# OUT          gets one JUnit file per student (OUT/STUDENT.xml, `crazysim check --junit`)
#              and OUT/grades.csv: student, verdict, expectations, failed, graded block
# A submission whose text below a file's "# --- graded below: do not edit ---" line differs
# from the handout's is marked `changed` (the student edited the promises, not the plan).
# crazysim is taken from $CRAZYSIM, else from PATH.
set -uo pipefail
if [ $# -ne 3 ]; then
  echo "usage: bash tutorials/grade.sh LAB SUBMISSIONS OUT" >&2
  exit 2
fi
lab=$1 subs=$2 out=$3
crazysim=${CRAZYSIM:-crazysim}
marker='# --- graded below: do not edit ---'
mkdir -p "$out"
echo "student,verdict,expectations,failed,graded_block" > "$out/grades.csv"
for dir in "$subs"/*/; do
  student=$(basename "$dir")
  block=intact
  for handout in "$lab"/*.scn; do
    grep -qxF -- "$marker" "$handout" || continue
    mine="$dir/$(basename "$handout")"
    if [ ! -f "$mine" ]; then
      block="missing $(basename "$handout")"
    elif ! cmp -s <(sed -n "/^$marker\$/,\$p" "$handout") <(sed -n "/^$marker\$/,\$p" "$mine"); then
      block="changed $(basename "$handout")"
    fi
  done
  "$crazysim" check -q -j 2 "$dir" --junit "$out/$student.xml" > "$out/$student.log" 2>&1
  case $? in
    0) verdict=pass ;;
    1) verdict=fail ;;
    2) verdict=error ;;
    *) verdict=internal_error ;;
  esac
  tests=$(grep -o '<testsuites [^>]*tests="[0-9]*"' "$out/$student.xml" 2>/dev/null | grep -o 'tests="[0-9]*"' | tr -dc 0-9)
  failed=$(grep -o '<testsuites [^>]*failures="[0-9]*"' "$out/$student.xml" 2>/dev/null | grep -o 'failures="[0-9]*"' | tr -dc 0-9)
  echo "$student,$verdict,${tests:-0},${failed:-0},$block" >> "$out/grades.csv"
done
awk -F, '{ printf "%-10s %-8s %-12s %-6s %s\n", $1, $2, $3, $4, $5 }' "$out/grades.csv"
