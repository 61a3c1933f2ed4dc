<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-error-correction-vs-baseline" color="Magenta">
  <tree file="../../../configs/trees/baseline.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="0.35616150553443815" kick="1"/>
  <strategy name="Defend" move="0.11439419980915688" kick="0.8"/>
  <strategy name="CounterAttack" move="0.9902872804669657" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-25.174851209381462" Teammate="0.9614389453325787" Opponent="-0.12038412390758157" OwnGoalLine="6.932023000623173" OppGoalLine="0.1838792158813935" LeftLine="0.11106124814581875" RightLine="-0.2510156505645766" Obstacle="0.4846209662765017"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-20" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.32024464624090254" Opponent="-0.054100752610778735" OppGoal="-50" LeftLine="1.2625113308374207" RightLine="1.975404632691633"/>
    <kick Opponent="1" OppGoal="-20"/>
  </local>
  <local name="Shoot">
    <move Opponent="0.8" OppGoal="-40"/>
    <kick Opponent="1.5" OppGoal="-40"/>
  </local>
  <local name="Pass">
    <move Opponent="1" OppGoal="-2"/>
    <kick Opponent="0.5" VirtualPoint="-20"/>
  </local>
  <local name="Dribble">
    <move Teammate="0.7372339316774553" Opponent="-0.021246861880907852" OppGoal="-50" OppGoalLine="-7.603647378890017" LeftLine="4.077164730518849" RightLine="0.8075071655081607"/>
    <kick Opponent="1" OppGoal="-20"/>
  </local>
  <local name="Intercept">
    <move Ball="-6.779650721416274" Opponent="-0.5433929678421978" LeftLine="0.6086182727014665" RightLine="0.5165996030112866"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="MarkOpponent">
    <move Ball="0.3" Teammate="1" VirtualPoint="-10"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="BlockShot">
    <move Teammate="0.5" Opponent="0.4" VirtualPoint="-10"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="Clear">
    <move Ball="-2" Opponent="0.5" OwnGoal="4"/>
    <kick Opponent="1" OppGoal="-20" LeftLine="-1" RightLine="-1"/>
  </local>
  <local name="KeepGoal">
    <move VirtualPoint="-12"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="Support">
    <move Ball="0.3" Teammate="1" Opponent="0.5" OppGoalLine="0.3" VirtualPoint="-10"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="Cover">
    <move Ball="0.3" Teammate="1" Opponent="0.3" OwnGoalLine="0.3" VirtualPoint="-10"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="ReturnHome">
    <move Ball="1" Teammate="1" Opponent="0.6" LeftLine="0.3" RightLine="0.3" VirtualPoint="-14"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="KeepDistance">
    <move Ball="2" Teammate="0.5" OwnGoalLine="0.3" OppGoalLine="0.3" LeftLine="0.3" RightLine="0.3" VirtualPoint="-10"/>
    <kick/>
  </local>
  <local name="TakeRestart">
    <move Ball="0.5" Teammate="0.5" VirtualPoint="-10"/>
    <kick/>
  </local>
  <local name="Wait">
    <move Ball="-1"/>
    <kick/>
  </local>
</coulomb-team>
