<?xml version="1.0"?>
<!-- The soccer MDP over ARPL states (thesis ch. 4): transitions and rewards counted in play,
     value iteration (eq. 4.1, 4.2), the policy written back into the tree as an XML subtree.
     method="q-learning" learns the same policy online instead.
     Five-minute matches (two halves of 2.5 min): a one-minute match is mostly the kick-off
     line-up and set-up time. short: about 3 minutes on one core here (20 matches, 100 minutes
     of play); long: 200 matches. -->
<coulomb-experiment format="1" name="soccer-mdp-vs-baseline">
    <learner name="soccer-mdp" method="value-iteration" period="0.5" gamma="0.95" epsilon="0.15" seed="22"/>
    <team file="../../../../../configs/teams/baseline.xml"/>
    <opponent file="../../../../../configs/teams/baseline.xml"/>
    <scene file="../../../../../configs/scenes/msl.xml"/>
    <tune parameters="charge.*"/>
    <matches minutes="5" seed="3100"/>
    <budget name="short" matches="20"/>
    <budget name="long" matches="200"/>
</coulomb-experiment>
