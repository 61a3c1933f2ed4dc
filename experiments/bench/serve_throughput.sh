#!/usr/bin/env bash
# A lockstep networked match's throughput against the in-process match's (issue 10's budget:
# at least 0.5): `coulomb match` and `coulomb serve` with ten coulomb-robot processes, same
# teams and seed, PAIRS times alternating; serve's time counts from all robots up. Twice: with
# each robot's checkpoint written to a file every match second, and kept in memory.
#   serve_throughput.sh [BUILD_DIR [MINUTES [PAIRS]]]     (defaults: build 2 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd) minutes=${2:-2} pairs=${3:-3}
coulomb=$build/experiments/coulomb robot=$build/agent/robot/coulomb-robot
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export COULOMB_REGISTRY=off
"$coulomb" export "$root/configs/teams/baseline.xml" --out home > /dev/null
teams=(--home "$root/configs/teams/baseline.xml" --away "$root/configs/teams/baseline.xml" --seed 7 --minutes "$minutes")
for checkpoints in files memory; do
for pair in $(seq 1 "$pairs"); do
  start=$(date +%s.%N)
  "$coulomb" match "${teams[@]}" --quiet > /dev/null
  local_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  "$root/experiments/scripts/serve_with_robots.sh" "$coulomb" "$robot" home home robots "${teams[@]}" --quiet \
    $([ "$checkpoints" = memory ] && echo --no-checkpoints) > served.txt
  served_s=$(sed -n 's/^coulomb serve: [0-9]* cycles in \([0-9.e+-]*\) s of wall time.*/\1/p' served.txt)
  lost=$(sed -n 's/.* \([0-9]*\) robot-cycles lost.*/\1/p' served.txt)
  printf 'checkpoints in %s, pair %d: in-process %.2f s, served %.2f s, ratio %.3f, robot-cycles lost %s\n' "$checkpoints" "$pair" "$local_s" "$served_s" \
    "$(awk -v a="$local_s" -v b="$served_s" 'BEGIN { print a / b }')" "$lost"
done
done
