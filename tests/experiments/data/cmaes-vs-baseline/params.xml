<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-cmaes-vs-baseline" color="Magenta">
  <tree file="../../../../configs/trees/baseline.xml"/>
  <bounds charge="-5e+01 5e+01" agent_charge="0.05 1e+01" risk="0 1e+01"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="2e+01"/>
  <psi kick_ratio="0.1" cone_half_angle="8.716798796444417" cone_clearance="3.8468062254879865" kick_full="0.10000000000000009" speed_saturation="0.6337990294735225" aim_tolerance="40.45757744599692"/>
  <strategy name="Attack" move="2.314606429082593" kick="4.6183318933037985"/>
  <strategy name="Defend" move="1.2" kick="0.8"/>
  <strategy name="CounterAttack" move="4.091794333654887" kick="3.8399446671923236"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-39.05220603303169" Teammate="0.6" Opponent="0.6" OwnGoalLine="0.3" OppGoalLine="0.3" LeftLine="0.3" RightLine="0.3" Obstacle="0.6"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-2e+01" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.5" Opponent="0.8" OppGoal="-10.917251668469696" LeftLine="0.4" RightLine="0.4"/>
    <kick Opponent="1" OppGoal="-2e+01"/>
  </local>
  <local name="Shoot">
    <move Opponent="0.8" OppGoal="-4e+01"/>
    <kick Opponent="1.5" OppGoal="-5e+01"/>
  </local>
  <local name="Pass">
    <move Opponent="1" OppGoal="-2"/>
    <kick Teammate="-8" Opponent="1.5"/>
  </local>
  <local name="Dribble">
    <move Teammate="-7.499774477441017" Opponent="-21.650452743169662" OppGoal="5e+01" LeftLine="-8.109728330328226" RightLine="-5e+01"/>
    <kick Opponent="-26.954465068334585" OppGoal="-31.689499598659584"/>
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
