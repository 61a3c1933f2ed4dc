<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-error-correction-vs-baseline" color="Magenta">
  <tree file="../../../../../../../configs/trees/baseline.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="0.5608669811956157" kick="1"/>
  <strategy name="Defend" move="0.17004865995317964" kick="0.8"/>
  <strategy name="CounterAttack" move="0.38426799795272426" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-22.24689544720424" Teammate="1.2984074569615294" Opponent="0.011822866610514127" OwnGoalLine="6.967943081530271" OppGoalLine="0.005680766775749135" LeftLine="0.2199204736807881" RightLine="-0.1682651035438077" Obstacle="1.0619966100558245"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-20" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="-0.07922765196145554" Opponent="-0.9432775557610928" OppGoal="-50" LeftLine="2.213060402103343" RightLine="2.456021369857923"/>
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
    <move Teammate="1.0876961402282745" Opponent="0.22748944533127524" OppGoal="-50" OppGoalLine="-14.302168781200823" LeftLine="0.6794412525304386" RightLine="1.2198792144690362"/>
    <kick Opponent="1" OppGoal="-20"/>
  </local>
  <local name="Intercept">
    <move Ball="-6.41991874974352" Opponent="-0.48664700107379794" LeftLine="0.19801549616121583" RightLine="-0.3015205223465092"/>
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
