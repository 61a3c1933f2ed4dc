<?xml version="1.0"?>
<coulomb-team format="1" name="baseline-error-correction-vs-baseline" color="Magenta">
  <tree file="../../../../../../../configs/trees/baseline.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="0.6764468107268972" kick="1"/>
  <strategy name="Defend" move="0.2174745768057753" kick="0.8"/>
  <strategy name="CounterAttack" move="0.4812895479793181" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>
  <local name="GotoBall">
    <move Ball="-25.296651889819817" Teammate="2.123278537109752" Opponent="0.5013192926553116" OwnGoalLine="6.396682076349629" OppGoalLine="0.15818476954851" LeftLine="0.0886958982875195" RightLine="0.06676515399547414" Obstacle="0.7406800719602102"/>
    <kick Opponent="1" OppGoal="-6"/>
  </local>
  <local name="LocalAttack">
    <move Teammate="0.4" Opponent="0.8" OppGoal="-20" LeftLine="0.3" RightLine="0.3"/>
    <kick Opponent="0.6" OppGoal="-6"/>
  </local>
  <local name="GotoGoal">
    <move Teammate="0.8374354461020119" Opponent="-0.12038528076129107" OppGoal="-50" LeftLine="3.2857102572628314" RightLine="3.061479370595951"/>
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
    <move Teammate="0.46306590111606566" Opponent="-0.21395724894240642" OppGoal="-50" OppGoalLine="1.0077120993665172" LeftLine="3.0472140928077636" RightLine="0.22319994194487552"/>
    <kick Opponent="1" OppGoal="-20"/>
  </local>
  <local name="Intercept">
    <move Ball="-7.771039566662634" Opponent="-0.6195317882200955" LeftLine="0.3106077233062374" RightLine="-0.24332462799145"/>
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
