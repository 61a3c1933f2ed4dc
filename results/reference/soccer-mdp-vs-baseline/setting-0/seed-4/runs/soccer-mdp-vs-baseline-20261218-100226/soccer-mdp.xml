<?xml version="1.0"?>
<coulomb-mdp format="1" name="soccer" gamma="0.95">
  <state name="Me/Attack/At/Ahead"/>
  <state name="Me/Attack/At/Side" terminal="true"/>
  <state name="Me/Attack/At/Behind" terminal="true"/>
  <state name="Me/Attack/Near/Ahead" terminal="true"/>
  <state name="Me/Attack/Near/Side" terminal="true"/>
  <state name="Me/Attack/Near/Behind" terminal="true"/>
  <state name="Me/Attack/Mid/Ahead" terminal="true"/>
  <state name="Me/Attack/Mid/Side" terminal="true"/>
  <state name="Me/Attack/Mid/Behind" terminal="true"/>
  <state name="Me/Attack/Far/Ahead" terminal="true"/>
  <state name="Me/Attack/Far/Side" terminal="true"/>
  <state name="Me/Attack/Far/Behind" terminal="true"/>
  <state name="Me/Defence/At/Ahead"/>
  <state name="Me/Defence/At/Side" terminal="true"/>
  <state name="Me/Defence/At/Behind" terminal="true"/>
  <state name="Me/Defence/Near/Ahead" terminal="true"/>
  <state name="Me/Defence/Near/Side" terminal="true"/>
  <state name="Me/Defence/Near/Behind" terminal="true"/>
  <state name="Me/Defence/Mid/Ahead" terminal="true"/>
  <state name="Me/Defence/Mid/Side" terminal="true"/>
  <state name="Me/Defence/Mid/Behind" terminal="true"/>
  <state name="Me/Defence/Far/Ahead" terminal="true"/>
  <state name="Me/Defence/Far/Side" terminal="true"/>
  <state name="Me/Defence/Far/Behind" terminal="true"/>
  <state name="Me/Midfield/At/Ahead"/>
  <state name="Me/Midfield/At/Side" terminal="true"/>
  <state name="Me/Midfield/At/Behind" terminal="true"/>
  <state name="Me/Midfield/Near/Ahead" terminal="true"/>
  <state name="Me/Midfield/Near/Side" terminal="true"/>
  <state name="Me/Midfield/Near/Behind" terminal="true"/>
  <state name="Me/Midfield/Mid/Ahead" terminal="true"/>
  <state name="Me/Midfield/Mid/Side" terminal="true"/>
  <state name="Me/Midfield/Mid/Behind" terminal="true"/>
  <state name="Me/Midfield/Far/Ahead" terminal="true"/>
  <state name="Me/Midfield/Far/Side" terminal="true"/>
  <state name="Me/Midfield/Far/Behind" terminal="true"/>
  <state name="Teammate/Attack/At/Ahead" terminal="true"/>
  <state name="Teammate/Attack/At/Side" terminal="true"/>
  <state name="Teammate/Attack/At/Behind" terminal="true"/>
  <state name="Teammate/Attack/Near/Ahead"/>
  <state name="Teammate/Attack/Near/Side" terminal="true"/>
  <state name="Teammate/Attack/Near/Behind" terminal="true"/>
  <state name="Teammate/Attack/Mid/Ahead"/>
  <state name="Teammate/Attack/Mid/Side" terminal="true"/>
  <state name="Teammate/Attack/Mid/Behind" terminal="true"/>
  <state name="Teammate/Attack/Far/Ahead"/>
  <state name="Teammate/Attack/Far/Side" terminal="true"/>
  <state name="Teammate/Attack/Far/Behind" terminal="true"/>
  <state name="Teammate/Defence/At/Ahead"/>
  <state name="Teammate/Defence/At/Side"/>
  <state name="Teammate/Defence/At/Behind" terminal="true"/>
  <state name="Teammate/Defence/Near/Ahead"/>
  <state name="Teammate/Defence/Near/Side"/>
  <state name="Teammate/Defence/Near/Behind" terminal="true"/>
  <state name="Teammate/Defence/Mid/Ahead"/>
  <state name="Teammate/Defence/Mid/Side"/>
  <state name="Teammate/Defence/Mid/Behind"/>
  <state name="Teammate/Defence/Far/Ahead"/>
  <state name="Teammate/Defence/Far/Side" terminal="true"/>
  <state name="Teammate/Defence/Far/Behind" terminal="true"/>
  <state name="Teammate/Midfield/At/Ahead"/>
  <state name="Teammate/Midfield/At/Side" terminal="true"/>
  <state name="Teammate/Midfield/At/Behind" terminal="true"/>
  <state name="Teammate/Midfield/Near/Ahead"/>
  <state name="Teammate/Midfield/Near/Side"/>
  <state name="Teammate/Midfield/Near/Behind" terminal="true"/>
  <state name="Teammate/Midfield/Mid/Ahead"/>
  <state name="Teammate/Midfield/Mid/Side"/>
  <state name="Teammate/Midfield/Mid/Behind" terminal="true"/>
  <state name="Teammate/Midfield/Far/Ahead"/>
  <state name="Teammate/Midfield/Far/Side" terminal="true"/>
  <state name="Teammate/Midfield/Far/Behind" terminal="true"/>
  <state name="Opponent/Attack/At/Ahead" terminal="true"/>
  <state name="Opponent/Attack/At/Side" terminal="true"/>
  <state name="Opponent/Attack/At/Behind" terminal="true"/>
  <state name="Opponent/Attack/Near/Ahead" terminal="true"/>
  <state name="Opponent/Attack/Near/Side" terminal="true"/>
  <state name="Opponent/Attack/Near/Behind" terminal="true"/>
  <state name="Opponent/Attack/Mid/Ahead" terminal="true"/>
  <state name="Opponent/Attack/Mid/Side" terminal="true"/>
  <state name="Opponent/Attack/Mid/Behind" terminal="true"/>
  <state name="Opponent/Attack/Far/Ahead" terminal="true"/>
  <state name="Opponent/Attack/Far/Side" terminal="true"/>
  <state name="Opponent/Attack/Far/Behind" terminal="true"/>
  <state name="Opponent/Defence/At/Ahead"/>
  <state name="Opponent/Defence/At/Side" terminal="true"/>
  <state name="Opponent/Defence/At/Behind" terminal="true"/>
  <state name="Opponent/Defence/Near/Ahead" terminal="true"/>
  <state name="Opponent/Defence/Near/Side" terminal="true"/>
  <state name="Opponent/Defence/Near/Behind" terminal="true"/>
  <state name="Opponent/Defence/Mid/Ahead" terminal="true"/>
  <state name="Opponent/Defence/Mid/Side" terminal="true"/>
  <state name="Opponent/Defence/Mid/Behind" terminal="true"/>
  <state name="Opponent/Defence/Far/Ahead" terminal="true"/>
  <state name="Opponent/Defence/Far/Side" terminal="true"/>
  <state name="Opponent/Defence/Far/Behind" terminal="true"/>
  <state name="Opponent/Midfield/At/Ahead"/>
  <state name="Opponent/Midfield/At/Side" terminal="true"/>
  <state name="Opponent/Midfield/At/Behind" terminal="true"/>
  <state name="Opponent/Midfield/Near/Ahead" terminal="true"/>
  <state name="Opponent/Midfield/Near/Side" terminal="true"/>
  <state name="Opponent/Midfield/Near/Behind" terminal="true"/>
  <state name="Opponent/Midfield/Mid/Ahead" terminal="true"/>
  <state name="Opponent/Midfield/Mid/Side" terminal="true"/>
  <state name="Opponent/Midfield/Mid/Behind" terminal="true"/>
  <state name="Opponent/Midfield/Far/Ahead"/>
  <state name="Opponent/Midfield/Far/Side" terminal="true"/>
  <state name="Opponent/Midfield/Far/Behind" terminal="true"/>
  <state name="Loose/Attack/At/Ahead"/>
  <state name="Loose/Attack/At/Side"/>
  <state name="Loose/Attack/At/Behind" terminal="true"/>
  <state name="Loose/Attack/Near/Ahead"/>
  <state name="Loose/Attack/Near/Side"/>
  <state name="Loose/Attack/Near/Behind"/>
  <state name="Loose/Attack/Mid/Ahead"/>
  <state name="Loose/Attack/Mid/Side"/>
  <state name="Loose/Attack/Mid/Behind" terminal="true"/>
  <state name="Loose/Attack/Far/Ahead"/>
  <state name="Loose/Attack/Far/Side" terminal="true"/>
  <state name="Loose/Attack/Far/Behind" terminal="true"/>
  <state name="Loose/Defence/At/Ahead"/>
  <state name="Loose/Defence/At/Side" terminal="true"/>
  <state name="Loose/Defence/At/Behind" terminal="true"/>
  <state name="Loose/Defence/Near/Ahead" terminal="true"/>
  <state name="Loose/Defence/Near/Side" terminal="true"/>
  <state name="Loose/Defence/Near/Behind" terminal="true"/>
  <state name="Loose/Defence/Mid/Ahead"/>
  <state name="Loose/Defence/Mid/Side"/>
  <state name="Loose/Defence/Mid/Behind"/>
  <state name="Loose/Defence/Far/Ahead"/>
  <state name="Loose/Defence/Far/Side"/>
  <state name="Loose/Defence/Far/Behind"/>
  <state name="Loose/Midfield/At/Ahead"/>
  <state name="Loose/Midfield/At/Side"/>
  <state name="Loose/Midfield/At/Behind" terminal="true"/>
  <state name="Loose/Midfield/Near/Ahead"/>
  <state name="Loose/Midfield/Near/Side"/>
  <state name="Loose/Midfield/Near/Behind"/>
  <state name="Loose/Midfield/Mid/Ahead"/>
  <state name="Loose/Midfield/Mid/Side"/>
  <state name="Loose/Midfield/Mid/Behind" terminal="true"/>
  <state name="Loose/Midfield/Far/Ahead"/>
  <state name="Loose/Midfield/Far/Side" terminal="true"/>
  <state name="Loose/Midfield/Far/Behind" terminal="true"/>
  <state name="Stoppage.KickOff.Ours"/>
  <state name="Stoppage.KickOff.Theirs"/>
  <state name="Stoppage.FreeKick.Ours"/>
  <state name="Stoppage.FreeKick.Theirs"/>
  <state name="Stoppage.GoalKick.Ours"/>
  <state name="Stoppage.GoalKick.Theirs"/>
  <state name="Stoppage.ThrowIn.Ours"/>
  <state name="Stoppage.ThrowIn.Theirs"/>
  <state name="Stoppage.Corner.Ours"/>
  <state name="Stoppage.Corner.Theirs"/>
  <state name="Stoppage.Penalty.Ours" terminal="true"/>
  <state name="Stoppage.Penalty.Theirs" terminal="true"/>
  <state name="Stoppage.DroppedBall" terminal="true"/>
  <state name="MatchEnd" terminal="true"/>
  <action name="Shoot"/>
  <action name="Pass"/>
  <action name="Dribble"/>
  <action name="GotoGoal"/>
  <action name="GotoBall"/>
  <action name="Intercept"/>
  <action name="Support"/>
  <action name="MarkOpponent"/>
  <action name="Restart"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.7244897959183674" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.01020408163265306" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.015306122448979591" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.00510204081632653" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.025510204081632654" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.1989795918367347" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.01020408163265306" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.00510204081632653" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.00510204081632653" reward="-0.0011843657972847095"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8" reward="0.010181037130232013"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Side" probability="0.1" reward="0.010181037130232013"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.1" reward="0.010181037130232013"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.84" reward="0.006716715815191188"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.04" reward="0.006716715815191188"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.04" reward="0.006716715815191188"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.08" reward="0.006716715815191188"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6368876080691642" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.02881844380403458" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.020172910662824207" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.008645533141210375" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.04899135446685879" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.005763688760806916" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.23054755043227665" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Side" probability="0.002881844380403458" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.KickOff.Ours" probability="0.002881844380403458" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.005763688760806916" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.002881844380403458" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Ours" probability="0.002881844380403458" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.002881844380403458" reward="-0.00010288848423039333"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8014705882352942" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.01838235294117647" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.007352941176470588" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.003676470588235294" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.03676470588235294" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.003676470588235294" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.11764705882352941" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.003676470588235294" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.003676470588235294" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.003676470588235294" reward="-0.000940302486565559"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7592592592592593" reward="-0.0031409313928316"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.018518518518518517" reward="-0.0031409313928316"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.037037037037037035" reward="-0.0031409313928316"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.09259259259259259" reward="-0.0031409313928316"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.05555555555555555" reward="-0.0031409313928316"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.037037037037037035" reward="-0.0031409313928316"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7215189873417721" reward="-0.0019256492013320738"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.02531645569620253" reward="-0.0019256492013320738"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Side" probability="0.012658227848101266" reward="-0.0019256492013320738"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.11392405063291139" reward="-0.0019256492013320738"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.02531645569620253" reward="-0.0019256492013320738"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Ours" probability="0.012658227848101266" reward="-0.0019256492013320738"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.08860759493670886" reward="-0.0019256492013320738"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.675" reward="4.4042059085570674e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.025" reward="4.4042059085570674e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.2" reward="4.4042059085570674e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.025" reward="4.4042059085570674e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="4.4042059085570674e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.025" reward="4.4042059085570674e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.007886435331230283" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.015772870662460567" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7791798107255521" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.0015772870662460567" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.02050473186119874" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.026813880126182965" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.00473186119873817" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.0015772870662460567" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.0015772870662460567" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.12933753943217666" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.00473186119873817" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.KickOff.Theirs" probability="0.0031545741324921135" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.0015772870662460567" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.ThrowIn.Theirs" probability="0.0015772870662460567" reward="4.6885468213131226e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.08333333333333333" reward="0.0007105854088303496"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7666666666666667" reward="0.0007105854088303496"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.08333333333333333" reward="0.0007105854088303496"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.03333333333333333" reward="0.0007105854088303496"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.03333333333333333" reward="0.0007105854088303496"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.018867924528301886" reward="-0.000885779161955807"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.8113207547169812" reward="-0.000885779161955807"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.05660377358490566" reward="-0.000885779161955807"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.05660377358490566" reward="-0.000885779161955807"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Ours" probability="0.018867924528301886" reward="-0.000885779161955807"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.03773584905660377" reward="-0.000885779161955807"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.5" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.03333333333333333" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.03333333333333333" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.1" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="0.0031647507126608813"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.02631578947368421" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5263157894736842" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05263157894736842" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.017543859649122806" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2807017543859649" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02631578947368421" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.008771929824561403" reward="0.008804026053456444"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.15384615384615385" reward="0.004013298572211199"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.5384615384615384" reward="0.004013298572211199"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.15384615384615385" reward="0.004013298572211199"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.07692307692307693" reward="0.004013298572211199"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.07692307692307693" reward="0.004013298572211199"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.041666666666666664" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.20833333333333334" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.20833333333333334" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.16666666666666666" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.125" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.041666666666666664" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Side" probability="0.041666666666666664" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.041666666666666664" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.041666666666666664" reward="-0.00012164952103904982"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.13333333333333333" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.26666666666666666" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.2" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.13333333333333333" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06666666666666667" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/Near/Side" probability="0.06666666666666667" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.06666666666666667" reward="-0.0018467223774834977"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.8666666666666667" reward="0.00019255019286206716"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.06666666666666667" reward="0.00019255019286206716"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.06666666666666667" reward="0.00019255019286206716"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.025" reward="-0.0004331731984838584"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.75" reward="-0.0004331731984838584"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.05" reward="-0.0004331731984838584"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.025" reward="-0.0004331731984838584"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="-0.0004331731984838584"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="-0.0004331731984838584"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.03896103896103896" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4025974025974026" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.07792207792207792" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2727272727272727" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.025974025974025976" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.025974025974025976" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.025974025974025976" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.025974025974025976" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.012987012987012988" reward="-0.0030812522983272783"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.009523809523809525" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.014285714285714285" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.01904761904761905" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.5571428571428572" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.06666666666666667" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.21428571428571427" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.023809523809523808" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.0380952380952381" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Near/Ahead" probability="0.009523809523809525" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/At/Ahead" probability="0.004761904761904762" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.014285714285714285" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.014285714285714285" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.004761904761904762" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.004761904761904762" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.004761904761904762" reward="0.0014384511009468703"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.28421052631578947" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.3263157894736842" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.18947368421052632" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.10526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.021052631578947368" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Opponent/Defence/Near/Side" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.010526315789473684" reward="0.0018720859816542073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.08823529411764706" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.7058823529411765" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Behind" probability="0.014705882352941176" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.014705882352941176" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.029411764705882353" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.07352941176470588" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.04411764705882353" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.014705882352941176" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.014705882352941176" reward="-0.0005438905101431738"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.011764705882352941" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.1411764705882353" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.7411764705882353" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.011764705882352941" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.011764705882352941" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.011764705882352941" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.023529411764705882" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.023529411764705882" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.011764705882352941" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.011764705882352941" reward="7.490558947547413e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.0008460236886632825" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0194585448392555" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.001692047377326565" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8214890016920474" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.005076142131979695" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.048223350253807105" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.023688663282571912" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.00338409475465313" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0025380710659898475" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03976311336717428" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.001692047377326565" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.007614213197969543" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0008460236886632825" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.001692047377326565" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.001692047377326565" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.00338409475465313" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.008460236886632826" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0025380710659898475" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.005076142131979695" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0008460236886632825" reward="0.0005215790537391663"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.05555555555555555" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7222222222222222" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.037037037037037035" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.037037037037037035" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.018518518518518517" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.05555555555555555" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.05555555555555555" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Theirs" probability="0.018518518518518517" reward="0.0014772760147014734"/>
  <transition from="Teammate/Defence/Mid/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.041666666666666664" reward="0.000985066439533664"/>
  <transition from="Teammate/Defence/Mid/Side" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.2916666666666667" reward="0.000985066439533664"/>
  <transition from="Teammate/Defence/Mid/Side" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.5833333333333334" reward="0.000985066439533664"/>
  <transition from="Teammate/Defence/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.041666666666666664" reward="0.000985066439533664"/>
  <transition from="Teammate/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.041666666666666664" reward="0.000985066439533664"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.038461538461538464" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.038461538461538464" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.40384615384615385" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.3076923076923077" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.038461538461538464" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.019230769230769232" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.038461538461538464" reward="-0.0008401759842043498"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Near/Behind" probability="0.2727272727272727" reward="0.0012792534039945678"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.09090909090909091" reward="0.0012792534039945678"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.36363636363636365" reward="0.0012792534039945678"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.09090909090909091" reward="0.0012792534039945678"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.0012792534039945678"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="MatchEnd" probability="0.09090909090909091" reward="0.0012792534039945678"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.12802768166089964" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6470588235294118" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0034602076124567475" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.010380622837370242" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.12802768166089964" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.04844290657439446" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.0034602076124567475" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.006920415224913495" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.006920415224913495" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.006920415224913495" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0034602076124567475" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.006920415224913495" reward="0.0063560055457362015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.13333333333333333" reward="0.0033724224003087904"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.5333333333333333" reward="0.0033724224003087904"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.16666666666666666" reward="0.0033724224003087904"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.03333333333333333" reward="0.0033724224003087904"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.06666666666666667" reward="0.0033724224003087904"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.06666666666666667" reward="0.0033724224003087904"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.009900990099009901" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6633663366336634" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.009900990099009901" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.18811881188118812" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0891089108910891" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.019801980198019802" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.009900990099009901" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.009900990099009901" reward="0.0002561146169974577"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.08771929824561403" reward="-0.0005727363259006986"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6929824561403509" reward="-0.0005727363259006986"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.16666666666666666" reward="-0.0005727363259006986"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.043859649122807015" reward="-0.0005727363259006986"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.008771929824561403" reward="-0.0005727363259006986"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.25806451612903225" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.25806451612903225" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.06451612903225806" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.12903225806451613" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.03225806451612903" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Side" probability="0.03225806451612903" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.12903225806451613" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.03225806451612903" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.03225806451612903" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03225806451612903" reward="0.00333034956615883"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.010810810810810811" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.021621621621621623" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4810810810810811" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.07027027027027027" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2756756756756757" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.06486486486486487" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.016216216216216217" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.005405405405405406" reward="0.0018952410580661786"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.20833333333333334" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.08333333333333333" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.375" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16666666666666666" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.08333333333333333" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.041666666666666664" reward="0.00016738613959171983"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.011111111111111112" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.022222222222222223" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.011111111111111112" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.011111111111111112" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.17777777777777778" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6333333333333333" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.011111111111111112" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.011111111111111112" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.022222222222222223" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.022222222222222223" reward="-0.0022961112642402547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.031746031746031744" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.05555555555555555" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.07936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6666666666666666" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.06349206349206349" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.007936507936507936" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.015873015873015872" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Theirs" probability="0.015873015873015872" reward="0.00032832680233220294"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0058823529411764705" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0029411764705882353" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.011764705882352941" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0029411764705882353" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8323529411764706" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0029411764705882353" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07058823529411765" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.01764705882352941" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0029411764705882353" reward="0.0009531644444988866"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.00404040404040404" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.00202020202020202" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.010101010101010102" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.01616161616161616" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.804040404040404" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.00202020202020202" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.046464646464646465" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.00202020202020202" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.08080808080808081" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.006060606060606061" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.00202020202020202" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.00404040404040404" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.010101010101010102" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.00808080808080808" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.00202020202020202" reward="0.0003357909209133006"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.05" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Far/Side" probability="0.05" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.05" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.05" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.05" reward="-0.0015546812715956663"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.058823529411764705" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.029411764705882353" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.16176470588235295" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.6470588235294118" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.04411764705882353" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.014705882352941176" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.014705882352941176" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.014705882352941176" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.014705882352941176" reward="0.0030510830432581328"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004672897196261682" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06542056074766354" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.794392523364486" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.06542056074766354" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.014018691588785047" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.004672897196261682" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.004672897196261682" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.028037383177570093" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.014018691588785047" reward="-0.00016699780310381227"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.004672897196261682" reward="-0.00016699780310381227"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.12" reward="-2.7055148957782528e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.04" reward="-2.7055148957782528e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.36" reward="-2.7055148957782528e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.36" reward="-2.7055148957782528e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.12" reward="-2.7055148957782528e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4117647058823529" reward="0.006076656496928071"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.29411764705882354" reward="0.006076656496928071"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.058823529411764705" reward="0.006076656496928071"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.17647058823529413" reward="0.006076656496928071"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.058823529411764705" reward="0.006076656496928071"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.2222222222222222" reward="-0.004219779710410078"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2222222222222222" reward="-0.004219779710410078"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5555555555555556" reward="-0.004219779710410078"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.21428571428571427" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.04285714285714286" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.02857142857142857" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.05714285714285714" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.2" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.04285714285714286" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.15714285714285714" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04285714285714286" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.02857142857142857" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.04285714285714286" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.04285714285714286" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.014285714285714285" reward="0.02819580793695491"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.16666666666666666" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.125" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.08333333333333333" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.041666666666666664" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.125" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.16666666666666666" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.041666666666666664" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.08333333333333333" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.041666666666666664" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.041666666666666664" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.08333333333333333" reward="-0.004485058173567028"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.030303030303030304" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.015151515151515152" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/At/Behind" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.015151515151515152" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.06818181818181818" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.03787878787878788" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.4166666666666667" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.022727272727272728" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.022727272727272728" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.10606060606060606" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.015151515151515152" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.015151515151515152" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.045454545454545456" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.03787878787878788" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.045454545454545456" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.015151515151515152" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.015151515151515152" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.007575757575757576" reward="-0.0065600365730504795"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.08" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.2" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.12" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.12" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.04" reward="-0.011802510934409765"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.07692307692307693" reward="-0.012946764369641945"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.07692307692307693" reward="-0.012946764369641945"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3076923076923077" reward="-0.012946764369641945"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.15384615384615385" reward="-0.012946764369641945"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.15384615384615385" reward="-0.012946764369641945"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.23076923076923078" reward="-0.012946764369641945"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.030303030303030304" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.030303030303030304" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09090909090909091" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.06060606060606061" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.030303030303030304" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5454545454545454" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.030303030303030304" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.06060606060606061" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.030303030303030304" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.06060606060606061" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.030303030303030304" reward="-0.005946108898251792"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.06818181818181818" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.022727272727272728" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.045454545454545456" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.045454545454545456" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.5" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.09090909090909091" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.022727272727272728" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.022727272727272728" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.022727272727272728" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.022727272727272728" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.06818181818181818" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.045454545454545456" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.022727272727272728" reward="-0.0013235658394111858"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.072" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.008" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Far/Ahead" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.072" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.024" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.528" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.096" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.012" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.032" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.028" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.008" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.004" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.008" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.032" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.016" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.016" reward="-0.0017785878816948878"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.09090909090909091" reward="-0.0047997103375611175"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09090909090909091" reward="-0.0047997103375611175"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.0047997103375611175"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.36363636363636365" reward="-0.0047997103375611175"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.18181818181818182" reward="-0.0047997103375611175"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.18181818181818182" reward="-0.0047997103375611175"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.03125" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.0625" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Side" probability="0.03125" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.21875" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.15625" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Behind" probability="0.03125" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0625" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.34375" reward="-0.004356971513453459"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.07142857142857142" reward="-0.017613873455255814"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.5714285714285714" reward="-0.017613873455255814"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.07142857142857142" reward="-0.017613873455255814"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.2857142857142857" reward="-0.017613873455255814"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5180722891566265" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07228915662650602" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.04819277108433735" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.012048192771084338" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.060240963855421686" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.14457831325301204" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.04819277108433735" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.012048192771084338" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.012048192771084338" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.07228915662650602" reward="-0.0019019219658588807"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.22807017543859648" reward="0.0041542772864344045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.5263157894736842" reward="0.0041542772864344045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.19298245614035087" reward="0.0041542772864344045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.017543859649122806" reward="0.0041542772864344045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.03508771929824561" reward="0.0041542772864344045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.02857142857142857" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.08571428571428572" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.02857142857142857" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.6571428571428571" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.02857142857142857" reward="0.0038075068134534517"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.16964285714285715" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.017857142857142856" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.38392857142857145" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.32142857142857145" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.05357142857142857" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.008928571428571428" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.017857142857142856" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.008928571428571428" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.008928571428571428" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.008928571428571428" reward="0.006521760302997418"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.3333333333333333" reward="0.010847034997049223"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.3333333333333333" reward="0.010847034997049223"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.25925925925925924" reward="0.010847034997049223"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.037037037037037035" reward="0.010847034997049223"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.037037037037037035" reward="0.010847034997049223"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.09090909090909091" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.18181818181818182" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.2727272727272727" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.09090909090909091" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.09090909090909091" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.18181818181818182" reward="0.01838159474338289"/>
  <transition from="Loose/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.2" reward="0.01932388732725064"/>
  <transition from="Loose/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.1" reward="0.01932388732725064"/>
  <transition from="Loose/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.4" reward="0.01932388732725064"/>
  <transition from="Loose/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.1" reward="0.01932388732725064"/>
  <transition from="Loose/Defence/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1" reward="0.01932388732725064"/>
  <transition from="Loose/Defence/Mid/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.1" reward="0.01932388732725064"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.08333333333333333" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.25" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.08333333333333333" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.25" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.08333333333333333" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.08333333333333333" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.08333333333333333" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Mid/Behind" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="0.019974056101692814"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.0772626931567329" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.006622516556291391" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.04415011037527594" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.002207505518763797" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6357615894039735" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.02869757174392936" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.002207505518763797" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.011037527593818985" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.002207505518763797" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.013245033112582781" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.059602649006622516" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.04194260485651214" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.05077262693156733" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.024282560706401765" reward="0.004150751173053344"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.1388888888888889" reward="0.0007773164233113014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6388888888888888" reward="0.0007773164233113014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.027777777777777776" reward="0.0007773164233113014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.1388888888888889" reward="0.0007773164233113014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.05555555555555555" reward="0.0007773164233113014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0975609756097561" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.07317073170731707" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.5365853658536586" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.06097560975609756" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.012195121951219513" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.08536585365853659" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.036585365853658534" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.08536585365853659" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.012195121951219513" reward="0.004266197048353625"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.08636363636363636" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.08181818181818182" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.6545454545454545" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.00909090909090909" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.05454545454545454" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.00909090909090909" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.004545454545454545" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.013636363636363636" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.05909090909090909" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.01818181818181818" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.004545454545454545" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.004545454545454545" reward="0.002464271304846534"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.1" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.025" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.525" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.2" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.KickOff.Ours" probability="0.025" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.KickOff.Theirs" probability="0.05" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.025" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.025" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.025" reward="-0.0004126397158208844"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.027777777777777776" reward="-0.0026225605529213237"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.027777777777777776" reward="-0.0026225605529213237"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.027777777777777776" reward="-0.0026225605529213237"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.8611111111111112" reward="-0.0026225605529213237"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.027777777777777776" reward="-0.0026225605529213237"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.027777777777777776" reward="-0.0026225605529213237"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.03333333333333333" reward="-0.005603463312790236"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.03333333333333333" reward="-0.005603463312790236"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.9" reward="-0.005603463312790236"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.03333333333333333" reward="-0.005603463312790236"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.03333333333333333" reward="-0.00250241593304425"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.03333333333333333" reward="-0.00250241593304425"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.06666666666666667" reward="-0.00250241593304425"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.8" reward="-0.00250241593304425"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.03333333333333333" reward="-0.00250241593304425"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.03333333333333333" reward="-0.00250241593304425"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.001949317738791423" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.009746588693957114" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.037037037037037035" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Opponent/Defence/Far/Behind" probability="0.001949317738791423" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.001949317738791423" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.023391812865497075" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.031189083820662766" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.8011695906432749" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.001949317738791423" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.03508771929824561" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.005847953216374269" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.005847953216374269" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.009746588693957114" reward="-0.0026311190856477384"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.03313840155945419" reward="-0.0026311190856477384"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.03669724770642202" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.42201834862385323" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07339449541284404" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.01834862385321101" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.06422018348623854" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.009174311926605505" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.009174311926605505" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.22935779816513763" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.045871559633027525" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08256880733944955" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.009174311926605505" reward="0.00021299165376674684"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.1111111111111111" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.1111111111111111" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.2222222222222222" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.05555555555555555" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.1111111111111111" reward="0.0002543354210037366"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.01948051948051948" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.012987012987012988" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.08441558441558442" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.045454545454545456" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.05844155844155844" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.01948051948051948" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.37662337662337664" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.025974025974025976" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.01948051948051948" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.21428571428571427" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.01948051948051948" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.006493506493506494" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.03896103896103896" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.01948051948051948" reward="0.007900200430728511"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.041666666666666664" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.020833333333333332" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.5625" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.020833333333333332" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.2916666666666667" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.020833333333333332" reward="0.005640206931478477"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.02702702702702703" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.02702702702702703" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.5135135135135135" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.02702702702702703" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.32432432432432434" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.02702702702702703" reward="0.008686481622146188"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.22580645161290322" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.2903225806451613" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.06451612903225806" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.0967741935483871" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.0967741935483871" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03225806451612903" reward="0.0021169536059049182"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.4" reward="0.0043553569118366525"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.2" reward="0.0043553569118366525"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.2" reward="0.0043553569118366525"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.2" reward="0.0043553569118366525"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.06521739130434782" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.10869565217391304" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.43478260869565216" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.15217391304347827" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.06521739130434782" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.021739130434782608" reward="-0.004536407222583658"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.11864406779661017" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.05084745762711865" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.01694915254237288" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.01694915254237288" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.01694915254237288" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0847457627118644" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.01694915254237288" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.5932203389830508" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.05084745762711865" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.01694915254237288" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.01694915254237288" reward="-0.005142291732181249"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0017953321364452424" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09156193895870736" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.005385996409335727" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.005385996409335727" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.00718132854578097" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.005385996409335727" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.008976660682226212" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.0017953321364452424" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Behind" probability="0.0017953321364452424" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.04308797127468582" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.01436265709156194" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.0017953321364452424" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.6229802513464991" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.00718132854578097" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.118491921005386" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.003590664272890485" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.003590664272890485" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005385996409335727" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.005385996409335727" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.03231597845601436" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.012567324955116697" reward="0.002889658407233934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.12903225806451613" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.03225806451612903" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/At/Behind" probability="0.03225806451612903" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.0967741935483871" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.03225806451612903" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Behind" probability="0.03225806451612903" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5483870967741935" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.06451612903225806" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.03225806451612903" reward="-0.005310454078930238"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.4166666666666667" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.19444444444444445" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1111111111111111" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.027777777777777776" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.027777777777777776" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.027777777777777776" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.1388888888888889" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.027777777777777776" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.Corner.Theirs" probability="0.027777777777777776" reward="0.004158498472361535"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.09375" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03125" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09375" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.53125" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.125" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.0625" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.0625" reward="-0.0023849365782789107"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.06862745098039216" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.004901960784313725" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.06372549019607843" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.004901960784313725" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.004901960784313725" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.029411764705882353" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.004901960784313725" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0784313725490196" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.04411764705882353" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0392156862745098" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.06372549019607843" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.00980392156862745" reward="-0.001396232636512243"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.03333333333333333" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.03333333333333333" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5666666666666667" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.03333333333333333" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.06666666666666667" reward="-0.0044278387793587805"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.03333333333333333" reward="-0.0044278387793587805"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.019230769230769232" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.038461538461538464" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.4230769230769231" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.028846153846153848" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.009615384615384616" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.22115384615384615" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.21153846153846154" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.009615384615384616" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="MatchEnd" probability="0.038461538461538464" reward="0.03369951993430002"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.2236842105263158" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.19736842105263158" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.07894736842105263" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.3026315789473684" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.013157894736842105" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.013157894736842105" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.013157894736842105" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.02631578947368421" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.013157894736842105" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.10526315789473684" reward="-0.07742986013943248"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.013157894736842105" reward="-0.07742986013943248"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.015625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.021875" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.021875" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.009375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.04375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.0875" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.009375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.015625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Behind" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.04375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Defence/Far/Ahead" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.009375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.05625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.0125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.01875" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.1375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.0125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.05625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.009375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.015625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.10625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.009375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.059375" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.025" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.021875" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.025" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.00625" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.021875" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.0125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.003125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.0125" reward="0.058013264218150284"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.022727272727272728" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.005681818181818182" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.022727272727272728" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.008522727272727272" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.028409090909090908" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.06534090909090909" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.014204545454545454" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.1278409090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.07386363636363637" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.008522727272727272" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Side" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.022727272727272728" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.005681818181818182" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.04261363636363636" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.008522727272727272" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.011363636363636364" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.04261363636363636" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.002840909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.011363636363636364" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.11363636363636363" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.005681818181818182" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.005681818181818182" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.048295454545454544" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.011363636363636364" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.056818181818181816" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.07386363636363637" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.03409090909090909" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.017045454545454544" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.011363636363636364" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.05965909090909091" reward="-0.08752505523198086"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.011363636363636364" reward="-0.08752505523198086"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Side" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.0377906976744186" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.01744186046511628" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.37790697674418605" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.09011627906976744" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.00872093023255814" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Opponent/Defence/At/Side" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Behind" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.06976744186046512" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Side" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.01744186046511628" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.020348837209302327" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.020348837209302327" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.00872093023255814" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.00872093023255814" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.0029069767441860465" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.005813953488372093" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.061046511627906974" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.055232558139534885" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.07267441860465117" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.023255813953488372" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.011627906976744186" reward="0.04360526635566316"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.01875" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.01875" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Behind" probability="0.00625" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.275" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0375" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.01875" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.00625" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.00625" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Side" probability="0.0125" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.0125" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.06875" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.0375" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.0375" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.09375" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.1" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.1375" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.025" reward="-0.03621055517585925"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="MatchEnd" probability="0.025" reward="-0.03621055517585925"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.030952380952380953" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.01904761904761905" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.02142857142857143" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.04285714285714286" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.009523809523809525" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.06666666666666667" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.02619047619047619" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.007142857142857143" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.02142857142857143" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.047619047619047616" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.007142857142857143" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Attack/Near/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Defence/At/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03571428571428571" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.07857142857142857" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.02619047619047619" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.09285714285714286" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.007142857142857143" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.01904761904761905" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.009523809523809525" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Behind" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.07380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.009523809523809525" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.014285714285714285" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.004761904761904762" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Side" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.002380952380952381" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.05714285714285714" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.04285714285714286" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.030952380952380953" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.016666666666666666" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.009523809523809525" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.009523809523809525" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.016666666666666666" reward="0.06235491374317239"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.0420353982300885" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.00663716814159292" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.01327433628318584" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.046460176991150445" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.048672566371681415" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.011061946902654867" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.07300884955752213" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.03761061946902655" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.01991150442477876" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.017699115044247787" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.008849557522123894" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.00663716814159292" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Behind" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.011061946902654867" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.13274336283185842" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.008849557522123894" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.004424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.008849557522123894" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.0022123893805309734" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.02654867256637168" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.008849557522123894" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.04424778761061947" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.09734513274336283" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.13274336283185842" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.09955752212389381" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.008849557522123894" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.008849557522123894" reward="-0.040983953822291724"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.017699115044247787" reward="-0.040983953822291724"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.010416666666666666" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.052083333333333336" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.041666666666666664" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.010416666666666666" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Far/Behind" probability="0.010416666666666666" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.0625" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.3333333333333333" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.03125" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.09375" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.08333333333333333" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.125" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.14583333333333334" reward="0.02444232164401501"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03125" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.005208333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.015625" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.07291666666666667" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.026041666666666668" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.005208333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.005208333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.010416666666666666" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.005208333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/Near/Ahead" probability="0.005208333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.005208333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.020833333333333332" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.10416666666666667" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.14583333333333334" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.3958333333333333" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.020833333333333332" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.020833333333333332" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.020833333333333332" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.DroppedBall" probability="0.020833333333333332" reward="-0.03777410525986633"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="MatchEnd" probability="0.020833333333333332" reward="-0.03777410525986633"/>
</coulomb-mdp>
