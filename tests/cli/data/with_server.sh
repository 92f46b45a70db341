#!/bin/sh
# Runs a client against `crazysim serve` on free ports, for the tests/cli/example_*.cmake:
#   with_server.sh CRAZYSIM SCENARIO OUTDIR CLIENT [ARGS...]
# starts `serve SCENARIO --base-port 0` (output in OUTDIR/server.txt), waits for its ready
# line (bounded: 600 s of set-up, or the server's exit), runs CLIENT ARGS --base-port P
# (output in OUTDIR/client.txt), then stops the server with Ctrl-C (SIGINT) and appends
# "server exit N" to server.txt. Exits with the client's status (1 when never ready).
crazysim=$1 scenario=$2 out=$3
shift 3
"$crazysim" serve "$scenario" --base-port 0 > "$out/server.txt" 2>&1 &
server=$!
ready="crazysim serve: ready (base port"
tries=0
until grep -q "$ready" "$out/server.txt"; do
  tries=$((tries + 1))
  if [ "$tries" -gt 6000 ] || ! kill -0 "$server" 2>/dev/null; then
    echo "the server did not get ready" > "$out/client.txt"
    kill -INT "$server" 2>/dev/null
    wait "$server"
    echo "server exit $?" >> "$out/server.txt"
    exit 1
  fi
  sleep 0.1
done
port=$(sed -n 's/.*crazysim serve: ready (base port \([0-9]*\)).*/\1/p' "$out/server.txt")
"$@" --base-port "$port" > "$out/client.txt" 2>&1
rc=$?
kill -INT "$server"
wait "$server"
echo "server exit $?" >> "$out/server.txt"
exit $rc
