<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-error-correction-vs-baseline" color="Magenta">
  <tree file="../../../../../../../configs/trees/baseline.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="0.4550669125215463" kick="1"/>
  <strategy name="Defend" move="0.1654003097438641" kick="0.8"/>
  <strategy name="CounterAttack" move="0.7763718600259238" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-21.735620833696885" Teammate="1.819295589353608" Opponent="0.5260928306573509" OwnGoalLine="3.5822699016897137" OppGoalLine="-0.7083450844384198" LeftLine="0.030893778511695946" RightLine="0.35494812929513475" Obstacle="0.6280258583984407"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-20" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.22132092133545428" Opponent="0.14892296498468216" OppGoal="-50" LeftLine="2.5766878883920112" RightLine="2.385945327959315"/>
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
    <move Teammate="0.34104384037500085" Opponent="-0.2488924941599553" OppGoal="-50" OppGoalLine="0.3115972777305938" LeftLine="0.4888710644367349" RightLine="1.0489518171824679"/>
    <kick Opponent="1" OppGoal="-20"/>
  </local>
  <local name="Intercept">
    <move Ball="-7.501318844089052" Opponent="-0.3816250789883176" LeftLine="0.6359887368621672" RightLine="0.0756175413859172"/>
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
