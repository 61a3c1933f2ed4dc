<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-actor-critic-vs-baseline" color="Magenta">
  <tree file="../../../../configs/trees/baseline.xml"/>
  <bounds charge="-5e+01 5e+01" agent_charge="0.05 1e+01" risk="0 1e+01"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="2e+01"/>
  <psi kick_ratio="2.68822925584852" cone_half_angle="11.384763393909047" cone_clearance="0.30533885257108273" kick_full="4.779783434564013" speed_saturation="0.2331541899146896" aim_tolerance="3.165815324007295"/>
  <strategy name="Attack" move="1.7493319692052411" kick="0.9894724764288506"/>
  <strategy name="Defend" move="1.2" kick="0.8"/>
  <strategy name="CounterAttack" move="1.3" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-8.943033272155786" Teammate="0.6" Opponent="0.6" OwnGoalLine="0.3" OppGoalLine="0.3" LeftLine="0.3" RightLine="0.3" Obstacle="0.6"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-2e+01" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.5" Opponent="0.8" OppGoal="-4e+01" LeftLine="0.4" RightLine="0.4"/>
    <kick Opponent="1" OppGoal="-2e+01"/>
  </local>
  <local name="Shoot">
    <move Opponent="0.8" OppGoal="-4e+01"/>
    <kick Opponent="1.5" OppGoal="0.8439109394146556"/>
  </local>
  <local name="Pass">
    <move Opponent="1" OppGoal="-2"/>
    <kick Teammate="-8" Opponent="1.5"/>
  </local>
  <local name="Dribble">
    <move Teammate="0.5447358525704367" Opponent="-3.2399198414637222" OppGoal="-8.291939955762096" LeftLine="-5.585248363751087" RightLine="3.9787789213158673"/>
    <kick Opponent="-1.8963489460722132" OppGoal="-34.94506307074367"/>
  </local>
  <local name="Intercept">
    <move Ball="-8" Opponent="0.3" LeftLine="0.3" RightLine="0.3"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="MarkOpponent">
    <move Teammate="1" Opponent="-2" OwnGoal="-1"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="BlockShot">
    <move Teammate="0.5" Opponent="0.4" VirtualPoint="-1e+01"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="KeepGoal">
    <move Ball="-1" OwnGoalLine="0.2" VirtualPoint="-12"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="Support">
    <move Ball="-1.5" Teammate="2" Opponent="1" OppGoal="-1e+01" LeftLine="0.4" RightLine="0.4"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="ReturnHome">
    <move Teammate="1" Opponent="0.6" LeftLine="0.3" RightLine="0.3" VirtualPoint="-8"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="KeepDistance">
    <move Ball="4" Teammate="0.5" VirtualPoint="-8"/>
    <kick/>
  </local>
  <local name="Wait">
    <move Ball="-1"/>
    <kick/>
  </local>
</coulomb-team>
