#!/usr/bin/env bash
# Open MPI spreads the matches: `mpirun -n 3` evaluate and CMA-ES train write files byte for
# byte those of --jobs 1 and --jobs 2; a batch a rank cannot play fails the command with the
# rank's reason, and no rank is left waiting.
set -euo pipefail
source "$(dirname "$0")/script_helpers.sh"
coulomb=$1 configs=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
use_local_mpi
export COULOMB_REGISTRY=off
mpi=(mpirun -n 3 --oversubscribe)

pairing=(--candidate "$configs/teams/chaser.xml" --baseline "$configs/teams/baseline.xml" --matches 8 --minutes 0.25 --seed 41)
"$coulomb" evaluate "${pairing[@]}" --jobs 1 --csv one.csv > one.txt
"$coulomb" evaluate "${pairing[@]}" --jobs 2 --csv two.csv > two.txt
"${mpi[@]}" "$coulomb" evaluate "${pairing[@]}" --csv ranks.csv > ranks.txt 2> ranks.err
cmp one.csv two.csv
cmp one.csv ranks.csv || { echo "mpirun's evaluation differs from --jobs 1"; exit 1; }
diff <(sed 's/one.csv//' one.txt) <(sed 's/ranks.csv//' ranks.txt) || { echo "the reports differ"; exit 1; }
grep -q 'coulomb: mpi: 8 matches on 3 ranks' ranks.err || { cat ranks.err; echo "no coordinator line"; exit 1; }

league=(--league "$configs/teams/chaser.xml" "$configs/teams/baseline.xml" "$configs/teams/keeper-only.xml" --matches 2 --minutes 0.2 --seed 9)
"$coulomb" evaluate "${league[@]}" --jobs 1 --csv league-one.csv > /dev/null
"${mpi[@]}" "$coulomb" evaluate "${league[@]}" --csv league-ranks.csv > /dev/null 2>&1
cmp league-one.csv league-ranks.csv || { echo "the league differs under mpirun"; exit 1; }

# CMA-ES: every file of the run folder, the learned team and its curve included.
tiny_cmaes_experiment "$configs" 1 > tiny.xml
"$coulomb" train tiny.xml --jobs 1 --results one > /dev/null 2>&1
"$coulomb" train tiny.xml --jobs 2 --results two > /dev/null 2>&1
"${mpi[@]}" "$coulomb" train tiny.xml --results ranks > /dev/null 2>&1
for f in one/*/*; do
  name=${f#one/*/}
  cmp "$f" two/*/"$name" || { echo "--jobs 2 differs in $name"; exit 1; }
  cmp "$f" ranks/*/"$name" || { echo "mpirun differs in $name"; exit 1; }
done

# A team whose tree is unreadable: one error line naming it, a non-zero exit, and every rank
# released (timeout would fail a hang).
sed 's#<tree file="[^"]*"#<tree file="nosuch-tree.xml"#' "$configs/teams/chaser.xml" > broken.xml
if timeout 120 "${mpi[@]}" "$coulomb" evaluate --candidate broken.xml --baseline "$configs/teams/baseline.xml" \
    --matches 2 --minutes 0.2 > broken.out 2> broken.err; then
  echo "a broken team was played"; exit 1
fi
grep -q 'coulomb: error: .*nosuch-tree.xml' broken.err || { cat broken.err; echo "no error naming the tree"; exit 1; }
echo "mpi matches OK"
