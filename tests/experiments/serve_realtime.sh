#!/usr/bin/env bash
# coulomb serve --realtime: the ten coulomb-robot processes keep their own wall clocks (no
# tick), serve starts a cycle every control period of wall time and takes what each robot last
# sent. A 10-second match must take at least its 10 s, every robot must have cycled on its own
# clock and commanded its motors in most of the match's cycles, and nothing may be refused.
# $1 coulomb, $2 coulomb-robot, $3 configs, $4 the scripts folder.
set -euo pipefail
coulomb=$1 robot=$2 configs=$3 scripts=$4 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export COULOMB_REGISTRY=off
"$coulomb" export "$configs/teams/baseline.xml" --out baseline > /dev/null
if ! "$scripts/serve_with_robots.sh" "$coulomb" "$robot" baseline baseline robots \
     --home "$configs/teams/baseline.xml" --away "$configs/teams/baseline.xml" --seed 4 --minutes 0.1666666667 \
     --realtime --log served.jsonl > served.txt 2> served.err; then
  echo "serve failed"; cat served.err; tail -n 3 robots/*.out; exit 1
fi
cat served.txt | head -3
summary=$(grep "^coulomb serve: .* cycles in" served.txt)
grep -q "^coulomb serve: all ten robots and both base stations up; playing in real time" served.txt || { echo "not in real time"; exit 1; }
grep -q "^coulomb serve: 301 cycles in" <<< "$summary" || { echo "not the match's 301 cycles: $summary"; exit 1; }
wall=$(sed -E 's/.* cycles in ([0-9.]+) s of wall time.*/\1/' <<< "$summary")
# Real time never runs ahead of the clock: 300 periods of 1/30 s after the first cycle.
awk -v w="$wall" 'BEGIN { exit !(w >= 9.99) }' || { echo "ran ahead of real time: $wall s"; exit 1; }
grep -q " 0 datagrams refused" <<< "$summary" || { echo "datagrams refused: $summary"; exit 1; }
missed=$(sed -E 's/.*; ([0-9]+) robot-cycles without a new command.*/\1/' <<< "$summary")
# 3010 robot-cycles: a robot whose own cycle runs beside the match's misses one now and then.
[ "$missed" -lt 1505 ] || { echo "the robots commanded too few cycles: $summary"; exit 1; }
# The header and 302 frames, as coulomb match writes for a match of this length.
[ "$(wc -l < served.jsonl)" -eq 303 ] || { echo "the log does not hold the match's cycles"; exit 1; }
for f in robots/m1.out robots/c5.out; do
  cycles=$(sed -nE 's/.*stopped by SIGTERM after ([0-9]+) cycles,.*/\1/p' "$f")
  [ -n "$cycles" ] && [ "$cycles" -ge 250 ] || { echo "$f did not cycle on its own clock"; cat "$f"; exit 1; }
done
# The base stations on their own clocks too: each relayed the box's commands to its players,
# and serve, their box, heard their worldstates.
grep -Eq "^coulomb serve: base stations: [1-9][0-9]* referee commands sent, [1-9][0-9]* worldstates received \(0 refused\), 0 datagrams refused" served.txt ||
  { echo "serve's referee box did not hear the stations"; cat served.txt; exit 1; }
for f in robots/magenta-station.out robots/cyan-station.out; do
  grep -Eq "stopped by SIGTERM after [0-9]{3,} cycles: [1-9][0-9]* reports taken, 0 refused, [1-9][0-9]* referee commands relayed" "$f" ||
    { echo "$f did not relay on its own clock"; cat "$f"; exit 1; }
done
echo "real time: $summary"
