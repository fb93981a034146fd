#!/bin/sh
# run-client-server.sh RANKS MPIEXEC PVSERVER PVPYTHON SCRIPT [SCRIPT ARGS...]
# Starts `MPIEXEC -np RANKS PVSERVER` on a free loopback port, waits until it
# accepts connections, runs `PVPYTHON SCRIPT --connect localhost:PORT ...`,
# stops the server and exits with the client's status. Extra mpiexec flags
# come from SPT_MPI_FLAGS.
ranks="$1"; mpiexec="$2"; pvserver="$3"; pvpython="$4"; shift 4
port=$(( 20000 + $$ % 20000 ))
log="$(mktemp)"
# shellcheck disable=SC2086
"$mpiexec" -np "$ranks" $SPT_MPI_FLAGS "$pvserver" --server-port="$port" > "$log" 2>&1 &
server=$!
waited=0
until grep -q "Accepting connection" "$log"; do
  if ! kill -0 "$server" 2>/dev/null || [ "$waited" -ge 120 ]; then
    cat "$log"
    echo "run-client-server: pvserver did not start"
    kill "$server" 2>/dev/null
    exit 1
  fi
  sleep 1
  waited=$((waited + 1))
done
script="$1"; shift
"$pvpython" "$script" --connect "localhost:$port" "$@"
status=$?
sleep 1
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
echo "---- pvserver output ----"
cat "$log"
rm -f "$log"
exit "$status"
