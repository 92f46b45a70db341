#!/usr/bin/env bash
# Grades a class's submissions of one lab with one command:
#   bash tutorials/grade.sh LAB SUBMISSIONS OUT
# LAB          the lab's folder with its solution/ (e.g. tutorials/lab4-trajectories): the
#              handout's graded files are its *.scn with a graded block, and solution/ is
#              flown first, as the reference every submission is compared with
# SUBMISSIONS  one folder per student, holding that student's copies of the lab's files
# OUT          gets one JUnit file per student and flight (OUT/STUDENT.xml, and
#              OUT/STUDENT.seedN.xml for a file graded over seeds, OUT/STUDENT.cflibN.xml
#              for one flown by a cflib script), the terminal output
#              (OUT/STUDENT.log) and OUT/grades.csv: student, verdict, expectations, failed,
#              graded block, why
#
# Only the handout's graded files are graded (the files with a
# "# --- graded below: do not edit ---" line): any other file of a submission, an edited
# exploration file or a file of the student's own, is ignored. A submission passes only when
#   - each graded file is there (else `missing FILE`) and its text from the graded line on
#     is the handout's, line endings aside (else `changed FILE`);
#   - `crazysim check` passes every graded file;
#   - its runs are the solution's: the same files, variants, seeds, simulated durations and
#     expectation names (else `runs differ from the solution's`; the log shows how), so that
#     a shortened run, another seed or a dropped sweep value cannot pass;
#   - it judged at least one expectation.
# A graded block may hold the line "# graded over seeds: 1 2 3": the file is then flown once
# per seed (`crazysim check --seed N`), the solution too, and every seed must pass.
# A graded block may hold the line "# flown by cflib: SCRIPT" (lab 10): the student's SCRIPT
# (a Python script on the stock cflib) is what is graded, flown against the lab's own
# scenario by tutorials/fly_cflib.sh (`crazysim serve`, the script, the verdicts); the
# student's copy of the scenario, if any, is not read (`missing SCRIPT` without the script).
# Python is $PYTHON, else python3, with cflib importable.
# Submissions are graded one at a time, or $GRADE_JOBS at once (8 for a lab flown by cflib:
# its flights wait on the wall clock; they start $GRADE_STAGGER seconds apart, 4 unless
# set, so that the scripts' start-ups do not pile up); grades.csv lists them in order.
# crazysim is taken from $CRAZYSIM, else from PATH. Exit code: 0 when the grading ran (whatever
# the grades), 2 on a usage error or when the solution itself does not pass.
set -uo pipefail
if [ $# -ne 3 ]; then
  echo "usage: bash tutorials/grade.sh LAB SUBMISSIONS OUT" >&2
  exit 2
fi
lab=${1%/} subs=${2%/} out=${3%/}
crazysim=${CRAZYSIM:-crazysim}
here=$(dirname "$0")
marker='# --- graded below: do not edit ---'

graded=()
for f in "$lab"/*.scn; do
  [ -f "$f" ] && grep -qxF -- "$marker" "$f" && graded+=("$(basename "$f")")
done
if [ ${#graded[@]} -eq 0 ]; then
  echo "grade.sh: $lab has no file with a graded block ($marker)" >&2
  exit 2
fi
if [ ! -d "$lab/solution" ]; then
  echo "grade.sh: $lab/solution is missing: grading compares each submission with it" >&2
  exit 2
fi

# The seeds a handout file is graded over ("# graded over seeds: ..." in its graded block).
seeds_of() {
  sed -n "/^$marker\$/,\$p" "$lab/$1" | sed -n 's/^# graded over seeds: *\([0-9 ]*\).*$/\1/p' |
    head -n 1
}

# The graded block of a file: its text from the graded line on, with the line endings
# normalised (a file saved with CRLF, as an editor on Windows does, is not a changed block;
# crazysim reads it alike).
graded_block() {
  sed 's/\r$//' "$1" | sed -n "/^$marker\$/,\$p"
}

# The cflib script that flies a handout file ("# flown by cflib: SCRIPT"), or nothing.
script_of() {
  graded_block "$lab/$1" | sed -n 's/^# flown by cflib: *\([^ ]*\) *$/\1/p' | head -n 1
}

# What a JUnit report says was flown, one line per expectation and run, without the folder:
# file|variant|seed|simulated seconds|expectation name.
runs_of() {
  awk '
    /<testsuite / { file = ""; variant = ""; seed = ""; sim = "" }
    /<property name="file"/ { file = $0; sub(/.*value="/, "", file); sub(/".*/, "", file)
                              n = split(file, p, "/"); file = p[n] }
    /<property name="variant"/ { variant = $0; sub(/.*value="/, "", variant); sub(/".*/, "", variant) }
    /<property name="seeds?"/ { seed = $0; sub(/.*value="/, "", seed); sub(/".*/, "", seed) }
    /<property name="sim_time_s"/ { sim = $0; sub(/.*value="/, "", sim); sub(/".*/, "", sim) }
    /<testcase / { name = $0; sub(/.* name="/, "", name); sub(/".*/, "", name)
                   print file "|" variant "|" seed "|" sim "|" name }
  ' "$@" | sort
}

# Flies the graded files of folder $1 as a submission: JUnit files $2.xml (the files as they
# are) and $2.seedN.xml (the files graded over seeds), terminal output appended to $2.log.
# Prints the worst exit code of crazysim.
fly() {
  local dir=$1 base=$2 worst=0 rc plain=() f s script n=0
  : > "$base.log"
  for f in "${graded[@]}"; do
    script=$(script_of "$f")
    if [ -n "$script" ]; then
      # The lab's scenario, flown by the submission's script.
      n=$((n + 1))
      [ -f "$dir/$script" ] || continue
      echo "--- $f, flown by $script" >> "$base.log"
      CRAZYSIM=$crazysim bash "$here/fly_cflib.sh" "$lab/$f" "$dir/$script" \
        --junit "$base.cflib$n.xml" >> "$base.log" 2>&1
      rc=$?
      [ $rc -gt $worst ] && worst=$rc
      continue
    fi
    [ -f "$dir/$f" ] || continue
    [ -z "$(seeds_of "$f")" ] && plain+=("$dir/$f")
  done
  if [ ${#plain[@]} -gt 0 ]; then
    "$crazysim" check -q -j 2 "${plain[@]}" --junit "$base.xml" >> "$base.log" 2>&1
    rc=$?
    [ $rc -gt $worst ] && worst=$rc
  fi
  for f in "${graded[@]}"; do
    [ -f "$dir/$f" ] && [ -z "$(script_of "$f")" ] || continue
    for s in $(seeds_of "$f"); do
      echo "--- $f, seed $s" >> "$base.log"
      "$crazysim" check -q -j 2 --seed "$s" "$dir/$f" --junit "$base.seed$s.xml" >> "$base.log" 2>&1
      rc=$?
      [ $rc -gt $worst ] && worst=$rc
    done
  done
  echo $worst
}

# The names of the expectations that failed in these JUnit reports, once each.
failed_names() {
  awk '/<testcase / { name = $0; sub(/.* name="/, "", name); sub(/".*/, "", name) }
       /<failure / && !seen[name]++ { printf "%s%s", sep, name; sep = " " }' "$@"
}

junits() { ls "$1".xml "$1".seed*.xml "$1".cflib*.xml 2>/dev/null; }

mkdir -p "$out"
ref="$out/.solution"
rc=$(fly "$lab/solution" "$ref")
if [ "$rc" != 0 ]; then
  echo "grade.sh: $lab/solution does not pass (see $ref.log): fix the lab before grading" >&2
  exit 2
fi
mapfile -t ref_files < <(junits "$ref")
runs_of "${ref_files[@]}" > "$ref.runs"

# Grades the submission in folder $1: its JUnit files and log in $out, its grades.csv row in
# $out/.row.STUDENT.
grade_one() {
  local dir=${1%/} student block why f script rc verdict mine tests failed x t fl er names reasons
  student=$(basename "$dir")
  rm -f "$out/$student".xml "$out/$student".seed*.xml "$out/$student".cflib*.xml
  block=intact
  why=()
  for f in "${graded[@]}"; do
    script=$(script_of "$f")
    if [ -n "$script" ]; then
      if [ ! -f "$dir/$script" ]; then
        block="missing $script"
        why+=("missing $script")
      fi
    elif [ ! -f "$dir/$f" ]; then
      block="missing $f"
      why+=("missing $f")
    elif ! cmp -s <(graded_block "$lab/$f") <(graded_block "$dir/$f"); then
      block="changed $f"
      why+=("changed $f")
    fi
  done
  rc=$(fly "$dir" "$out/$student")
  case $rc in
    0) verdict=pass ;;
    1) verdict=fail ;;
    2) verdict=error ;;
    4) verdict=fail ;;
    5) verdict=fail ;;
    *) verdict=internal_error ;;
  esac
  mapfile -t mine < <(junits "$out/$student")
  tests=0 failed=0
  for x in "${mine[@]}"; do
    t=$(grep -o '<testsuites [^>]*' "$x" | grep -o ' tests="[0-9]*"' | tr -dc 0-9)
    fl=$(grep -o '<testsuites [^>]*' "$x" | grep -o ' failures="[0-9]*"' | tr -dc 0-9)
    er=$(grep -o '<testsuites [^>]*' "$x" | grep -o ' errors="[0-9]*"' | tr -dc 0-9)
    tests=$((tests + ${t:-0})) failed=$((failed + ${fl:-0} + ${er:-0}))
  done
  if [ ${#mine[@]} -gt 0 ] && ! diff <(runs_of "${mine[@]}") "$ref.runs" > "$out/$student.runs.diff"; then
    why+=("runs differ from the solution's")
    {
      echo "--- the runs differ from the solution's (< this submission, > the solution):"
      echo "--- file|variant|seed|simulated s|expectation"
      cat "$out/$student.runs.diff"
    } >> "$out/$student.log"
  fi
  rm -f "$out/$student.runs.diff"
  if [ "$tests" -eq 0 ] || ! grep -q '<testcase [^>]* name="[^(]' "${mine[@]}" /dev/null; then
    why+=("no expectations")
  fi
  if [ "$verdict" = pass ] && [ ${#why[@]} -gt 0 ]; then verdict=fail; fi
  names=$(failed_names "${mine[@]}" /dev/null)
  [ -n "$names" ] && why+=("failed: $names")
  [ "$rc" = 4 ] && why+=("the script failed (see the log)")
  case $verdict in
    error) why+=("the scenario has errors") ;;
    internal_error) why+=("crazysim exited $rc") ;;
  esac
  reasons=$(IFS=';'; echo "${why[*]:--}")
  echo "$student,$verdict,$tests,$failed,$block,${reasons//;/; }" > "$out/.row.$student"
}

# How many submissions are graded at once: $GRADE_JOBS, else 1, or 8 for a lab flown by cflib
# scripts (its flights run at the wall clock's pace and mostly wait). Each flight has its own server on free ports and its own files in $out; the
# solution, flown first, has filled the scripts' TOC cache, so they only read it. The rows of
# grades.csv come in the submissions' order whatever the number.
jobs=${GRADE_JOBS:-} cflib=0
for f in "${graded[@]}"; do [ -n "$(script_of "$f")" ] && cflib=1; done
if [ -z "$jobs" ]; then
  jobs=1
  [ $cflib = 1 ] && jobs=8
fi
# A script's connection (Python, cflib's import, two links) takes a burst of CPU: flights
# started together share it and start late, past their windows on a loaded machine; they
# are started STAGGER seconds apart instead.
stagger=0
[ $cflib = 1 ] && [ "$jobs" -gt 1 ] && stagger=${GRADE_STAGGER:-4}
if ! [[ $jobs =~ ^[1-9][0-9]*$ ]]; then
  echo "grade.sh: GRADE_JOBS=$jobs: a number of submissions graded at once, 1 or more" >&2
  exit 2
fi
students=()
for dir in "$subs"/*/; do
  students+=("$(basename "$dir")")
  rm -f "$out/.row.$(basename "$dir")"
  if [ "$jobs" -eq 1 ]; then
    grade_one "$dir"
  else
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
    grade_one "$dir" &
    sleep "$stagger"
  fi
done
wait
echo "student,verdict,expectations,failed,graded_block,why" > "$out/grades.csv"
for student in "${students[@]}"; do
  if [ -f "$out/.row.$student" ]; then
    cat "$out/.row.$student" >> "$out/grades.csv"
    rm -f "$out/.row.$student"
  else
    echo "$student,internal_error,0,0,-,grade.sh did not grade it" >> "$out/grades.csv"
  fi
done
awk -F, '{ printf "%-10s %-8s %-12s %-6s %-22s %s\n", $1, $2, $3, $4, $5, $6 }' "$out/grades.csv"
