#!/usr/bin/env bash
# A CMA-ES run under mpirun whose rank 2 is killed (kill -9) mid-run ends; `train --resume`
# continues it to files byte for byte those of an uninterrupted --jobs 1 run.
set -euo pipefail
source "$(dirname "$0")/script_helpers.sh"
coulomb=$1 configs=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
use_local_mpi
export COULOMB_REGISTRY=off
tiny_cmaes_experiment "$configs" 4 > tiny.xml
"$coulomb" train tiny.xml --jobs 1 --results whole > /dev/null 2>&1

mpirun -n 3 --oversubscribe "$coulomb" train tiny.xml --results killed > /dev/null 2>&1 &
launcher=$!
run=""
for _ in $(seq 1 600); do  # up to 60 s for four evaluations on record
  run=$(ls -d killed/*/ 2>/dev/null | head -1 || true)
  if [ -n "$run" ] && [ -f "$run/checkpoint.csv" ] && [ "$(wc -l < "$run/checkpoint.csv")" -ge 5 ]; then break; fi
  sleep 0.1
done
victim=""
for pid in $(pgrep -f "coulomb train tiny.xml --results killed" || true); do
  if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=2'; then victim=$pid; fi
done
[ -n "$victim" ] || { echo "rank 2 was not found running"; exit 1; }
kill -9 "$victim"
if wait "$launcher"; then echo "the run went on without its rank"; exit 1; fi
[ ! -e "$run/summary.json" ] || { echo "the killed run says it finished"; exit 1; }

"$coulomb" train tiny.xml --resume "$run" --jobs 1 > /dev/null 2>&1
for f in whole/*/*; do
  name=${f#whole/*/}
  cmp "$f" "$run/$name" || { echo "the resumed run differs in $name"; exit 1; }
done
echo "killed rank resumed OK ($(wc -l < "$run/checkpoint.csv") checkpoint lines)"
