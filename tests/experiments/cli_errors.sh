#!/bin/sh
# Every bad command line gets exit 2 and one line "coulomb: error: ...".
coulomb=$1; t=$2/teams
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
n=0
check() {
  n=$((n + 1))
  "$coulomb" "$@" >"$dir/out" 2>"$dir/err"; code=$?
  lines=$(wc -l <"$dir/err")
  if [ "$code" != 2 ] || [ "$lines" != 1 ] || ! grep -q '^coulomb: error: ' "$dir/err"; then
    echo "BAD: coulomb $* -> exit $code, $lines lines: $(head -c 200 "$dir/err")"
  fi
}
check match --home "$t/baseline.xml" --away "$t/chaser.xml" --minutes nan
check match --home "$t/baseline.xml" --away "$t/chaser.xml" --seed -1
check match --home "$t/baseline.xml" --away "$t/chaser.xml" --seed 18446744073709551616
check match --home "$t/baseline.xml" --no-such-option
check match --away "$t/chaser.xml"
check no-such-command
check evaluate --candidate "$t/baseline.xml" --baseline "$t/chaser.xml" --minutes -1
mkdir "$dir/bundle"
check export "$t/baseline.xml" --out "$dir/bundle"   # exists: never written into
check export "$dir/no-such-run" --out "$dir/new"
check check "$dir/bundle"                             # a folder without a manifest
echo "all $n bad calls: exit 2, one line"
