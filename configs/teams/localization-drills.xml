<?xml version="1.0"?>
<!-- The robot of the localization drills (thesis §3.2, fig. 3.3; configs/trees/localization-drills.xml).
     Its charges are the baseline team's for the same local decisions. `coulomb thesis fig3.3`
     swaps its world model (<world-model localization="...">) and sets the go-to-position target
     through the two tree parameters; nothing else differs between the methods. -->
<coulomb-team format="1" name="localization-drills" color="Magenta">
  <tree file="../trees/localization-drills.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1.0" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <tree-param name="drill.depth" value="9" min="0.5" max="17.5"/>
  <tree-param name="drill.width" value="0" min="-5.5" max="5.5"/>
  <strategy name="FollowBall" move="1" kick="0"/>
  <strategy name="DribbleToGoal" move="1" kick="0"/>
  <strategy name="GoToPosition" move="1" kick="0"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-8" LeftLine="0.3" RightLine="0.3" OwnGoalLine="0.3" OppGoalLine="0.3"/>
    <kick/>
  </local>
  <local name="Search">
    <move/>
    <kick/>
  </local>
  <local name="Dribble">
    <move OppGoal="-40" LeftLine="0.4" RightLine="0.4" OppGoalLine="0.5"/>
    <kick/>
  </local>
  <local name="GoToPosition">
    <move VirtualPoint="-14" LeftLine="0.3" RightLine="0.3"/>
    <kick/>
  </local>
  <local name="Wait">
    <move/>
    <kick/>
  </local>
</coulomb-team>
