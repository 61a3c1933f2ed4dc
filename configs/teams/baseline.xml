<?xml version="1.0"?>
<!-- The shipped baseline team: θ (charges, risk coefficients, ψ, ARPL bounds) and its tree.
     Charges follow Coulomb: q0*q < 0 pulls the agent toward an object, > 0 pushes it away.
     An object kind not listed under a vector type has charge 0 there. -->
<coulomb-team format="1" name="baseline" color="Magenta">
  <tree file="../trees/baseline.xml"/>
  <bounds charge="-50 50" agent_charge="0.05 10" risk="0 10"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1.0" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>

  <!-- Positional play in open play, θ entries tree.<name> (the tree's leaves name them with
       offset_param / lateral_param; a width applies with each leaf's sign): supporters ahead
       of the ball, covering players in front of the own goal, the marker and shot blocker.
       The bounds are the search space a learner may tune them in. -->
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

  <strategy name="Attack" move="1" kick="1"/>
  <strategy name="Defend" move="1.2" kick="0.8"/>
  <strategy name="CounterAttack" move="1.3" kick="1.2"/>
  <strategy name="OwnSetPiece" move="1" kick="1"/>
  <strategy name="TheirSetPiece" move="1" kick="0.5"/>
  <strategy name="Stopped" move="1" kick="0"/>

  <local name="GotoBall">
    <move Ball="-8" Teammate="0.6" Opponent="0.6" Obstacle="0.6" LeftLine="0.3" RightLine="0.3" OwnGoalLine="0.3" OppGoalLine="0.3"/>
    <kick OppGoal="-6" Opponent="1"/>
  </local>
  <local name="LocalAttack">
    <move OppGoal="-20" Teammate="0.4" Opponent="0.8" LeftLine="0.3" RightLine="0.3"/>
    <kick OppGoal="-6" Opponent="0.6"/>
  </local>
  <local name="GotoGoal">
    <move OppGoal="-40" Teammate="0.5" Opponent="0.8" LeftLine="0.4" RightLine="0.4"/>
    <kick OppGoal="-20" Opponent="1"/>
  </local>
  <local name="Shoot">
    <move OppGoal="-40" Opponent="0.8"/>
    <kick OppGoal="-40" Opponent="1.5"/>
  </local>
  <local name="Pass">
    <move OppGoal="-2" Opponent="1"/>
    <kick VirtualPoint="-20" Opponent="0.5"/>
  </local>
  <local name="Dribble">
    <move OppGoal="-40" Teammate="0.4" Opponent="1.5" LeftLine="0.4" RightLine="0.4" OppGoalLine="0.5"/>
    <kick OppGoal="-20" Opponent="1"/>
  </local>
  <local name="Intercept">
    <move Ball="-8" Opponent="0.3" LeftLine="0.3" RightLine="0.3"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="MarkOpponent">
    <move VirtualPoint="-10" Teammate="1" Ball="0.3"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="BlockShot">
    <move VirtualPoint="-10" Teammate="0.5" Opponent="0.4"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="Clear">
    <move OwnGoal="4" Ball="-2" Opponent="0.5"/>
    <kick OppGoal="-20" LeftLine="-1" RightLine="-1" Opponent="1"/>
  </local>
  <local name="KeepGoal">
    <move VirtualPoint="-12"/>
    <kick OppGoal="-6" Opponent="1"/>
  </local>
  <local name="Support">
    <move VirtualPoint="-10" Teammate="1" Opponent="0.5" Ball="0.3" OppGoalLine="0.3"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="Cover">
    <move VirtualPoint="-10" Teammate="1" Opponent="0.3" Ball="0.3" OwnGoalLine="0.3"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="ReturnHome">
    <move VirtualPoint="-14" Teammate="1" Opponent="0.6" Ball="1" LeftLine="0.3" RightLine="0.3"/>
    <kick OppGoal="-4"/>
  </local>
  <local name="KeepDistance">
    <move VirtualPoint="-10" Ball="2" Teammate="0.5" LeftLine="0.3" RightLine="0.3" OwnGoalLine="0.3" OppGoalLine="0.3"/>
    <kick/>
  </local>
  <local name="TakeRestart">
    <move VirtualPoint="-10" Ball="0.5" Teammate="0.5"/>
    <kick/>
  </local>
  <local name="Wait">
    <move Ball="-1"/>
    <kick/>
  </local>
</coulomb-team>
