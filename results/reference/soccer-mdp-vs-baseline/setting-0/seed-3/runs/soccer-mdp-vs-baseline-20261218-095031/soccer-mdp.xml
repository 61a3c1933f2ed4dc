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
  <state name="Teammate/Attack/At/Ahead"/>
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
  <state name="Teammate/Defence/Mid/Behind" terminal="true"/>
  <state name="Teammate/Defence/Far/Ahead"/>
  <state name="Teammate/Defence/Far/Side" terminal="true"/>
  <state name="Teammate/Defence/Far/Behind" terminal="true"/>
  <state name="Teammate/Midfield/At/Ahead"/>
  <state name="Teammate/Midfield/At/Side"/>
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
  <state name="Loose/Defence/Mid/Side" terminal="true"/>
  <state name="Loose/Defence/Mid/Behind" terminal="true"/>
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
  <state name="Stoppage.Penalty.Theirs"/>
  <state name="Stoppage.DroppedBall"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.7058823529411765" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.024509803921568627" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.0196078431372549" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.004901960784313725" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.029411764705882353" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.17647058823529413" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.014705882352941176" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.004901960784313725" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.004901960784313725" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.004901960784313725" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.004901960784313725" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.004901960784313725" reward="0.0018531355541184815"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8" reward="-0.0003430309943781569"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.2" reward="-0.0003430309943781569"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.6842105263157895" reward="-0.00502645455091957"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.05263157894736842" reward="-0.00502645455091957"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.15789473684210525" reward="-0.00502645455091957"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.05263157894736842" reward="-0.00502645455091957"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="MatchEnd" probability="0.05263157894736842" reward="-0.00502645455091957"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.9" reward="-0.0070248689558329"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.1" reward="-0.0070248689558329"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6684491978609626" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.0213903743315508" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.08021390374331551" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.03208556149732621" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.18716577540106952" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.0053475935828877" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.Penalty.Theirs" probability="0.0053475935828877" reward="4.4780155423555416e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.764344262295082" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.005122950819672131" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.040983606557377046" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0020491803278688526" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.03278688524590164" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0010245901639344263" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.1362704918032787" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.0010245901639344263" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.KickOff.Theirs" probability="0.0020491803278688526" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.005122950819672131" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.0030737704918032786" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.GoalKick.Ours" probability="0.0010245901639344263" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.0030737704918032786" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.0020491803278688526" reward="-0.0006157301768032554"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7708333333333334" reward="-0.0023650726674493195"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.020833333333333332" reward="-0.0023650726674493195"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.0625" reward="-0.0023650726674493195"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.0625" reward="-0.0023650726674493195"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.0023650726674493195"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.6833333333333333" reward="-0.004838691774295897"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.03333333333333333" reward="-0.004838691774295897"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.004838691774295897"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.15" reward="-0.004838691774295897"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.03333333333333333" reward="-0.004838691774295897"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.016666666666666666" reward="-0.004838691774295897"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.Corner.Theirs" probability="0.016666666666666666" reward="-0.004838691774295897"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.01098901098901099" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.008791208791208791" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7120879120879121" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.002197802197802198" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.02197802197802198" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.002197802197802198" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.035164835164835165" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.002197802197802198" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.004395604395604396" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.17802197802197803" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.KickOff.Theirs" probability="0.002197802197802198" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.004395604395604396" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.008791208791208791" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.006593406593406593" reward="0.0005690096957182524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.8333333333333334" reward="-0.0028628803727256797"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.16666666666666666" reward="-0.0028628803727256797"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.009900990099009901" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.019801980198019802" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7326732673267327" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.04950495049504951" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.0594059405940594" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.009900990099009901" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.009900990099009901" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.09900990099009901" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.009900990099009901" reward="-0.000603002638787757"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.027777777777777776" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.013888888888888888" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6527777777777778" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.027777777777777776" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Side" probability="0.013888888888888888" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.125" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.013888888888888888" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Ours" probability="0.027777777777777776" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.08333333333333333" reward="-0.0020643878150937594"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.013888888888888888" reward="-0.0020643878150937594"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.23076923076923078" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.15384615384615385" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.07692307692307693" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.07692307692307693" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Opponent/Attack/At/Side" probability="0.07692307692307693" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.15384615384615385" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.07692307692307693" reward="-0.00028465922755224293"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.5384615384615384" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.02564102564102564" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.23076923076923078" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.10256410256410256" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02564102564102564" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.02564102564102564" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02564102564102564" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.02564102564102564" reward="0.0019124791575122297"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.4" reward="0.0011139791820282525"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.1" reward="0.0011139791820282525"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5" reward="0.0011139791820282525"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.09090909090909091" reward="0.00042703988617410636"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.6363636363636364" reward="0.00042703988617410636"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Far/Ahead" probability="0.09090909090909091" reward="0.00042703988617410636"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.09090909090909091" reward="0.00042703988617410636"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.09090909090909091" reward="0.00042703988617410636"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.017543859649122806" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6081871345029239" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.005847953216374269" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.017543859649122806" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.005847953216374269" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04678362573099415" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.005847953216374269" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.21052631578947367" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.005847953216374269" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.017543859649122806" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.005847953216374269" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.017543859649122806" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.011695906432748537" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.017543859649122806" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.005847953216374269" reward="0.0029465661528521184"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.5" reward="0.0017443820346313874"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.14285714285714285" reward="0.0017443820346313874"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.2857142857142857" reward="0.0017443820346313874"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.07142857142857142" reward="0.0017443820346313874"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.09523809523809523" reward="-0.001193661596830149"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.5238095238095238" reward="-0.001193661596830149"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.19047619047619047" reward="-0.001193661596830149"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.14285714285714285" reward="-0.001193661596830149"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.047619047619047616" reward="-0.001193661596830149"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.37333333333333335" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.32" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.13333333333333333" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.013333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.013333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.013333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.05333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.013333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.013333333333333334" reward="-0.00032102741838413765"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.3333333333333333" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.16666666666666666" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.09523809523809523" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.14285714285714285" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09523809523809523" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="MatchEnd" probability="0.023809523809523808" reward="0.002458707722249569"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.23333333333333334" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Behind" probability="0.03333333333333333" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.16666666666666666" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.36666666666666664" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.03333333333333333" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Loose/Defence/At/Side" probability="0.06666666666666667" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.03333333333333333" reward="-0.0009146036340472173"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.043478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.043478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.13043478260869565" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.43478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.17391304347826086" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.043478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Side" probability="0.043478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.043478260869565216" reward="0.0004686353840347702"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.125" reward="-0.006307088935901718"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.625" reward="-0.006307088935901718"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.0625" reward="-0.006307088935901718"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0625" reward="-0.006307088935901718"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.125" reward="-0.006307088935901718"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.02786377708978328" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.009287925696594427" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3931888544891641" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.10526315789473684" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.006191950464396285" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3157894736842105" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.009287925696594427" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.04024767801857585" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02476780185758514" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.006191950464396285" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.02786377708978328" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.006191950464396285" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Penalty.Theirs" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.0030959752321981426" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.006191950464396285" reward="0.00044791496578885557"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.6956521739130435" reward="-0.0048050903916640976"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.17391304347826086" reward="-0.0048050903916640976"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.08695652173913043" reward="-0.0048050903916640976"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.043478260869565216" reward="-0.0048050903916640976"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.009345794392523364" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2897196261682243" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.27102803738317754" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.018691588785046728" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.19626168224299065" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.08411214953271028" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.028037383177570093" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.009345794392523364" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.037383177570093455" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.009345794392523364" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.009345794392523364" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.018691588785046728" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.009345794392523364" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.Penalty.Theirs" probability="0.009345794392523364" reward="-0.0026032598193575073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.13286713286713286" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6573426573426573" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.013986013986013986" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Behind" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.02097902097902098" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Side" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.013986013986013986" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.027972027972027972" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.02097902097902098" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.06293706293706294" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.006993006993006993" reward="0.001093620022220971"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.05405405405405406" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.8243243243243243" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.013513513513513514" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.02702702702702703" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.05405405405405406" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.013513513513513514" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.DroppedBall" probability="0.013513513513513514" reward="-0.0016962664187470378"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.018315018315018316" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.003663003663003663" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7545787545787546" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.02197802197802198" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.003663003663003663" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02564102564102564" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.014652014652014652" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.007326007326007326" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.014652014652014652" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.01098901098901099" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.018315018315018316" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.003663003663003663" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.007326007326007326" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0695970695970696" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.01098901098901099" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.01098901098901099" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.003663003663003663" reward="-0.0002912564688480079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.014104372355430184" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.0014104372355430183" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8194640338504936" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.005641748942172073" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.03244005641748942" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Side" probability="0.0014104372355430183" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05218617771509168" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0007052186177715092" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.0014104372355430183" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.028208744710860368" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.003526093088857546" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.00846262341325811" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.0014104372355430183" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.0021156558533145277" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.009167842031029619" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.006346967559943582" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.004231311706629055" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Theirs" probability="0.0021156558533145277" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.Penalty.Theirs" probability="0.0007052186177715092" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.003526093088857546" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0014104372355430183" reward="9.159167208554333e-05"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.047058823529411764" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.011764705882352941" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.011764705882352941" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.5176470588235295" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.27058823529411763" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.047058823529411764" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.03529411764705882" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.03529411764705882" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.023529411764705882" reward="0.0034097755771391285"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0684931506849315" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6073059360730594" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0045662100456621" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.0091324200913242" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.182648401826484" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.0547945205479452" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.0273972602739726" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0182648401826484" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.0091324200913242" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0136986301369863" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.0045662100456621" reward="0.0014308826958484245"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.18032786885245902" reward="-0.0024095491939381242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7049180327868853" reward="-0.0024095491939381242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.11475409836065574" reward="-0.0024095491939381242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.040498442367601244" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7414330218068536" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.003115264797507788" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.018691588785046728" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.003115264797507788" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.14953271028037382" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.018691588785046728" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.003115264797507788" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.003115264797507788" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.003115264797507788" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.01557632398753894" reward="0.0014084605661820538"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02564102564102564" reward="0.0004460500663964277"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6153846153846154" reward="0.0004460500663964277"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.038461538461538464" reward="0.0004460500663964277"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.23076923076923078" reward="0.0004460500663964277"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.038461538461538464" reward="0.0004460500663964277"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.05128205128205128" reward="0.0004460500663964277"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.1" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.13333333333333333" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.03333333333333333" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.23333333333333334" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16666666666666666" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.23333333333333334" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.03333333333333333" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.03333333333333333" reward="-0.006467830525673885"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.29411764705882354" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.23529411764705882" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.11764705882352941" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.11764705882352941" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.11764705882352941" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.058823529411764705" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.058823529411764705" reward="-0.0002322963551905463"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.16666666666666666" reward="-0.00908204678698992"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.08333333333333333" reward="-0.00908204678698992"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.5" reward="-0.00908204678698992"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.16666666666666666" reward="-0.00908204678698992"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.08333333333333333" reward="-0.00908204678698992"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07692307692307693" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.38461538461538464" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.15384615384615385" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.15384615384615385" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="0.00030588324612684537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.07692307692307693" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.15384615384615385" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.07692307692307693" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.3076923076923077" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.23076923076923078" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="0.0007259785784207576"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.011695906432748537" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.011695906432748537" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.017543859649122806" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.011695906432748537" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.029239766081871343" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.023391812865497075" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3567251461988304" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.07017543859649122" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.32748538011695905" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.011695906432748537" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.005847953216374269" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.005847953216374269" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.005847953216374269" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.07602339181286549" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.005847953216374269" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.017543859649122806" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.011695906432748537" reward="0.0020536770994433046"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.029411764705882353" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.014705882352941176" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.04411764705882353" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Side" probability="0.014705882352941176" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.47058823529411764" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.08823529411764706" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.23529411764705882" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.07352941176470588" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.014705882352941176" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.014705882352941176" reward="0.0014317213096004392"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.018867924528301886" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.05660377358490566" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.018867924528301886" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.16981132075471697" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.20754716981132076" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.018867924528301886" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3584905660377358" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.05660377358490566" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Opponent/Midfield/Near/Side" probability="0.03773584905660377" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.03773584905660377" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.018867924528301886" reward="-0.003464169823616902"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.015625" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.078125" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.078125" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.0625" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.578125" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.015625" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.015625" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03125" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.015625" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.046875" reward="-0.0001636527293444159"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.01217391304347826" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.01217391304347826" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.043478260869565216" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.12869565217391304" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.10608695652173913" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.01565217391304348" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.5269565217391304" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.008695652173913044" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.01391304347826087" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0052173913043478265" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.08869565217391304" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.0034782608695652175" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.0034782608695652175" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.01217391304347826" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Theirs" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.DroppedBall" probability="0.0017391304347826088" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.0034782608695652175" reward="0.0002448663717336684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.00684931506849315" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.017123287671232876" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.010273972602739725" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8321917808219178" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.00684931506849315" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.04794520547945205" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03424657534246575" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.003424657534246575" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.003424657534246575" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03424657534246575" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.003424657534246575" reward="0.00038804045514679507"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.034482758620689655" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.06896551724137931" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.06896551724137931" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.6206896551724138" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.06896551724137931" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.034482758620689655" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.06896551724137931" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.034482758620689655" reward="0.0002157666436895737"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.4857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.17142857142857143" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.14285714285714285" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02857142857142857" reward="0.00687068255127421"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1" reward="-0.0011580393081116612"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.9" reward="-0.0011580393081116612"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.25" reward="-3.867811646716414e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.21428571428571427" reward="-3.867811646716414e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.42857142857142855" reward="-3.867811646716414e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.07142857142857142" reward="-3.867811646716414e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.03571428571428571" reward="-3.867811646716414e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.005681818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.011363636363636364" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.011363636363636364" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07954545454545454" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.005681818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.7556818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.005681818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0625" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.017045454545454544" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005681818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.017045454545454544" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.005681818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.005681818181818182" reward="0.0007328428033431451"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.011363636363636364" reward="0.0007328428033431451"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.42857142857142855" reward="-0.014473535420331335"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07142857142857142" reward="-0.014473535420331335"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.03571428571428571" reward="-0.014473535420331335"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.21428571428571427" reward="-0.014473535420331335"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.03571428571428571" reward="-0.014473535420331335"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.21428571428571427" reward="-0.014473535420331335"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.25" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.0625" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.0625" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.0625" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.375" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.0625" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.125" reward="0.000651932707773664"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.3" reward="-0.002158517013670283"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.25" reward="-0.002158517013670283"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.4" reward="-0.002158517013670283"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.05" reward="-0.002158517013670283"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3472222222222222" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.05555555555555555" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.013888888888888888" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.013888888888888888" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.013888888888888888" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.20833333333333334" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.041666666666666664" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09722222222222222" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.027777777777777776" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.041666666666666664" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.013888888888888888" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.013888888888888888" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.05555555555555555" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.05555555555555555" reward="0.005544114792617339"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.13636363636363635" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.045454545454545456" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.18181818181818182" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.09090909090909091" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.18181818181818182" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09090909090909091" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.045454545454545456" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.045454545454545456" reward="0.0030329772033690773"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.018691588785046728" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.04672897196261682" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.037383177570093455" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.35514018691588783" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04672897196261682" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.028037383177570093" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.102803738317757" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.018691588785046728" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.028037383177570093" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.018691588785046728" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.018691588785046728" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.018691588785046728" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.037383177570093455" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.06542056074766354" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.018691588785046728" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.037383177570093455" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.009345794392523364" reward="0.017674874705669228"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.13793103448275862" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.06896551724137931" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.10344827586206896" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.06896551724137931" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.06896551724137931" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.06896551724137931" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.034482758620689655" reward="0.026697761268624588"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.09090909090909091" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.18181818181818182" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.09090909090909091" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.18181818181818182" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.09090909090909091" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.09090909090909091" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.18181818181818182" reward="-0.012566060905544341"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Behind" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.051470588235294115" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.11764705882352941" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.0661764705882353" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.022058823529411766" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.39705882352941174" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.07352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.014705882352941176" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.029411764705882353" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.022058823529411766" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.014705882352941176" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.07352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.014705882352941176" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.007352941176470588" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.022058823529411766" reward="0.009316663419694688"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12871287128712872" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06930693069306931" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.019801980198019802" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.44554455445544555" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.09900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0297029702970297" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.019801980198019802" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.009900990099009901" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.04950495049504951" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.0297029702970297" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0297029702970297" reward="0.008718867079737994"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/At/Side" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.42857142857142855" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.07142857142857142" reward="-0.011810000267064736"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.0425531914893617" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2553191489361702" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.2553191489361702" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Behind" probability="0.02127659574468085" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0425531914893617" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.06382978723404255" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0425531914893617" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0425531914893617" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0425531914893617" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.19148936170212766" reward="-0.012405646376361264"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.10344827586206896" reward="0.0024276729005344357"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.034482758620689655" reward="0.0024276729005344357"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.034482758620689655" reward="0.0024276729005344357"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.6206896551724138" reward="0.0024276729005344357"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.034482758620689655" reward="0.0024276729005344357"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.034482758620689655" reward="0.0024276729005344357"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.13793103448275862" reward="0.0024276729005344357"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.6" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.05925925925925926" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.007407407407407408" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.1259259259259259" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.1037037037037037" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.007407407407407408" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.007407407407407408" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.007407407407407408" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.044444444444444446" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.037037037037037035" reward="-0.001801436589662704"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.13043478260869565" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.043478260869565216" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.4782608695652174" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.2826086956521739" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.021739130434782608" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.021739130434782608" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.021739130434782608" reward="0.0041636962019779376"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.20903954802259886" reward="0.006597316292396794"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.022598870056497175" reward="0.006597316292396794"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.4067796610169492" reward="0.006597316292396794"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.3502824858757062" reward="0.006597316292396794"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.005649717514124294" reward="0.006597316292396794"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.005649717514124294" reward="0.006597316292396794"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.09352517985611511" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.10071942446043165" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6258992805755396" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.04316546762589928" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.007194244604316547" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.007194244604316547" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.050359712230215826" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.02158273381294964" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.04316546762589928" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.007194244604316547" reward="0.0029767821115141294"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0024937655860349127" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.14713216957605985" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.004987531172069825" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.06982543640897755" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6084788029925187" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.022443890274314215" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.0024937655860349127" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.004987531172069825" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.004987531172069825" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.04738154613466334" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.032418952618453865" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.03740648379052369" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.00997506234413965" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.004987531172069825" reward="0.001724412780289222"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.007575757575757576" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.06818181818181818" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.09090909090909091" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6060606060606061" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.007575757575757576" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03787878787878788" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.007575757575757576" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.015151515151515152" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.022727272727272728" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.045454545454545456" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.007575757575757576" reward="-0.002009251324187134"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.06557377049180328" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.01639344262295082" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.01639344262295082" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.5737704918032787" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.04918032786885246" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.01639344262295082" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.01639344262295082" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.04918032786885246" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.03278688524590164" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.09836065573770492" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.06557377049180328" reward="-0.00215572810270695"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03225806451612903" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.5806451612903226" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.1935483870967742" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03225806451612903" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03225806451612903" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.03225806451612903" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.06451612903225806" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.Corner.Ours" probability="0.03225806451612903" reward="0.015051062284342553"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.07692307692307693" reward="-0.0131865873212179"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.07692307692307693" reward="-0.0131865873212179"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.07692307692307693" reward="-0.0131865873212179"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.6923076923076923" reward="-0.0131865873212179"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.07692307692307693" reward="-0.0131865873212179"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22641509433962265" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.18867924528301888" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Opponent/Defence/Far/Behind" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.03773584905660377" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.03773584905660377" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.03773584905660377" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.2830188679245283" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.FreeKick.Ours" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.05660377358490566" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.Corner.Ours" probability="0.018867924528301886" reward="-0.0019208280133710778"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0425531914893617" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.010638297872340425" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.05319148936170213" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.010638297872340425" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.010638297872340425" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.031914893617021274" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.7553191489361702" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.031914893617021274" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.031914893617021274" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.010638297872340425" reward="-0.0020416118023766252"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.010638297872340425" reward="-0.0020416118023766252"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.008130081300813009" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.34146341463414637" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.008130081300813009" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.06504065040650407" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.008130081300813009" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.07317073170731707" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.008130081300813009" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.23577235772357724" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.016260162601626018" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08130081300813008" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.008130081300813009" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.04065040650406504" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0975609756097561" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.008130081300813009" reward="0.0009196472787737698"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.2" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.15" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.1" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.25" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.05" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.05" reward="0.006129797407084433"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.03982300884955752" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.017699115044247787" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.07964601769911504" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.008849557522123894" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.030973451327433628" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.008849557522123894" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.03982300884955752" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.035398230088495575" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.43805309734513276" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.030973451327433628" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.01327433628318584" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.168141592920354" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.01327433628318584" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.008849557522123894" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.01327433628318584" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.004424778761061947" reward="0.004995659557531274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.13333333333333333" reward="-0.004364523941294788"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.2" reward="-0.004364523941294788"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.06666666666666667" reward="-0.004364523941294788"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.3333333333333333" reward="-0.004364523941294788"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.06666666666666667" reward="-0.004364523941294788"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.004364523941294788"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="0.004532822730748591"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.1" reward="0.004532822730748591"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.4" reward="0.004532822730748591"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.1" reward="0.004532822730748591"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.3" reward="0.004532822730748591"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.5333333333333333" reward="0.01414853452673571"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.06666666666666667" reward="0.01414853452673571"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.4" reward="0.01414853452673571"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06666666666666667" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.13333333333333333" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.24444444444444444" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.044444444444444446" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.044444444444444446" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.044444444444444446" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.022222222222222223" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.044444444444444446" reward="0.0014793587134993378"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.45454545454545453" reward="0.005448322883254125"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.36363636363636365" reward="0.005448322883254125"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.09090909090909091" reward="0.005448322883254125"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.09090909090909091" reward="0.005448322883254125"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.10975609756097561" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.024390243902439025" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06097560975609756" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.573170731707317" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.012195121951219513" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.08536585365853659" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.024390243902439025" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.024390243902439025" reward="0.0016789560812168166"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.0851063829787234" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0851063829787234" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.5957446808510638" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.0851063829787234" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.02127659574468085" reward="-0.0028230245027684522"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07881773399014778" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.014778325123152709" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.009852216748768473" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.09359605911330049" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.6206896551724138" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1330049261083744" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.009852216748768473" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0049261083743842365" reward="0.0007290528263659494"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.008797653958944282" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.10263929618768329" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.002932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.005865102639296188" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.011730205278592375" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/At/Behind" probability="0.002932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.002932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.002932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.008797653958944282" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.008797653958944282" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.06158357771260997" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.005865102639296188" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5982404692082112" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.005865102639296188" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.11436950146627566" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.002932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.005865102639296188" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.02932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.01466275659824047" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.002932551319648094" reward="0.0027371425826823214"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08823529411764706" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.058823529411764705" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.029411764705882353" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.35294117647058826" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.23529411764705882" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.20588235294117646" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.029411764705882353" reward="0.009377464233058415"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.019230769230769232" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.09615384615384616" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1346153846153846" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.5576923076923077" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.07692307692307693" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.019230769230769232" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.019230769230769232" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.038461538461538464" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.038461538461538464" reward="-0.01389785788943271"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.005714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.005714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.07428571428571429" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.011428571428571429" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.005714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.06857142857142857" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.011428571428571429" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.4857142857142857" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.005714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.005714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.005714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.022857142857142857" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.09714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.06285714285714286" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.045714285714285714" reward="-0.0053788659408516015"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.02857142857142857" reward="-0.0053788659408516015"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.017857142857142856" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.008928571428571428" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.13392857142857142" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.008928571428571428" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.42857142857142855" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.017857142857142856" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.23214285714285715" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.11607142857142858" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="MatchEnd" probability="0.03571428571428571" reward="0.03377179074422295"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.15625" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.11458333333333333" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.0625" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.010416666666666666" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.1875" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.010416666666666666" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.03125" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.03125" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.020833333333333332" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.125" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.125" reward="-0.09981827764264221"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.125" reward="-0.09981827764264221"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.013513513513513514" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Behind" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.010135135135135136" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.037162162162162164" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.10135135135135136" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.010135135135135136" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.010135135135135136" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.02027027027027027" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.04391891891891892" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.006756756756756757" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/Near/Ahead" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.010135135135135136" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.04391891891891892" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.010135135135135136" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.125" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.02027027027027027" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.013513513513513514" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.0033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.10810810810810811" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.006756756756756757" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.016891891891891893" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.033783783783783786" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.02702702702702703" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.09121621621621621" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.05067567567567568" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.030405405405405407" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.02364864864864865" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.013513513513513514" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.006756756756756757" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.030405405405405407" reward="0.08554223053596255"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.05913978494623656" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.016129032258064516" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.024193548387096774" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.008064516129032258" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.06451612903225806" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.026881720430107527" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.11290322580645161" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.06989247311827956" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.013440860215053764" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.0456989247311828" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.008064516129032258" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.013440860215053764" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.005376344086021506" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.005376344086021506" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Near/Side" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.005376344086021506" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.005376344086021506" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.005376344086021506" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Side" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Behind" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.03225806451612903" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.12365591397849462" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.002688172043010753" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.05913978494623656" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.051075268817204304" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.07526881720430108" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.053763440860215055" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.01881720430107527" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.010752688172043012" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.010752688172043012" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.021505376344086023" reward="-0.09802659351062536"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.010752688172043012" reward="-0.09802659351062536"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Side" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.019662921348314606" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.03651685393258427" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.011235955056179775" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.38202247191011235" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.056179775280898875" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.0056179775280898875" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.019662921348314606" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0056179775280898875" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Behind" probability="0.0056179775280898875" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.05898876404494382" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Side" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.014044943820224719" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.019662921348314606" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.014044943820224719" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.008426966292134831" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.011235955056179775" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.008426966292134831" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.008426966292134831" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.0056179775280898875" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.014044943820224719" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.011235955056179775" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0702247191011236" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.07865168539325842" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.0028089887640449437" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.08146067415730338" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.03089887640449438" reward="0.05073328929701235"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.007142857142857143" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.007142857142857143" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.02857142857142857" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.014285714285714285" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.40714285714285714" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.07142857142857142" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.007142857142857143" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.014285714285714285" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.06428571428571428" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.05714285714285714" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.03571428571428571" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.02857142857142857" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.007142857142857143" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.04285714285714286" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.07142857142857142" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.07857142857142857" reward="-0.0362306390235291"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="MatchEnd" probability="0.02857142857142857" reward="-0.0362306390235291"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.03888888888888889" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.030555555555555555" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.030555555555555555" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.011111111111111112" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.05" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.09166666666666666" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.027777777777777776" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.011111111111111112" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03333333333333333" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.03888888888888889" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.030555555555555555" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.03611111111111111" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.008333333333333333" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.05277777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.019444444444444445" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.019444444444444445" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.1" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.058333333333333334" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.002777777777777778" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.019444444444444445" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.005555555555555556" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.1361111111111111" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.011111111111111112" reward="0.06617853106629554"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.022" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Side" probability="0.008" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.008" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.008" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.018" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.008" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.038" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.012" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.02" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.08" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.032" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.018" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.006" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.004" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.004" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.008" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.004" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Side" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.01" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.004" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.01" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.004" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.004" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.012" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.012" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.168" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.012" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.01" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.006" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.002" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.012" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.014" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.054" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.064" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.12" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.08" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.018" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.044" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.DroppedBall" probability="0.008" reward="-0.047073800950179136"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.016" reward="-0.047073800950179136"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.038461538461538464" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.07692307692307693" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.019230769230769232" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.11538461538461539" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.09615384615384616" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.11538461538461539" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.07692307692307693" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.019230769230769232" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.019230769230769232" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.07692307692307693" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.07692307692307693" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.2692307692307692" reward="0.05179855446929977"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.015306122448979591" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.04081632653061224" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.030612244897959183" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.030612244897959183" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.00510204081632653" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.00510204081632653" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.00510204081632653" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.00510204081632653" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.00510204081632653" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.16326530612244897" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.46938775510204084" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.04081632653061224" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.DroppedBall" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="MatchEnd" probability="0.02040816326530612" reward="-0.04509774154167875"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.0625" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.1875" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.125" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.0625" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.0625" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.0625" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.0625" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.25" reward="-0.32466887383867704"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.125" reward="-0.32466887383867704"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Me/Defence/At/Ahead" probability="0.16666666666666666" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/At/Side" probability="0.041666666666666664" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.16666666666666666" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.125" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Defence/Far/Behind" probability="0.125" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.041666666666666664" reward="-0.023011808425836056"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.16666666666666666" reward="-0.023011808425836056"/>
</coulomb-mdp>
