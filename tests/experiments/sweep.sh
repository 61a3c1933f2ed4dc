#!/usr/bin/env bash
# coulomb sweep: a grid of two settings x two training seeds trains four teams with distinct
# seeds and evaluates each on the same held-out seeds; run again it redoes nothing; a lost
# evaluation and an interrupted training are redone or resumed to the same table.
set -euo pipefail
source "$(dirname "$0")/script_helpers.sh"
coulomb=$1 configs=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export COULOMB_REGISTRY="$work/registry.sqlite"
tiny_cmaes_experiment "$configs" 1 > tiny.xml
args=(tiny.xml --training-seeds 2 --set learner.sigma=0.3,0.6 --matches 2 --minutes 0.2 --out sw)
"$coulomb" sweep "${args[@]}" > first.txt 2> /dev/null
grep -q 'trained 4 and evaluated 4 this time' first.txt || { cat first.txt; echo "not four trainings"; exit 1; }
grep -q '^setting 1 (sigma=0.6) vs chaser: mean goal difference' first.txt || { cat first.txt; echo "no row for sigma 0.6"; exit 1; }
[ "$(wc -l < sw/sweep.csv)" -eq 3 ] || { cat sw/sweep.csv; echo "sweep.csv is not two rows"; exit 1; }
# Each training its own learner seed and match seeds; the setting's value in its experiment.
grep -q 'seed="8"' sw/setting-1/seed-1/experiment.xml || { echo "seed 1 kept the learner's seed"; exit 1; }
grep -q 'seed="2"' sw/setting-1/seed-1/experiment.xml || { echo "seed 1 kept the match seeds"; exit 1; }
grep -q 'sigma="0.6"' sw/setting-1/seed-1/experiment.xml || { echo "setting 1's sigma is not in its experiment"; exit 1; }
test -s sw/learning-curves.svg || { echo "no learning curves"; exit 1; }
cp sw/sweep.csv first.csv

"$coulomb" sweep "${args[@]}" > again.txt 2> /dev/null
grep -q 'trained 0 and evaluated 0 this time' again.txt || { cat again.txt; echo "a finished sweep was redone"; exit 1; }
rm sw/setting-0/seed-1/evaluation-0.json
rm "$(cat sw/setting-1/seed-0/run-folder.txt)/summary.json"
"$coulomb" sweep "${args[@]}" > resumed.txt 2> /dev/null
grep -q 'trained 1 and evaluated 1 this time' resumed.txt || { cat resumed.txt; echo "not exactly the lost work redone"; exit 1; }
cmp first.csv sw/sweep.csv || { echo "the resumed sweep's table differs"; exit 1; }
# A learned team changed since it was evaluated (here only by a comment): evaluated again.
echo '<!-- edited -->' >> "$(cat sw/setting-0/seed-0/run-folder.txt)/params.xml"
"$coulomb" sweep "${args[@]}" > edited.txt 2> /dev/null
grep -q 'trained 0 and evaluated 1 this time' edited.txt || { cat edited.txt; echo "a changed team kept its old evaluation"; exit 1; }
cmp first.csv sw/sweep.csv || { echo "the same play gave another table"; exit 1; }
"$coulomb" runs --kind sweep | grep -q finished || { echo "the sweep is not in the registry"; exit 1; }
# More training seeds continue the sweep (training k does not depend on how many there are);
# back to two, nothing is redone and the table is the first one.
grown=("${args[@]}"); grown[2]=3
"$coulomb" sweep "${grown[@]}" > grown.txt 2> /dev/null
grep -q 'trained 2 and evaluated 2 this time' grown.txt || { cat grown.txt; echo "a third seed was not added to each setting"; exit 1; }
grep -q 'seed="3"' sw/setting-0/seed-2/experiment.xml || { echo "the third seed's matches do not follow the second's"; exit 1; }
"$coulomb" sweep "${args[@]}" > back.txt 2> /dev/null
grep -q 'trained 0 and evaluated 0 this time' back.txt || { cat back.txt; echo "going back to two seeds redid work"; exit 1; }
cmp first.csv sw/sweep.csv || { echo "two seeds of the grown sweep give another table"; exit 1; }

# Its page: the plan, a row per setting with the interval across seeds, the curves inlined.
"$coulomb" report sw --html sweep.html > /dev/null
grep -q '<title>coulomb sweep: cmaes-vs-chaser</title>' sweep.html || { echo "the sweep page has no title"; exit 1; }
grep -q '<td>\[0.6\]</td><td>chaser</td><td class="num">2</td>' sweep.html || { echo "no row for sigma 0.6 over 2 seeds"; exit 1; }
grep -q 'src="data:image/svg+xml;base64,' sweep.html || { echo "the curves are not on the page"; exit 1; }

# Bad input: one line, exit 2, nothing written.
if "$coulomb" sweep tiny.xml --set learner.nosuch=1 --out never 2> bad.err; then echo "an unknown option was swept"; exit 1; fi
grep -q "coulomb: error: --set: cmaes has no option 'nosuch'" bad.err || { cat bad.err; exit 1; }
if "$coulomb" sweep tiny.xml --set learner.sigma=0.3 --out sw 2> other.err; then echo "another sweep took the folder"; exit 1; fi
grep -q 'holds another sweep' other.err || { cat other.err; exit 1; }
test ! -e never || { echo "a refused sweep wrote its folder"; exit 1; }
# An online learner learns in one match at a time: with --jobs 2 the sweep trains its seeds
# side by side, each in a process of its own, and learns what it learns with one job.
sed -e 's/minutes="5"/minutes="1"/' -e 's/matches="20"/matches="2"/' -e "s#\.\./#$configs/#g" \
    "$configs/experiments/psi-mdp-vs-baseline.xml" > psi.xml
online=(psi.xml --training-seeds 3 --matches 2 --minutes 0.2 --seed 900000)
"$coulomb" sweep "${online[@]}" --out one > one.txt 2> /dev/null
"$coulomb" sweep "${online[@]}" --jobs 2 --out two > two.txt 2> two.err
grep -q 'coulomb: sweep: training 3 seeds in 2 processes' two.err || { cat two.err; echo "the seeds were not trained side by side"; exit 1; }
grep -q 'trained 3 and evaluated 3 this time' two.txt || { cat two.txt; echo "not three trainings"; exit 1; }
for k in 0 1 2; do
  for f in params.xml metrics.csv; do
    cmp "$(cat one/setting-0/seed-$k/run-folder.txt)/$f" "$(cat two/setting-0/seed-$k/run-folder.txt)/$f" ||
      { echo "seed $k trained beside another wrote another $f"; exit 1; }
  done
done
cat two/setting-0/seed-*/runs/*/policy.csv | grep -q -e ',kick,' -e ',move,' || { echo "no seed learned a choice: nothing compared"; exit 1; }
cmp one/sweep.csv two/sweep.csv || { echo "the side-by-side trainings give another table"; exit 1; }
test ! -e two/.trainings || { echo "the trainings' work folder was left behind"; exit 1; }
# A training to redo whose experiment file was edited is refused before any worker starts.
rm "$(cat two/setting-0/seed-1/run-folder.txt)/summary.json"
echo '<!-- edited -->' >> two/setting-0/seed-1/experiment.xml
status=0
"$coulomb" sweep "${online[@]}" --jobs 2 --out two > /dev/null 2> edited.err || status=$?
[ "$status" -eq 2 ] || { cat edited.err; echo "an edited experiment gave exit $status, not 2"; exit 1; }
grep -q 'seed-1/experiment.xml: changed since the sweep wrote it' edited.err || { cat edited.err; exit 1; }
if grep -q 'training .* seeds in' edited.err; then echo "workers started for an edited experiment"; exit 1; fi
echo "sweep OK"
