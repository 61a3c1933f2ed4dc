#!/usr/bin/env bash
# A robot process killed (kill -9) in the middle of a served match and started again resumes
# from its checkpoint; the match finishes, and the log counts that robot's lost commands (and
# no other's): the cycle that waited the deadline, and those while it was down, which serve
# no longer waits for until it speaks again. Cyan's base station is killed and started again
# as well: serve loses at most its one cycle at the deadline, then takes the new station's
# ports and referee-box link from its hello, and the new station plays on. $1 coulomb, $2 coulomb-robot, $3 configs, $4 the scripts folder.
set -euo pipefail
coulomb=$1 robot=$2 configs=$3 scripts=$4 work=$(mktemp -d)
restarted="" station=""
cleanup() {
  [ -z "$restarted" ] || kill "$restarted" 2>/dev/null || true
  [ -z "$station" ] || kill "$station" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
export COULOMB_REGISTRY=off
"$coulomb" export "$configs/teams/baseline.xml" --out team > /dev/null
"$scripts/serve_with_robots.sh" "$coulomb" "$robot" team team "$work/robots" --home "$configs/teams/baseline.xml" \
  --away "$configs/teams/baseline.xml" --seed 4 --minutes 1 --log served.jsonl > served.txt 2> served.err &
served=$!
# m3 is killed once it has written a checkpoint (after a second of match time) and the match is
# well under way.
for _ in $(seq 1 600); do [ -s "$work/robots/m3.checkpoint" ] && [ -s "$work/robots/m3.xml" ] && break; sleep 0.05; done
sleep 1
victim=$(pgrep -f -- "--config $work/robots/m3.xml" || true)  # this run's m3, not another test's
coach=$(pgrep -f -- "--config $work/robots/cyan-station.xml" || true)
[ -n "$victim" ] && [ -n "$coach" ] || { echo "m3 or the Cyan station was not found running"; cat served.err; exit 1; }
kill -9 "$victim" "$coach"
sleep 0.5
"$robot" --bundle team --config "$work/robots/m3.xml" > m3-again.out 2>&1 &
restarted=$!
"$robot" --bundle team --coach --config "$work/robots/cyan-station.xml" > cyan-again.out 2>&1 &
station=$!
wait "$served" || { echo "serve failed"; cat served.err; exit 1; }
kill "$restarted" "$station"
wait "$restarted" || true
wait "$station" || true
restarted="" station=""
grep -q "resumed from" m3-again.out || { echo "m3 did not resume from its checkpoint"; cat m3-again.out; exit 1; }
steps=$(sed -n 's/.*after \([0-9]*\) lockstep cycles.*/\1/p' m3-again.out)
[ "${steps:-0}" -gt 100 ] || { echo "m3 did not play on after its restart"; cat m3-again.out; exit 1; }
lost_m3=$(grep -c '"lost":\[2\]' served.jsonl || true)
lost_any=$(grep -c '"lost"' served.jsonl || true)
[ "$lost_m3" -ge 1 ] && [ "$lost_m3" -eq "$lost_any" ] || { echo "lost: m3 $lost_m3, any $lost_any"; exit 1; }
grep -Eq "^commands lost +$lost_m3 +0$" served.txt || { echo "the summary does not count m3's $lost_m3 lost commands"; cat served.txt; exit 1; }
# At most one station cycle is lost: none when the killed station had answered its last tick
# and its successor's hello came before the next one (serve reads it while m3's deadline runs).
station_lost=$(sed -n 's/.*base stations: \([0-9]*\) station-cycles lost.*/\1/p' served.txt)
[ "${station_lost:-9}" -le 1 ] && [ "$(grep -c '"stations_lost":\[1\]' served.jsonl || true)" -eq "$station_lost" ] ||
  { echo "not at most the Cyan station's one lost cycle, marked in the log"; cat served.txt; exit 1; }
played=$(sed -n 's/.*base station stopped by SIGTERM after \([0-9]*\) cycles.*/\1/p' cyan-again.out)
[ "${played:-0}" -gt 100 ] && grep -q " [1-9][0-9]* referee commands relayed" cyan-again.out ||
  { echo "the restarted Cyan station did not play on"; cat cyan-again.out; exit 1; }
echo "Cyan's base station killed and started again: $station_lost station cycles lost, $played cycles after its restart"
echo "m3 killed and resumed: $lost_m3 commands lost, $steps cycles after its restart; $(grep '^coulomb serve: [0-9]* cycles' served.txt)"
