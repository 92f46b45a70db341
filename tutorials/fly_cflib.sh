#!/usr/bin/env bash
# Flies a cflib script against `crazysim serve` in one command, and judges the flight:
#   bash tutorials/fly_cflib.sh SCENARIO SCRIPT [SERVE OPTIONS...]
# SCENARIO  the world and the drones (and the expectations that judge the flight)
# SCRIPT    a Python script using the stock cflib: it gets the drones' URIs as its
#           arguments, in the scenario's drone order (udp://127.0.0.1:PORT ...)
# SERVE OPTIONS are passed to `crazysim serve` (e.g. --junit FILE, --json FILE).
#
# It starts `crazysim serve SCENARIO --base-port 0` (free ports: parallel runs never
# collide), waits for its ready line, runs the script with the URIs the server printed, and
# waits for the session to end at the scenario's duration (a script still running then has
# lost its drones and is stopped). It prints the script's output as it runs, then the
# server's, with the verdicts. What flew the drones is the script alone: the scenario's own
# timeline is not played.
#
# Exit code: the server's (0 every expectation holds, 1 one fails, 2 the scenario has errors,
# 3 an internal error), or 4 when the flight passed but the script itself failed (a Python
# error, a non-zero exit). crazysim is $CRAZYSIM, else crazysim on PATH; Python is $PYTHON,
# else python3 on PATH, with cflib importable (pip install cflib, or PYTHONPATH).
set -uo pipefail
if [ $# -lt 2 ]; then
  echo "usage: bash tutorials/fly_cflib.sh SCENARIO SCRIPT [SERVE OPTIONS...]" >&2
  exit 2
fi
scenario=$1 script=$2
shift 2
crazysim=${CRAZYSIM:-crazysim}
python=${PYTHON:-python3}
if [ ! -f "$script" ]; then
  echo "fly_cflib.sh: $script: no such script" >&2
  exit 2
fi
# Waits for a child to end, through a Ctrl-C that interrupts `wait`; returns its exit code.
wait_for() {
  local rc
  wait "$1"
  rc=$?
  while kill -0 "$1" 2>/dev/null; do
    wait "$1"
    rc=$?
  done
  return $rc
}

log=$(mktemp "${TMPDIR:-/tmp}/fly_cflib.XXXXXX")
trap 'rm -f "$log"' EXIT

"$crazysim" serve "$scenario" --base-port 0 "$@" > "$log" 2>&1 &
server=$!
# Ctrl-C: the server stops, judges the time flown and prints its verdicts.
trap 'kill -INT $server 2>/dev/null' INT TERM

# The ready line comes once the sockets are bound and the first tick is flown (bounded by
# the set-up: an app build, a firmware checkout).
ready=0
for ((i = 0; i < 2400; i++)); do
  if grep -q '^crazysim serve: ready (base port [0-9]*)' "$log"; then ready=1; break; fi
  kill -0 $server 2>/dev/null || break
  sleep 0.05
done
if [ $ready = 0 ]; then
  kill -INT $server 2>/dev/null
  wait_for $server
  rc=$?
  cat "$log"
  echo "fly_cflib.sh: the server did not get ready" >&2
  [ $rc = 0 ] && rc=2
  exit $rc
fi
mapfile -t uris < <(sed -n 's/^[^ ]*  \(udp:\/\/[0-9.]*:[0-9]*\)$/\1/p' "$log")

"$python" "$script" "${uris[@]}" &
client=$!
wait_for $server
rc=$?
stopped=0
if kill -0 $client 2>/dev/null; then
  sleep 2  # its last calls reach a server that is gone
  if kill -0 $client 2>/dev/null; then
    kill $client 2>/dev/null
    stopped=1
  fi
fi
wait_for $client
script_rc=$?
cat "$log"
if [ $stopped = 1 ]; then
  echo "fly_cflib.sh: the script was still running when the session ended; stopped"
elif [ $script_rc != 0 ]; then
  echo "fly_cflib.sh: the script exited $script_rc"
  [ $rc = 0 ] && rc=4
fi
exit $rc
