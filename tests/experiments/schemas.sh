#!/bin/sh
# Validates every shipped XML file against the XML Schema of its format (configs/schemas/),
# then checks that the schemas reject broken files (mutants of shipped ones).
#
#   schemas.sh CONFIGS_DIR RESULTS_REFERENCE_DIR
#
# Every .xml file under the two folders is matched to a schema by its root element; a file
# that does not validate, or whose root has no schema, fails the test (exit 1). The schemas
# are read from CONFIGS_DIR/schemas (or $COULOMB_SCHEMAS). Needs xmllint (libxml2).
set -eu

if [ "$#" -ne 2 ]; then
  echo "usage: $0 CONFIGS_DIR RESULTS_REFERENCE_DIR" >&2
  exit 2
fi
configs=$1
results=$2
schemas=${COULOMB_SCHEMAS:-$configs/schemas}

for d in "$configs" "$results" "$schemas"; do
  if [ ! -d "$d" ]; then
    echo "schemas.sh: no such folder: $d" >&2
    exit 2
  fi
done
if ! command -v xmllint >/dev/null 2>&1; then
  echo "schemas.sh: xmllint (libxml2) is not installed" >&2
  exit 2
fi

# Root element -> schema file.
schema_for() {
  case "$1" in
    coulomb-team) echo team.xsd ;;
    coulomb-tree) echo tree.xsd ;;
    coulomb-snapshot) echo snapshot.xsd ;;
    coulomb-scene) echo scene.xsd ;;
    coulomb-experiment) echo experiment.xsd ;;
    coulomb-mdp) echo mdp.xsd ;;
    coulomb-policy) echo policy.xsd ;;
    coulomb-robot) echo robot.xsd ;;
    coulomb-coach) echo coach.xsd ;;
    *) echo "" ;;
  esac
}

root_of() {
  xmllint --xpath 'name(/*)' "$1" 2>/dev/null || true
}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/coulomb-schemas.XXXXXX")
trap 'rm -rf "$tmp"' EXIT HUP INT TERM

# ---- 1. every shipped file validates --------------------------------------------------------

find "$configs" "$results" -type f -name '*.xml' | LC_ALL=C sort >"$tmp/files"
checked=0
failed=0
while IFS= read -r f; do
  checked=$((checked + 1))
  root=$(root_of "$f")
  if [ -z "$root" ]; then
    echo "FAIL  $f: not well-formed XML (no root element)"
    failed=$((failed + 1))
    continue
  fi
  xsd=$(schema_for "$root")
  if [ -z "$xsd" ]; then
    echo "FAIL  $f: no schema for root <$root>"
    failed=$((failed + 1))
    continue
  fi
  if out=$(xmllint --noout --schema "$schemas/$xsd" "$f" 2>&1); then
    echo "ok    $xsd  $f"
  else
    echo "FAIL  $xsd  $f"
    printf '%s\n' "$out" | sed 's/^/        /'
    failed=$((failed + 1))
  fi
done <"$tmp/files"

if [ "$checked" -eq 0 ]; then
  echo "schemas.sh: no .xml files under $configs and $results" >&2
  exit 1
fi
echo "schemas.sh: $((checked - failed)) of $checked files valid"
if [ "$failed" -ne 0 ]; then
  echo "schemas.sh: $failed file(s) failed" >&2
  exit 1
fi

# ---- 2. the schemas reject broken files, and accept what the parsers accept ----------------

mutants=0
bad=0

# reject NAME SOURCE SED_SCRIPT: the source with the edit applied must not validate.
reject() {
  name=$1
  source=$2
  script=$3
  if [ ! -f "$source" ]; then
    echo "FAIL  mutant $name: no source file $source"
    bad=$((bad + 1))
    return 0
  fi
  m="$tmp/$name.xml"
  sed "$script" "$source" >"$m"
  mutants=$((mutants + 1))
  if cmp -s "$source" "$m"; then
    echo "FAIL  mutant $name: the edit changed nothing in $source"
    bad=$((bad + 1))
    return 0
  fi
  xsd=$(schema_for "$(root_of "$m")")
  if [ -z "$xsd" ]; then
    echo "ok    mutant $name rejected (no schema for its root)"
    return 0
  fi
  if out=$(xmllint --noout --schema "$schemas/$xsd" "$m" 2>&1); then
    echo "FAIL  mutant $name ($source) validates against $xsd but must not"
    bad=$((bad + 1))
  else
    why=$(printf '%s\n' "$out" | sed -n '/validity error/{s/.*validity error : //;p;q;}')
    echo "ok    mutant $name rejected: ${why:-$(printf '%s\n' "$out" | head -n1)}"
  fi
}

# accept NAME SOURCE [SED_SCRIPT]: an edit the parser accepts (another order, a left-out
# optional element, another spelling of a number) must validate too: the schemas must not be
# stricter than the parsers where XSD 1.0 can follow them.
accept() {
  name=$1
  source=$2
  script=${3:-}
  out=""
  mutants=$((mutants + 1))
  m="$tmp/$name.xml"
  sed "$script" "$source" >"$m"
  if [ -n "$script" ] && cmp -s "$source" "$m"; then
    echo "FAIL  variant $name: the edit changed nothing in $source"
    bad=$((bad + 1))
    return 0
  fi
  xsd=$(schema_for "$(root_of "$m")")
  if [ -n "$xsd" ] && out=$(xmllint --noout --schema "$schemas/$xsd" "$m" 2>&1); then
    echo "ok    variant $name validates"
  else
    echo "FAIL  variant $name ($source) does not validate but must"
    printf '%s\n' "${out:-no schema}" | sed 's/^/        /'
    bad=$((bad + 1))
  fi
}

team="$configs/teams/baseline.xml"
reject team-unknown-root-attribute "$team" 's/<coulomb-team /<coulomb-team colour="Cyan" /'
reject team-no-format "$team" 's/<coulomb-team format="1" /<coulomb-team /'
reject team-format-2 "$team" 's/<coulomb-team format="1" /<coulomb-team format="2" /'
reject team-unknown-color "$team" 's/color="Magenta"/color="Red"/'
reject team-unknown-element "$team" 's|<agent charge="1"/>|<agent charge="1"/><coach charge="1"/>|'
reject team-no-psi "$team" '/<psi /d'
reject team-agent-twice "$team" 's|<agent charge="1"/>|<agent charge="1"/><agent charge="2"/>|'
reject team-bounds-twice "$team" 's|<bounds |<bounds risk="0 5"/><bounds |'
reject team-no-strategy "$team" '/<strategy /d'
reject team-strategy-twice "$team" 's|<strategy name="Defend" |<strategy name="Attack" |'
reject team-unknown-object-kind "$team" 's/Ball="-8"/Baal="-8"/'
reject team-unknown-vector-type "$team" 's|<kick/>|<shoot/>|'
reject team-move-twice "$team" 's|<move Ball="-1"/>|<move Ball="-1"/><move Ball="-2"/>|'
reject team-psi-missing-attribute "$team" 's/ aim_tolerance="6"//'
reject team-psi-out-of-range "$team" 's/kick_ratio="1.0"/kick_ratio="20"/'
reject team-arpl-out-of-range "$team" 's/farthest="20"/farthest="100"/'
reject team-nan "$team" 's/<agent charge="1"/<agent charge="NaN"/'
reject team-hex-number "$team" 's/<agent charge="1"/<agent charge="0x1"/'
reject team-blank-number "$team" 's/<agent charge="1"/<agent charge=""/'
reject team-bounds-one-number "$team" 's/risk="0 10"/risk="10"/'
reject team-bad-boolean "$team" 's/farthest="20"/farthest="20" learnable="yes"/'
accept team-tree-last "$team" '/<tree file=/{h;d;}; /<\/coulomb-team>/{x;G;}'
accept team-strategy-last "$team" '/<strategy name="Attack"/{h;d;}; /<\/coulomb-team>/{x;G;}'
accept team-no-bounds "$team" '/<bounds /d'
accept team-kick-before-move "$team" '/<move Ball="-1"\/>/{h;d;}; /<kick\/>/{G;}'
accept team-no-vectors "$team" '/<move Ball="-1"\/>/d; /<kick\/>/d'
accept team-number-spellings "$team" 's/Ball="-8"/Ball="-8e0"/; s/kick_ratio="1.0"/kick_ratio="+1."/; s/farthest="20"/farthest="20" learnable="on"/'

tree="$configs/trees/chaser.xml"
reject tree-unknown-element "$tree" 's|<strategic>|<strategic><otherwise/>|'
reject tree-unknown-root-attribute "$tree" 's/<coulomb-tree /<coulomb-tree team="chaser" /'
reject tree-no-strategic "$tree" '/<strategic>/,/<\/strategic>/d'
reject tree-strategic-twice "$tree" 's|<strategy name="Attack">|<strategic><strategy name="Attack"/></strategic><strategy name="Attack">|'
reject tree-unknown-atomic "$tree" 's/<atomic name="Kick"\/>/<atomic name="Shoot"\/>/'
reject tree-block-without-leaf "$tree" '/<atomic name="Rotate"\/>/d'
reject tree-unreachable-leaf "$tree" 's|<local name="Wait"/>|<local name="Wait"/><local name="GotoBall"/>|'
reject tree-wrong-leaf-kind "$tree" 's|<local name="GotoBall"/>|<atomic name="Move"/>|'
reject tree-wrong-leaf-in-if "$tree" 's|<if test="owner == Me"><local name="Shoot"/></if>|<if test="owner == Me"><strategy name="Attack"/></if>|'
reject tree-empty-if "$tree" 's|<if test="play == Halted"><atomic name="Stop"/></if>|<if test="play == Halted"></if>|'
reject tree-if-without-test "$tree" 's/<if test="owner == Me">/<if>/'
reject tree-if-unknown-attribute "$tree" 's/<if test="owner == Me">/<if test="owner == Me" else="Shoot">/'
reject tree-strategy-block-twice "$tree" 's|<local name="GotoBall"><atomic|<strategy name="Stopped"><local name="Wait"/></strategy><local name="GotoBall"><atomic|'
reject tree-unknown-from "$tree" 's|<strategy name="Attack"/>|<strategy from="referee"/>|'
btree="$configs/trees/baseline.xml"
reject tree-anchor-path "$btree" 's/anchor="own_goal" toward="ball.ahead"/anchor="own_goal.path" toward="ball.ahead"/'
reject tree-unknown-object "$btree" 's/anchor="own_goal" toward="ball.ahead"/anchor="own_goal" toward="goal"/'
reject tree-offset-out-of-range "$btree" 's/toward="ball.ahead" offset="0.05"/toward="ball.ahead" offset="41"/'
reject tree-guard-out-of-range "$btree" 's/guard="0.75"/guard="5"/'
accept tree-strategic-last "$tree" '/<strategic>/,/<\/strategic>/{H;d;}; /<\/coulomb-tree>/{x;G;}'
accept tree-if-without-leaf "$tree" 's|<if test="owner == Me"><local name="Shoot"/></if>|<if test="owner == Me"><if test="ball.known"><local name="Shoot"/></if></if>|'
accept tree-virtual-point-path "$btree" 's/anchor="opponent" toward="own_goal" offset="1.0"/anchor="own_goal.ahead" toward="ball.path" offset="-1.0" lateral="0" ball_clearance="3.6"/'

snap="$configs/snapshots/ball-held-shot.xml"
reject snapshot-unknown-element "$snap" 's|<vision>|<camera/><vision>|'
reject snapshot-game-twice "$snap" 's|<game |<game referee="" strategy="Attack"/><game |'
reject snapshot-no-vision "$snap" '/<vision>/,/<\/vision>/d'
reject snapshot-no-agent "$snap" '/<agent /d'
reject snapshot-unknown-referee "$snap" 's/referee="FirstHalf Start"/referee="FirstHalf Kickoff"/'
reject snapshot-five-commands "$snap" 's/referee="FirstHalf Start"/referee="FirstHalf Stop Ready Start Stop"/'
reject snapshot-agent-number "$snap" 's/number="2"/number="10"/'
reject snapshot-unknown-kicker "$snap" 's/kicker="Ready"/kicker="Armed"/'
reject snapshot-two-wheels "$snap" 's/kicker="Ready"/kicker="Ready" wheels="0.1 0.2"/'
reject snapshot-unknown-vision-id "$snap" 's/<object id="Ball"/<object id="Goal"/'
reject snapshot-distance-out-of-range "$snap" 's/distance="0.25"/distance="30"/'
reject snapshot-object-attribute "$snap" 's/<object id="Ball"/<object id="Ball" height="0"/'
accept snapshot-agent-last "$snap" '/<agent /{h;d;}; /<\/coulomb-snapshot>/{x;G;}'
accept snapshot-optional-parts "$snap" '/<description>/d; /<robot /d; s|<vision>|<coach owner="Me" bravity_move="0.5" virtual_distance="3" virtual_angle="-20"/><vision>|'
accept snapshot-ids-by-number "$snap" 's/<object id="Ball"/<object id="100"/; s/referee="FirstHalf Start"/referee=""/; s/kicker="Ready"/kicker="Pending" wheels="0.1 -0.2 1e-3"/'

scene="$configs/scenes/msl.xml"
reject scene-unknown-element "$scene" 's|<odometry |<wind speed="1"/><odometry |'
reject scene-unknown-attribute "$scene" 's/<ball /<ball colour="white" /'
reject scene-out-of-range "$scene" 's/length="18"/length="100"/'
reject scene-fractional-control-steps "$scene" 's/control_steps="16"/control_steps="16.5"/'
reject scene-bad-boolean "$scene" 's/occlusion="true"/occlusion="yes"/'
reject scene-no-name "$scene" 's/ name="msl"//'
accept scene-defaults "$scene" '/<field /,/goal_area_width/d; /<robot /,/handler_steal_distance/d'
reject scene-element-twice "$scene" 's|<odometry |<ball mass="0.45"/><odometry |'
accept scene-control-steps-spelling "$scene" 's/control_steps="16"/control_steps="16.0"/'

exp="$configs/experiments/cmaes-vs-baseline.xml"
reject experiment-no-learner-name "$exp" 's/<learner name="cmaes" /<learner /'
reject experiment-unknown-learner "$exp" 's/<learner name="cmaes" /<learner name="cma-es" /'
reject experiment-unknown-option "$exp" 's/<learner name="cmaes" /<learner name="cmaes" temperature="1" /'
reject experiment-option-out-of-range "$exp" 's/population="8"/population="4"/'
reject experiment-no-learner "$exp" '/<learner /d'
reject experiment-learner-twice "$exp" 's|<team |<learner name="cmaes"/><team |'
reject experiment-budget-before-learner "$exp" 's|<learner |<budget name="early" generations="1"/><learner |'
reject experiment-no-budget "$exp" '/<budget /d'
reject experiment-budget-twice "$exp" 's/name="reference"/name="short"/'
reject experiment-no-team "$exp" '/<team /d'
reject experiment-no-matches "$exp" '/<matches /d'
reject experiment-minutes-zero "$exp" 's/minutes="5"/minutes="0"/'
reject experiment-minutes-too-long "$exp" 's/minutes="5"/minutes="601"/'
reject experiment-odd-per-evaluation "$exp" 's/per_evaluation="2"/per_evaluation="5"/'
reject experiment-starts-unknown-reward "$exp" 's/reward="primary"/reward="xg"/'
reject experiment-starts-no-horizon "$exp" 's/ horizon="15"//'
reject experiment-starts-count-zero "$exp" 's/count="12"/count="0"/'
reject experiment-negative-seed "$exp" 's/seed="11"/seed="-1"/'
reject experiment-bad-name "$exp" 's/name="cmaes-vs-baseline"/name=".hidden"/'
reject experiment-unknown-element "$exp" 's|<scene |<referee file="x"/><scene |'
reject experiment-unknown-method "$configs/experiments/soccer-mdp-vs-baseline.xml" 's/method="value-iteration"/method="policy-iteration"/'
accept experiment-learner-late "$exp" '/<learner /{h;d;}; /<matches /{G;}'
accept experiment-settings-after-budgets "$exp" '/<team /{h;d;}; /<\/coulomb-experiment>/{x;G;}'
accept experiment-defaults "$exp" 's/<learner name="cmaes" population="8" sigma="0.5" fresh_seeds="1" reevaluate="4" seed="11"\/>/<learner name="cmaes"\/>/'

mdp="$configs/mdps/corridor.xml"
reject mdp-unknown-state "$mdp" 's/to="goal"/to="finish"/'
reject mdp-unknown-action "$mdp" 's/from="s0" action="stay"/from="s0" action="wait"/'
reject mdp-state-twice "$mdp" 's|<state name="s0"/>|<state name="s0"/><state name="s0"/>|'
reject mdp-no-action "$mdp" '/<action /d'
reject mdp-gamma-one "$mdp" 's/gamma="0.9"/gamma="1"/'
reject mdp-probability-above-one "$mdp" 's/probability="0.8"/probability="1.2"/'
reject mdp-unknown-element "$mdp" 's|<action name="stay"/>|<action name="stay"/><reward state="goal" value="10"/>|'
accept mdp-states-last "$mdp" '/<state /{H;d;}; /<\/coulomb-mdp>/{x;G;}'
accept mdp-defaults "$mdp" 's/ gamma="0.9"//; s/ reward="-1"//'

# No policy file ships: a hand-written one must validate, and its mutants must not.
cat >"$tmp/policy-sample.xml" <<'EOF'
<?xml version="1.0"?>
<coulomb-policy format="1">
  <choose state="s0" action="forward" probability="0.5"/>
  <choose state="s0" action="stay" probability="0.5"/>
  <choose state="s1" action="forward"/>
</coulomb-policy>
EOF
accept policy "$tmp/policy-sample.xml"
accept policy-empty "$tmp/policy-sample.xml" '/<choose /d'
reject policy-unknown-root-attribute "$tmp/policy-sample.xml" 's/<coulomb-policy format="1">/<coulomb-policy format="1" name="p">/'
reject policy-unknown-element "$tmp/policy-sample.xml" 's|<choose state="s1" action="forward"/>|<pick state="s1" action="forward"/>|'
reject policy-no-action "$tmp/policy-sample.xml" 's|<choose state="s1" action="forward"/>|<choose state="s1"/>|'
reject policy-probability-above-one "$tmp/policy-sample.xml" 's/probability="0.5"/probability="2"/'

# A root with no schema fails the check above.
mutants=$((mutants + 1))
if [ -n "$(schema_for coulomb-replay)" ]; then
  echo "FAIL  an unknown root <coulomb-replay> maps to a schema"
  bad=$((bad + 1))
else
  echo "ok    unknown root <coulomb-replay> has no schema"
fi

echo "schemas.sh: $((mutants - bad)) of $mutants mutant and variant checks passed"
if [ "$bad" -ne 0 ]; then
  echo "schemas.sh: $bad mutant/variant check(s) failed" >&2
  exit 1
fi
echo "schemas.sh: $checked files valid, $mutants mutant and variant checks passed"
