<?xml version="1.0"?>
<!-- Opponent ladder, middle rung: five ball chasers. -->
<coulomb-team format="1" name="chaser" color="Cyan">
  <tree file="../trees/chaser.xml"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1.0" cone_half_angle="10" cone_clearance="1.0" kick_full="4" speed_saturation="1.0" aim_tolerance="8"/>
  <strategy name="Attack" move="1" kick="1"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-10" Teammate="0.2" Opponent="0.3"/>
    <kick OppGoal="-6"/>
  </local>
  <local name="Shoot">
    <move OppGoal="-4" Opponent="0.5"/>
    <kick OppGoal="-20" Opponent="1"/>
  </local>
  <local name="Wait">
    <move Ball="-1"/>
    <kick/>
  </local>
</coulomb-team>
