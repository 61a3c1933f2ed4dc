<?xml version="1.0"?>
<!-- The three tasks of thesis §3.2 (fig. 3.3), one robot alone on the field; `coulomb thesis
     fig3.3` runs them under every world model. The robot's shirt number names its task:
     2 follows the ball, 3 dribbles it to the opponent goal, 4 goes to the field position the
     team's tree parameters give (drill.depth metres from the own goal toward the centre mark,
     drill.width to the left): a point ARPL places from the landmarks it sees, and an absolute
     world model from its pose. -->
<coulomb-tree format="1" name="localization-drills">
  <strategic>
    <if test="play != Running"><strategy name="Stopped"/></if>
    <if test="player == 2"><strategy name="FollowBall"/></if>
    <if test="player == 3"><strategy name="DribbleToGoal"/></if>
    <strategy name="GoToPosition"/>
  </strategic>
  <strategy name="FollowBall">
    <if test="not ball.known"><local name="Search"/></if>
    <local name="GotoBall"/>
  </strategy>
  <strategy name="DribbleToGoal">
    <local name="Dribble"/>
  </strategy>
  <strategy name="GoToPosition">
    <local name="GoToPosition" anchor="own_goal" toward="center" offset="9" lateral="0" offset_param="drill.depth"
           lateral_param="drill.width" line_margin="0.3"/>
  </strategy>
  <strategy name="Stopped">
    <local name="Wait"/>
  </strategy>
  <local name="GotoBall"><atomic name="Move"/></local>
  <local name="Search"><atomic name="Rotate"/></local>
  <local name="Dribble"><atomic name="MoveNHandleOn"/></local>
  <local name="GoToPosition"><atomic name="Move"/></local>
  <local name="Wait"><atomic name="Stop"/></local>
</coulomb-tree>
