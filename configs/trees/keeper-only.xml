<?xml version="1.0"?>
<!-- The weakest rung of the ladder: the goalkeeper keeps goal, the field players stand and
     turn to face the ball. -->
<coulomb-tree format="1" name="keeper-only">
  <strategic>
    <strategy name="Attack"/>
  </strategic>
  <strategy name="Attack">
    <if test="role == Goalie and play == Running"><local name="KeepGoal" anchor="own_goal" toward="ball" offset="0.8"/></if>
    <local name="Wait"/>
  </strategy>
  <local name="KeepGoal">
    <if test="owner == Me"><atomic name="Kick"/></if>
    <atomic name="Move"/>
  </local>
  <local name="Wait">
    <if test="play == Halted"><atomic name="Stop"/></if>
    <atomic name="Rotate"/>
  </local>
</coulomb-tree>
