<?xml version="1.0"?>
<!-- A slippery corridor s0 - s1 - s2 - goal: "forward" moves on with probability 0.8 and
     slips back with 0.2; "stay" is safe. Reaching the goal pays 10, every other step costs 1.
     A test case for value iteration, policy evaluation and Q-learning. -->
<coulomb-mdp format="1" name="corridor" gamma="0.9">
  <state name="s0"/>
  <state name="s1"/>
  <state name="s2"/>
  <state name="goal" terminal="true"/>
  <action name="forward"/>
  <action name="stay"/>
  <transition from="s0" action="forward" to="s1" probability="0.8" reward="-1"/>
  <transition from="s0" action="forward" to="s0" probability="0.2" reward="-1"/>
  <transition from="s0" action="stay" to="s0" probability="1" reward="-1"/>
  <transition from="s1" action="forward" to="s2" probability="0.8" reward="-1"/>
  <transition from="s1" action="forward" to="s0" probability="0.2" reward="-1"/>
  <transition from="s1" action="stay" to="s1" probability="1" reward="-1"/>
  <transition from="s2" action="forward" to="goal" probability="0.8" reward="10"/>
  <transition from="s2" action="forward" to="s1" probability="0.2" reward="-1"/>
  <transition from="s2" action="stay" to="s2" probability="1" reward="-1"/>
</coulomb-mdp>
