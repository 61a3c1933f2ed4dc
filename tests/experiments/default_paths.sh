#!/bin/sh
# Defaults are found from any folder: the build tree's binary finds its checkout; an installed
# binary finds <prefix>/share/coulomb first; $COULOMB_DATA comes before both.
# usage: default_paths.sh BUILD_DIR COULOMB_CLI CONFIGS_DIR
set -eu
build=$1; cli=$2; team=$3/teams/baseline.xml
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$cli" match --home "$team" --away "$team" --minutes 0.05 --quiet | grep -q "baseline 0 : 0 baseline"
echo "build tree: ok"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
# The LibTorch learners' module, where the installed binary looks first (torch_module.h; one
# found there that does not open stops it): the installed binary trains the actor-critic.
ls "$work"/prefix/lib*/coulomb/libcoulomb_torch.so >/dev/null || { echo "the LibTorch module is not installed"; exit 1; }
cat > "$work/tiny-ac.xml" <<XML
<coulomb-experiment format="1" name="tiny-ac">
  <learner name="actor-critic" hidden="0" seed="1"/>
  <team file="$3/teams/baseline.xml"/>
  <opponent file="$3/teams/keeper-only.xml"/>
  <scene file="$3/scenes/msl.xml"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <matches minutes="0.02" seed="1"/>
  <budget name="short" matches="1"/>
</coulomb-experiment>
XML
COULOMB_REGISTRY=off "$work/prefix/bin/coulomb" train "$work/tiny-ac.xml" --results "$work/ac" > ac.txt 2>&1 ||
  { cat ac.txt; exit 1; }
echo "installed LibTorch module: ok"
# A broken installed scene proves the installed binary reads the installed data first.
printf '<coulomb-scene format="1">\n<nonsense/>\n</coulomb-scene>\n' > "$work/prefix/share/coulomb/configs/scenes/msl.xml"
if "$work/prefix/bin/coulomb" match --home "$team" --away "$team" --minutes 0.05 --quiet 2>err.txt; then
  echo "the installed binary did not read the installed scene"; exit 1
fi
grep -q "coulomb: error: $work/prefix/share/coulomb/configs/scenes/msl.xml:" err.txt || { cat err.txt; exit 1; }
echo "installed: ok"
mkdir -p data/configs/scenes && cp "$work/prefix/share/coulomb/configs/scenes/msl.xml" data/configs/scenes/msl.xml
COULOMB_DATA="$work/data" "$cli" match --home "$team" --away "$team" --minutes 0.05 --quiet 2>err.txt && exit 1
grep -q "coulomb: error: $work/data/configs/scenes/msl.xml:" err.txt || { cat err.txt; exit 1; }
echo "COULOMB_DATA: ok"
