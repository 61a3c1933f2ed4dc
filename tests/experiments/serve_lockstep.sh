#!/usr/bin/env bash
# coulomb serve with ten coulomb-robot processes and the two base stations (coulomb-robot
# --coach, serve their referee box) on loopback, in lockstep, writes the replay log
# `coulomb match` writes in one process with the same seed, byte for byte: the robots run
# what was trained and evaluated. Twice: a 20-second match against the chaser, and a 2-minute
# baseline match with camera losses after which the supervisor restarts layers in both teams
# (with the ports left to the kernel, a Gate restart once moved a robot's port and cost it a cycle). $1 coulomb, $2 coulomb-robot, $3 configs, $4 the scripts folder.
set -euo pipefail
coulomb=$1 robot=$2 configs=$3 scripts=$4 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export COULOMB_REGISTRY=off
"$coulomb" export "$configs/teams/baseline.xml" --out baseline > /dev/null
"$coulomb" export "$configs/teams/chaser.xml" --out chaser > /dev/null

same_log() {  # away seed minutes [--fault ...]
  local away=$1 seed=$2 minutes=$3 name="$1-$2"
  shift 3
  local teams=(--home "$configs/teams/baseline.xml" --away "$configs/teams/$away.xml" --seed "$seed" --minutes "$minutes" "$@")
  "$coulomb" match "${teams[@]}" --log "$name-in-process.jsonl" > "$name-in-process.txt"
  # A generous deadline: a robot process stalled on this shared machine must not lose a
  # command and change the log.
  if ! "$scripts/serve_with_robots.sh" "$coulomb" "$robot" baseline "$away" "robots-$name" "${teams[@]}" \
       --log "$name-served.jsonl" --deadline 10 > "$name-served.txt" 2> "$name-served.err"; then
    echo "serve failed"; cat "$name-served.err"; tail -n 3 "robots-$name"/*.out; exit 1
  fi
  cmp "$name-in-process.jsonl" "$name-served.jsonl" || { echo "$name: the served log differs from the in-process one"; exit 1; }
  grep -q " 0 robot-cycles lost" "$name-served.txt" || { echo "$name: robot cycles were lost"; cat "$name-served.txt"; exit 1; }
  grep -q " 0 station-cycles lost" "$name-served.txt" || { echo "$name: base-station cycles were lost"; cat "$name-served.txt"; exit 1; }
  diff <(head -1 "$name-in-process.txt") <(grep -v "^coulomb serve:" "$name-served.txt" | head -1)
  echo "$name: served = in-process, $(wc -l < "$name-served.jsonl") log lines, $(head -1 "$name-in-process.txt"); layer restarts: $(grep '^layer restarts' "$name-in-process.txt" | tr -s ' ')"
}
same_log chaser 5 0.3333333333
grep -q "stopped by SIGTERM after 601 lockstep cycles" robots-chaser-5/m1.out || { echo "m1 did not step every cycle"; cat robots-chaser-5/m1.out; exit 1; }
# The base stations are processes too, stepped every cycle, serve their referee box: each
# relayed the referee's commands it heard over TCP, and none came after its tick.
for station in magenta cyan; do
  out=robots-chaser-5/$station-station.out
  grep -q "base station stopped by SIGTERM after 601 cycles: [1-9][0-9]* reports taken, 0 refused, [1-9][0-9]* referee commands relayed" "$out" &&
    grep -q "0 clock datagrams refused, 0 ticks whose referee messages came late" "$out" ||
    { echo "the $station base station did not step every cycle in lockstep"; cat "$out"; exit 1; }
done
grep -Eq "base stations: 0 station-cycles lost \(0 of their datagrams dropped with them\), [1-9][0-9]* referee commands sent, [1-9][0-9]* worldstates received \(0 refused\)" chaser-5-served.txt ||
  { echo "serve's referee box did not hear the stations"; cat chaser-5-served.txt; exit 1; }
# Camera losses long enough for the supervisor to restart the Gate, in a robot of each team
# (a match's own faults came and went with every change to the game).
same_log baseline 1 2 --fault camera-loss:m2:10-13 --fault camera-loss:c4:40-43
grep -Eq "^layer restarts +[1-9][0-9]* +[1-9][0-9]*$" baseline-1-in-process.txt ||
  { echo "the 2-minute match restarts no layer in one team: make its camera losses longer"; exit 1; }
