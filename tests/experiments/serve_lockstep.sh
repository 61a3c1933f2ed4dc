#!/usr/bin/env bash
# coulomb serve with ten coulomb-robot processes on loopback, in lockstep, writes the replay log
# `coulomb match` writes in one process with the same seed, byte for byte: the robots run
# what was trained and evaluated. $1 coulomb, $2 coulomb-robot, $3 configs.
set -euo pipefail
coulomb=$1 robot=$2 configs=$3 work=$(mktemp -d)
robots=()
cleanup() {
  for pid in "${robots[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
export COULOMB_REGISTRY=off
"$coulomb" export "$configs/teams/baseline.xml" --out home > /dev/null
"$coulomb" export "$configs/teams/chaser.xml" --out away > /dev/null
teams=(--home "$configs/teams/baseline.xml" --away "$configs/teams/chaser.xml" --seed 5 --minutes 0.3333333333)
"$coulomb" match "${teams[@]}" --log in-process.jsonl --quiet > in-process.txt

"$coulomb" serve "${teams[@]}" --log served.jsonl --robots robots --quiet > served.txt 2> served.err &
server=$!
for _ in $(seq 1 300); do [ -f robots/c5.xml ] && break; sleep 0.1; done
[ -f robots/c5.xml ] || { echo "serve wrote no robot files"; cat served.err; exit 1; }
for team in m c; do
  bundle=$([ "$team" = m ] && echo home || echo away)
  for n in 1 2 3 4 5; do
    "$robot" --bundle "$bundle" --config "robots/$team$n.xml" > "robot-$team$n.txt" 2>&1 &
    robots+=($!)
  done
done
wait "$server" || { echo "serve failed"; cat served.err; tail -n 3 robot-*.txt; exit 1; }
cmp in-process.jsonl served.jsonl || { echo "the served match's log differs from the in-process match's"; exit 1; }
grep -q "^coulomb serve: 0 robot-cycles lost" served.txt || { echo "robot cycles were lost"; cat served.txt; exit 1; }
diff <(head -1 in-process.txt) <(grep -v "^coulomb serve:" served.txt | head -1)
echo "served match = in-process match: $(wc -l < served.jsonl) log lines, $(head -1 in-process.txt)"
