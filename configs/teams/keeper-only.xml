<?xml version="1.0"?>
<!-- Opponent ladder, bottom rung: only the goalkeeper plays. -->
<coulomb-team format="1" name="keeper-only" color="Cyan">
  <tree file="../trees/keeper-only.xml"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1.0" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="1" kick="1"/>
  <local name="KeepGoal">
    <move VirtualPoint="-12" Ball="-1" OwnGoalLine="0.2"/>
    <kick OppGoal="-6" Opponent="1"/>
  </local>
  <local name="Wait">
    <move Ball="-1"/>
    <kick/>
  </local>
</coulomb-team>
