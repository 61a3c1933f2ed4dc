#!/usr/bin/env bash
# coulomb serve with ten coulomb-robot processes on loopback, in lockstep, writes the replay log
# `coulomb match` writes in one process with the same seed, byte for byte: the robots run
# what was trained and evaluated. $1 coulomb, $2 coulomb-robot, $3 configs, $4 the scripts folder.
set -euo pipefail
coulomb=$1 robot=$2 configs=$3 scripts=$4 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export COULOMB_REGISTRY=off
"$coulomb" export "$configs/teams/baseline.xml" --out home > /dev/null
"$coulomb" export "$configs/teams/chaser.xml" --out away > /dev/null
teams=(--home "$configs/teams/baseline.xml" --away "$configs/teams/chaser.xml" --seed 5 --minutes 0.3333333333)
"$coulomb" match "${teams[@]}" --log in-process.jsonl --quiet > in-process.txt
# A generous deadline: a robot process stalled on this shared machine (once for over 2 s in
# about 100 000 robot-cycles) must not lose a command and change the log.
if ! "$scripts/serve_with_robots.sh" "$coulomb" "$robot" home away robots "${teams[@]}" --log served.jsonl --quiet \
     --deadline 10 > served.txt 2> served.err; then
  echo "serve failed"; cat served.err; tail -n 3 robots/*.out; exit 1
fi
cmp in-process.jsonl served.jsonl || { echo "the served match's log differs from the in-process match's"; exit 1; }
grep -q " 0 robot-cycles lost" served.txt || { echo "robot cycles were lost"; cat served.txt; exit 1; }
diff <(head -1 in-process.txt) <(grep -v "^coulomb serve:" served.txt | head -1)
grep -q "stopped by SIGTERM after 601 lockstep cycles" robots/m1.out || { echo "m1 did not step every cycle"; cat robots/m1.out; exit 1; }
echo "served match = in-process match: $(wc -l < served.jsonl) log lines, $(head -1 in-process.txt)"
