<?xml version="1.0"?>
<!-- The soccer MDP over ARPL states (thesis ch. 4): transitions and rewards counted in play,
     value iteration (eq. 4.1, 4.2), the policy written back into the tree as an XML subtree.
     method="q-learning" learns the same policy online instead.
     short: about 2 minutes on these machines (100 one-minute matches); long: 1000 matches. -->
<coulomb-experiment format="1" name="soccer-mdp-vs-baseline">
  <learner name="soccer-mdp" method="value-iteration" period="0.5" gamma="0.95" epsilon="0.15" seed="17"/>
  <team file="../teams/baseline.xml"/>
  <opponent file="../teams/baseline.xml"/>
  <scene file="../scenes/msl.xml"/>
  <tune parameters="charge.*"/>
  <matches minutes="1" seed="3000"/>
  <budget name="short" matches="100"/>
  <budget name="long" matches="1000"/>
</coulomb-experiment>
