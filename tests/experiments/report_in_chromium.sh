#!/usr/bin/env bash
# coulomb report in a real headless browser: the page of a reference run loads with no console
# message or error, shows its learning curve (the image decoded), its evaluations and θ's
# changes; a run folder whose experiment is named with markup shows the name as text.
set -euo pipefail
coulomb=$1 reference=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$reference/cmaes-vs-baseline" "$work/run"
sed -i 's|"experiment": "[^"]*"|"experiment": "<img src=x onerror=\\"document.title='"'"'PWNED'"'"'\\">"|' "$work/run/summary.json"
printf '{}' > "$work/run/m1.jsonl"
"$coulomb" report "$work/run" --html "$work/report.html"
browser=$(command -v chromium || command -v chromium-browser)
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
  --disable-sync --no-first-run --user-data-dir="$work/profile" --enable-logging=stderr --v=0 --window-size=1280,800 \
  --virtual-time-budget=3000 --dump-dom "file://$work/report.html" > "$work/dom.html" 2> "$work/console.log"
if grep -E ':CONSOLE|Uncaught' "$work/console.log"; then echo "console output above"; exit 1; fi
grep -q 'data-errors=""' "$work/dom.html" || { grep -o 'data-errors="[^"]*"' "$work/dom.html"; echo "page errors above"; exit 1; }
grep -q '<title>PWNED' "$work/dom.html" && { echo "an experiment name ran as markup"; exit 1; }
grep -q '&lt;img src=x' "$work/dom.html" || { echo "the hostile experiment name is not shown as text"; exit 1; }
figures=$(grep -o 'data-figures="[^"]*"' "$work/dom.html") || { echo "the page did not count its figures"; exit 1; }
echo "$figures"
[ "$figures" = 'data-figures="1 of 1"' ] || { echo "the learning curve did not load"; exit 1; }
grep -q '<td class="num">+0.085</td>' "$work/dom.html" || { echo "the evaluation's mean is not in its table"; exit 1; }
grep -q 'charge.Dribble.kick.OppGoal' "$work/dom.html" || { echo "theta's changes are not shown"; exit 1; }
grep -q 'href="run/m1.jsonl"' "$work/dom.html" || { echo "the replay is not linked from the page's folder"; exit 1; }
# A hostile evaluation report (one 2 MB line) and a deeply nested summary: one error line or
# a page, never a crash.
head -c 2000000 /dev/zero | tr '\0' 'x' > "$work/run/evaluation-long.txt"
"$coulomb" report "$work/run" --html "$work/long.html" > /dev/null
grep -q 'evaluation-long.txt' "$work/long.html" || { echo "the long report is not listed"; exit 1; }
mkdir "$work/deep"
{ printf '{"a":'; for i in $(seq 1 100000); do printf '['; done; } > "$work/deep/summary.json"
if "$coulomb" report "$work/deep" --html "$work/deep.html" 2> "$work/deep.err"; then echo "a deep summary was taken"; exit 1; fi
grep -q 'nested deeper than 64 levels' "$work/deep.err" || { cat "$work/deep.err"; echo "no clear error for the deep summary"; exit 1; }
test ! -e "$work/deep.html" || { echo "a page was written for a refused summary"; exit 1; }
echo "report page OK"
