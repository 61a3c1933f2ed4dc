<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-error-correction-vs-baseline" color="Magenta">
  <tree file="../../../configs/trees/baseline.xml"/>
  <bounds charge="-5e+01 5e+01" agent_charge="0.05 1e+01" risk="0 1e+01"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="2e+01"/>
  <psi kick_ratio="1" cone_half_angle="1e+01" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="0.7633434467235193" kick="1"/>
  <strategy name="Defend" move="0.16961030046420555" kick="0.8"/>
  <strategy name="CounterAttack" move="0.5634603152811245" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-29.49682898435535" Teammate="-0.027442658532593645" Opponent="-0.3259502879709849" OwnGoalLine="-0.120678069101115" OppGoalLine="-0.0018536889970989234" LeftLine="-0.6563461413142393" RightLine="0.3704317472376774" Obstacle="0.11968302540802805"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-2e+01" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.431182493250398" Opponent="-0.35530236606780785" OppGoal="-5e+01" LeftLine="0.5543027305940842" RightLine="1.4706884429303462"/>
    <kick Opponent="1" OppGoal="-2e+01"/>
  </local>
  <local name="Shoot">
    <move Opponent="0.8" OppGoal="-4e+01"/>
    <kick Opponent="1.5" OppGoal="-4e+01"/>
  </local>
  <local name="Pass">
    <move Opponent="1" OppGoal="-2"/>
    <kick Teammate="-8" Opponent="1.5"/>
  </local>
  <local name="Dribble">
    <move Teammate="0.22419926812917443" Opponent="-1.7403002890527008" OppGoal="-5e+01" LeftLine="0.7953651500771064" RightLine="-0.03751352370119654"/>
    <kick Opponent="1" OppGoal="-2e+01"/>
  </local>
  <local name="Intercept">
    <move Ball="-12.880814534260296" Opponent="0.1622866740281398" LeftLine="-0.6094033958498963" RightLine="0.7233648486767752"/>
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
