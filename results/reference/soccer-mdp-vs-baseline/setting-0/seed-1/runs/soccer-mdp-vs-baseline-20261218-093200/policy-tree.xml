<?xml version="1.0"?>
<!-- The shipped baseline decision tree: 6 strategic, 17 local and 6 atomic decisions.
     Format: configs/README.md. Edit it while a robot runs: the change is picked up at the
     next cycle boundary, and a file that does not load is rejected with its line number.
     It plays MSL soccer: one robot goes for the ball (ball_rank == 0), the others take
     positions placed by virtual points (per shirt number), the holder passes to a free
     teammate, shoots (or lobs) near the goal and never dribbles past the rules' limit, and
     every restart is taken with the rules' distances. -->
<coulomb-tree format="1" name="baseline">

  <!-- Strategic: the referee's state overrides the coach; otherwise the coach decides.
       A restart is ours or theirs from its command until the ball is in play. -->
  <strategic>
    <if test="play == Halted or play == Ended"><strategy name="Stopped"/></if>
    <if test="side == Ours"><strategy name="OwnSetPiece"/></if>
    <if test="side == Theirs or (play == Stopped and setpiece == DroppedBall)"><strategy name="TheirSetPiece"/></if>
    <if test="play == Stopped"><strategy name="Stopped"/></if>
    <strategy from="coach"/>
  </strategic>

  <!-- The keeper guards its goal (guard="0.75"): on its line, between the ball and the goal's
       centre or on a shot's path, at the near post for a ball beside the goal. Standing out,
       it let crosses along the line pass behind it and come off its body into the net. -->
  <strategy name="Attack">
    <!-- learned by soccer-mdp (value iteration): 49 of 144 ARPL states decided, the rest fall through to the tree -->
    <if test="role == Player">
      <if test="owner == Me">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Shoot"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Pass"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Pass"/></if>
          </if>
        </if>
      </if>
      <if test="owner == Teammate">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
          </if>
        </if>
      </if>
      <if test="owner == Opponent">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
        </if>
      </if>
      <if test="owner == Free or owner == Invisible">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="Support"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
          </if>
        </if>
      </if>
    </if>

    <if test="role == Goalie">
      <if test="owner == Me and ball.abs_angle &lt; 30"><local name="Clear"/></if>
      <if test="owner == Me"><local name="GotoBall"/></if>
      <local name="KeepGoal" anchor="own_goal" toward="ball.ahead" offset="0.05" guard="0.75" line_margin="0.05"/>
    </if>
    <if test="owner == Me">
      <if test="carried &gt; 2.3 and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <if test="carried &gt; 2.3"><local name="Shoot"/></if>
      <if test="left_line.distance &lt; 1.0 or right_line.distance &lt; 1.0"><local name="Dribble"/></if>
      <if test="carried &gt; 1.5 and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <if test="carried &gt; 1.5 or opp_goal.distance &lt; 6.5"><local name="Shoot"/></if>
      <if test="pass_target.known and (opponent.distance &lt; 1.5 or opp_goal.distance &gt; 10)"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <local name="Dribble"/>
    </if>
    <if test="not ball.known"><local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0"/></if>
    <if test="ball_rank == 0">
      <if test="owner == Opponent"><local name="Intercept"/></if>
      <local name="GotoBall"/>
    </if>
    <if test="ball_rank == 1 and owner == Free and ball.distance &lt; 7 and ball.ahead_distance &lt; ball.distance"><local name="Intercept"/></if>
    <if test="player == 2"><local name="Support" anchor="opp_goal" toward="ball" offset="4.0" lateral="2.5"/></if>
    <if test="player == 3"><local name="Support" anchor="opp_goal" toward="ball" offset="4.0" lateral="-2.5"/></if>
    <if test="player == 4"><local name="Cover" anchor="own_goal" toward="ball" offset="5.0" lateral="1.5"/></if>
    <local name="Cover" anchor="own_goal" toward="ball" offset="5.0" lateral="-1.5"/>
  </strategy>

  <strategy name="Defend">
    <if test="role == Goalie">
      <if test="owner == Me and ball.abs_angle &lt; 30"><local name="Clear"/></if>
      <if test="owner == Me"><local name="GotoBall"/></if>
      <local name="KeepGoal" anchor="own_goal" toward="ball.ahead" offset="0.05" guard="0.75" line_margin="0.05"/>
    </if>
    <if test="owner == Me">
      <if test="carried &gt; 2.3 and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <if test="carried &gt; 2.3"><local name="Clear"/></if>
      <if test="left_line.distance &lt; 1.0 or right_line.distance &lt; 1.0"><local name="Dribble"/></if>
      <if test="carried &gt; 1.5 and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <if test="carried &gt; 1.5"><local name="Clear"/></if>
      <if test="pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <local name="LocalAttack"/>
    </if>
    <if test="not ball.known"><local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0"/></if>
    <if test="ball_rank == 0">
      <if test="owner == Opponent"><local name="Intercept"/></if>
      <local name="GotoBall"/>
    </if>
    <if test="ball_rank == 1 and owner == Free and ball.distance &lt; 7 and ball.ahead_distance &lt; ball.distance"><local name="Intercept"/></if>
    <if test="ball_rank == 1 and owner == Opponent"><local name="BlockShot" anchor="ball" toward="own_goal" offset="1.2"/></if>
    <if test="player == 2 and opponent.known"><local name="MarkOpponent" anchor="opponent" toward="own_goal" offset="1.0"/></if>
    <if test="player == 2"><local name="Cover" anchor="own_goal" toward="ball" offset="7.0" lateral="2.5"/></if>
    <if test="player == 3"><local name="Cover" anchor="own_goal" toward="ball" offset="7.0" lateral="-2.5"/></if>
    <if test="player == 4"><local name="Cover" anchor="own_goal" toward="ball" offset="3.5" lateral="1.2"/></if>
    <local name="Cover" anchor="own_goal" toward="ball" offset="3.5" lateral="-1.2"/>
  </strategy>

  <strategy name="CounterAttack">
    <!-- learned by soccer-mdp (value iteration): 49 of 144 ARPL states decided, the rest fall through to the tree -->
    <if test="role == Player">
      <if test="owner == Me">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Shoot"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Pass"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Pass"/></if>
          </if>
        </if>
      </if>
      <if test="owner == Teammate">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
          </if>
        </if>
      </if>
      <if test="owner == Opponent">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
        </if>
      </if>
      <if test="owner == Free or owner == Invisible">
        <if test="opp_goal &lt;= SoFar">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
        </if>
        <if test="own_goal &lt;= SoFar and not (opp_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="Intercept"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="Support"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="Support"/></if>
          </if>
        </if>
        <if test="not (opp_goal &lt;= SoFar) and not (own_goal &lt;= SoFar)">
          <if test="ball &lt;= TooNear">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; TooNear and ball &lt;= Near">
            <if test="ball.abs_angle &lt; 30"><local name="GotoBall"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="GotoBall"/></if>
            <if test="not (ball.abs_angle &lt; 90)"><local name="GotoBall"/></if>
          </if>
          <if test="ball &gt; Near and ball &lt;= SoFar">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
            <if test="ball.abs_angle &gt;= 30 and ball.abs_angle &lt; 90"><local name="Support"/></if>
          </if>
          <if test="not (ball &lt;= SoFar)">
            <if test="ball.abs_angle &lt; 30"><local name="MarkOpponent"/></if>
          </if>
        </if>
      </if>
    </if>

    <if test="role == Goalie">
      <if test="owner == Me and ball.abs_angle &lt; 30"><local name="Clear"/></if>
      <if test="owner == Me"><local name="GotoBall"/></if>
      <local name="KeepGoal" anchor="own_goal" toward="ball.ahead" offset="0.05" guard="0.75" line_margin="0.05"/>
    </if>
    <if test="owner == Me">
      <if test="carried &gt; 2.3 and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.5"/></if>
      <if test="carried &gt; 2.3"><local name="Shoot"/></if>
      <if test="left_line.distance &lt; 1.0 or right_line.distance &lt; 1.0"><local name="Dribble"/></if>
      <if test="carried &gt; 1.5 and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.5"/></if>
      <if test="carried &gt; 1.5 or opp_goal.distance &lt; 6.5"><local name="Shoot"/></if>
      <if test="pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.5"/></if>
      <local name="GotoGoal"/>
    </if>
    <if test="not ball.known"><local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0"/></if>
    <if test="ball_rank == 0"><local name="GotoBall"/></if>
    <if test="ball_rank == 1 and owner == Free and ball.distance &lt; 7 and ball.ahead_distance &lt; ball.distance"><local name="Intercept"/></if>
    <if test="player == 2"><local name="Support" anchor="opp_goal" toward="ball" offset="5.0" lateral="3.0"/></if>
    <if test="player == 3"><local name="Support" anchor="opp_goal" toward="ball" offset="5.0" lateral="-3.0"/></if>
    <if test="player == 4"><local name="Cover" anchor="own_goal" toward="ball" offset="5.0" lateral="1.5"/></if>
    <local name="Cover" anchor="own_goal" toward="ball" offset="5.0" lateral="-1.5"/>
  </strategy>

  <!-- Our restart: the robot nearest the ball stands behind it and, after Start, passes to a
       free teammate (or shoots); the others take their places, in the own half at a kick-off.
       The taker's place may lie 0.3 m from a line (a goal kick's ball is 1 m from the goal
       line) and stays 0.7 m from the ball: kept 0.7 m inside the line, it came 0.3 m from the
       ball, and the keeper pushed the ball toward its own goal while arriving. -->
  <strategy name="OwnSetPiece">
    <if test="role == Goalie">
      <if test="setpiece == GoalKick and ball_rank == 0">
        <if test="play == Stopped"><local name="TakeRestart" anchor="ball" toward="opp_goal" offset="-0.8" line_margin="0.3" ball_clearance="0.7"/></if>
        <if test="owner == Me and ball.abs_angle &lt; 30"><local name="Clear"/></if>
      <if test="owner == Me"><local name="GotoBall"/></if>
        <local name="GotoBall"/>
      </if>
      <local name="KeepGoal" anchor="own_goal" toward="ball.ahead" offset="0.05" guard="0.75" line_margin="0.05"/>
    </if>
    <if test="ball_rank == 0">
      <if test="play == Stopped"><local name="TakeRestart" anchor="ball" toward="opp_goal" offset="-0.8" line_margin="0.3" ball_clearance="0.7"/></if>
      <if test="owner == Me and pass_target.known"><local name="Pass" anchor="pass_target" toward="opp_goal" offset="0.3"/></if>
      <if test="owner == Me"><local name="Shoot"/></if>
      <local name="GotoBall"/>
    </if>
    <if test="setpiece == KickOff">
      <if test="player == 2"><local name="ReturnHome" anchor="own_goal" toward="center" offset="8.0" lateral="3.0"/></if>
      <if test="player == 3"><local name="ReturnHome" anchor="own_goal" toward="center" offset="8.0" lateral="-3.0"/></if>
      <if test="player == 4"><local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0" lateral="1.5"/></if>
      <local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0" lateral="-1.5"/>
    </if>
    <if test="player == 2"><local name="Support" anchor="ball" toward="opp_goal" offset="3.0" lateral="2.5"/></if>
    <if test="player == 3"><local name="Support" anchor="ball" toward="opp_goal" offset="3.0" lateral="-2.5"/></if>
    <if test="player == 4"><local name="Cover" anchor="own_goal" toward="ball" offset="5.0" lateral="1.5"/></if>
    <local name="Cover" anchor="own_goal" toward="ball" offset="5.0" lateral="-1.5"/>
  </strategy>

  <!-- Their restart: everybody outside the rules' distance (3 m from the ball), between the
       ball and the own goal; in the own half at a kick-off. -->
  <strategy name="TheirSetPiece">
    <!-- Laws 13 and 14: at a penalty, and at a free kick too near the goal to stand out of the
         distance, the keeper stands on its goal line between the posts. -->
    <if test="role == Goalie and (setpiece == Penalty or own_goal.to_ball &lt; 4.5)"><local name="KeepGoal" anchor="own_goal" toward="ball" offset="0.05" guard="0.75" line_margin="0.05"/></if>
    <if test="role == Goalie"><local name="KeepGoal" anchor="own_goal" toward="ball" offset="0.05" guard="0.75" line_margin="0.05" ball_clearance="3.6"/></if>
    <if test="setpiece == KickOff">
      <if test="player == 2"><local name="ReturnHome" anchor="own_goal" toward="center" offset="7.5" lateral="3.6" ball_clearance="3.6"/></if>
      <if test="player == 3"><local name="ReturnHome" anchor="own_goal" toward="center" offset="7.5" lateral="-3.6" ball_clearance="3.6"/></if>
      <if test="player == 4"><local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0" lateral="1.5" ball_clearance="3.6"/></if>
      <local name="ReturnHome" anchor="own_goal" toward="center" offset="5.0" lateral="-1.5" ball_clearance="3.6"/>
    </if>
    <if test="own_goal.to_ball &lt; 6.5">
      <if test="player == 2"><local name="KeepDistance" anchor="ball" toward="center" offset="3.8" lateral="2.0" ball_clearance="3.9"/></if>
      <if test="player == 3"><local name="KeepDistance" anchor="ball" toward="center" offset="3.8" lateral="-2.0" ball_clearance="3.9"/></if>
      <if test="player == 4"><local name="KeepDistance" anchor="own_goal" toward="ball" offset="2.0" lateral="1.2" ball_clearance="3.9"/></if>
      <local name="KeepDistance" anchor="own_goal" toward="ball" offset="2.0" lateral="-1.2" ball_clearance="3.9"/>
    </if>
    <if test="player == 2"><local name="KeepDistance" anchor="ball" toward="own_goal" offset="3.8" lateral="2.0" ball_clearance="3.9"/></if>
    <if test="player == 3"><local name="KeepDistance" anchor="ball" toward="own_goal" offset="3.8" lateral="-2.0" ball_clearance="3.9"/></if>
    <if test="player == 4"><local name="KeepDistance" anchor="ball" toward="own_goal" offset="3.7" lateral="0.8" ball_clearance="3.9"/></if>
    <local name="KeepDistance" anchor="ball" toward="own_goal" offset="3.7" lateral="-0.8" ball_clearance="3.9"/>
  </strategy>

  <strategy name="Stopped">
    <local name="Wait"/>
  </strategy>

  <!-- Atomic decisions per local decision. -->
  <local name="GotoBall">
    <if test="not ball.known"><atomic name="Rotate"/></if>
    <atomic name="MoveNHandleOn"/>
  </local>
  <local name="LocalAttack"><atomic name="MoveNKick"/></local>
  <local name="GotoGoal"><atomic name="MoveNHandleOn"/></local>
  <local name="Shoot"><atomic name="Kick"/></local>
  <local name="Pass"><atomic name="Kick"/></local>
  <local name="Dribble"><atomic name="MoveNHandleOn"/></local>
  <local name="Intercept"><atomic name="MoveNHandleOn"/></local>
  <local name="MarkOpponent"><atomic name="Move"/></local>
  <local name="BlockShot"><atomic name="Move"/></local>
  <local name="Clear"><atomic name="Kick"/></local>
  <local name="KeepGoal">
    <if test="owner == Me"><atomic name="Kick"/></if>
    <atomic name="Move"/>
  </local>
  <local name="Support"><atomic name="Move"/></local>
  <local name="Cover"><atomic name="Move"/></local>
  <local name="ReturnHome"><atomic name="Move"/></local>
  <local name="KeepDistance"><atomic name="Move"/></local>
  <local name="TakeRestart"><atomic name="Move"/></local>
  <local name="Wait">
    <if test="play == Halted"><atomic name="Stop"/></if>
    <atomic name="Rotate"/>
  </local>
</coulomb-tree>
