<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-actor-critic-vs-baseline" color="Magenta">
  <tree file="../../../../../../../configs/trees/baseline.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1.2980884092873273" cone_half_angle="12.885545160984009" cone_clearance="1.7856596411503771" kick_full="4.4334332737565125" speed_saturation="3.9175835694840146" aim_tolerance="1.721698095391667"/>
  <strategy name="Attack" move="1.017916026008978" kick="0.6858449031794269"/>
  <strategy name="Defend" move="1.2" kick="0.8"/>
  <strategy name="CounterAttack" move="1.3" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-6.897282984629403" Teammate="0.6" Opponent="0.6" OwnGoalLine="0.3" OppGoalLine="0.3" LeftLine="0.3" RightLine="0.3" Obstacle="0.6"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-20" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.5" Opponent="0.8" OppGoal="-40" LeftLine="0.4" RightLine="0.4"/>
    <kick Opponent="1" OppGoal="-20"/>
  </local>
  <local name="Shoot">
    <move Opponent="0.8" OppGoal="-40"/>
    <kick Opponent="1.5" OppGoal="-40.473646040564766"/>
  </local>
  <local name="Pass">
    <move Opponent="1" OppGoal="-2"/>
    <kick Opponent="0.5" VirtualPoint="-20"/>
  </local>
  <local name="Dribble">
    <move Teammate="2.419394101088706" Opponent="1.669459890873828" OppGoal="-39.397473711675694" OppGoalLine="2.727894143042105" LeftLine="1.764196788368463" RightLine="-3.7358306431287622"/>
    <kick Opponent="3.234962194040892" OppGoal="-30.25871969389909"/>
  </local>
  <local name="Intercept">
    <move Ball="-8" Opponent="0.3" LeftLine="0.3" RightLine="0.3"/>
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
  <tree-param name="attack.support_depth" value="4" min="2" max="8"/>
  <tree-param name="attack.support_width" value="2.5" min="0.5" max="4.5"/>
  <tree-param name="attack.cover_depth" value="5" min="2" max="9"/>
  <tree-param name="attack.cover_width" value="1.5" min="0" max="4"/>
  <tree-param name="defend.block_distance" value="1.2" min="0.6" max="3"/>
  <tree-param name="defend.mark_distance" value="1" min="0.5" max="3"/>
  <tree-param name="defend.cover_depth" value="7" min="3" max="10"/>
  <tree-param name="defend.cover_width" value="2.5" min="0.5" max="4.5"/>
  <tree-param name="defend.deep_cover_depth" value="3.5" min="1.5" max="6"/>
  <tree-param name="defend.deep_cover_width" value="1.2" min="0" max="3"/>
  <tree-param name="counter.support_depth" value="5" min="2" max="9"/>
  <tree-param name="counter.support_width" value="3" min="0.5" max="4.5"/>
  <tree-param name="counter.cover_depth" value="5" min="2" max="9"/>
  <tree-param name="counter.cover_width" value="1.5" min="0" max="4"/>
</coulomb-team>
