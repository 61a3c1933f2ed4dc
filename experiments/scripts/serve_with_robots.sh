#!/usr/bin/env bash
# Plays `coulomb serve` with its ten robots and two base stations as coulomb-robot processes on
# this machine: starts serve, waits for the files it writes, starts one coulomb-robot per robot
# file (Magenta's from the home bundle, Cyan's from the away bundle) and one coulomb-robot
# --coach per team, waits for serve, stops them all.
#   serve_with_robots.sh COULOMB COULOMB_ROBOT HOME_BUNDLE AWAY_BUNDLE ROBOTS_DIR SERVE_ARGS...
# serve's output goes to stdout, each process's to ROBOTS_DIR/<robot>.out (the stations'
# to magenta-station.out, cyan-station.out). Exit: serve's.
set -euo pipefail
coulomb=$1 robot=$2 home=$3 away=$4 dir=$5
shift 5
pids=()
stop_robots() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_robots EXIT
rm -f "$dir/cyan-station.xml"
"$coulomb" serve --robots "$dir" "$@" &
server=$!
# The stations' files are written last.
for _ in $(seq 1 600); do [ -f "$dir/cyan-station.xml" ] || ! kill -0 "$server" 2>/dev/null && break; sleep 0.05; done
if [ -f "$dir/cyan-station.xml" ]; then
  for team in m c; do
    bundle=$home station=magenta
    [ "$team" = c ] && bundle=$away station=cyan
    "$robot" --bundle "$bundle" --coach --config "$dir/$station-station.xml" > "$dir/$station-station.out" 2>&1 &
    pids+=($!)
    for n in 1 2 3 4 5; do
      "$robot" --bundle "$bundle" --config "$dir/$team$n.xml" > "$dir/$team$n.out" 2>&1 &
      pids+=($!)
    done
  done
fi
status=0
wait "$server" || status=$?
exit "$status"
