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
  <state name="Loose/Attack/Mid/Behind"/>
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
  <state name="Loose/Midfield/Near/Behind" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6986301369863014" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.0136986301369863" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.0319634703196347" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.0045662100456621" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.0182648401826484" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.0091324200913242" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.1872146118721461" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.0091324200913242" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.0045662100456621" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.0136986301369863" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.0045662100456621" reward="0.0027653821401295905"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.Penalty.Ours" probability="0.0045662100456621" reward="0.0027653821401295905"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6826086956521739" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.013043478260869565" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.06086956521739131" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.013043478260869565" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.043478260869565216" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.16956521739130434" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.008695652173913044" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.004347826086956522" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.DroppedBall" probability="0.004347826086956522" reward="0.0006693089496225595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8103448275862069" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.007662835249042145" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.03639846743295019" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0038314176245210726" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.028735632183908046" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0019157088122605363" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.10440613026819924" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/Near/Ahead" probability="0.0019157088122605363" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.0009578544061302681" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.KickOff.Theirs" probability="0.0009578544061302681" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.0009578544061302681" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.0009578544061302681" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.0009578544061302681" reward="-0.0006138636459478487"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7872340425531915" reward="-0.0017249719420514215"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.06382978723404255" reward="-0.0017249719420514215"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.10638297872340426" reward="-0.0017249719420514215"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.02127659574468085" reward="-0.0017249719420514215"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.02127659574468085" reward="-0.0017249719420514215"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7910447761194029" reward="-0.0017755777967651631"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.014925373134328358" reward="-0.0017755777967651631"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.05970149253731343" reward="-0.0017755777967651631"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.029850746268656716" reward="-0.0017755777967651631"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.07462686567164178" reward="-0.0017755777967651631"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.Corner.Theirs" probability="0.014925373134328358" reward="-0.0017755777967651631"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.DroppedBall" probability="0.014925373134328358" reward="-0.0017755777967651631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.01348314606741573" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.015730337078651686" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7280898876404495" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.033707865168539325" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.0022471910112359553" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.024719101123595506" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.006741573033707865" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.0044943820224719105" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.15280898876404495" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Side" probability="0.0044943820224719105" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.008988764044943821" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.0022471910112359553" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.0022471910112359553" reward="-4.986393286477001e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.05555555555555555" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.6111111111111112" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.05555555555555555" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.1111111111111111" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.05555555555555555" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.05555555555555555" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.ThrowIn.Theirs" probability="0.05555555555555555" reward="-0.0011538373860580154"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.02702702702702703" reward="-0.00217143790242954"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7837837837837838" reward="-0.00217143790242954"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.05405405405405406" reward="-0.00217143790242954"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.05405405405405406" reward="-0.00217143790242954"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.02702702702702703" reward="-0.00217143790242954"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.05405405405405406" reward="-0.00217143790242954"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.01818181818181818" reward="0.0006901648028612668"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6727272727272727" reward="0.0006901648028612668"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.03636363636363636" reward="0.0006901648028612668"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.10909090909090909" reward="0.0006901648028612668"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.03636363636363636" reward="0.0006901648028612668"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Side" probability="0.01818181818181818" reward="0.0006901648028612668"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.10909090909090909" reward="0.0006901648028612668"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2857142857142857" reward="0.006612711600795487"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.19047619047619047" reward="0.006612711600795487"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09523809523809523" reward="0.006612711600795487"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.047619047619047616" reward="0.006612711600795487"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.3333333333333333" reward="0.006612711600795487"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.047619047619047616" reward="0.006612711600795487"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.018691588785046728" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5981308411214953" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.037383177570093455" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04672897196261682" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.009345794392523364" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.009345794392523364" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.18691588785046728" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.009345794392523364" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.009345794392523364" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.009345794392523364" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.037383177570093455" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.028037383177570093" reward="-0.00047205414183124295"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.75" reward="-0.01239717880405608"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0625" reward="-0.01239717880405608"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.0625" reward="-0.01239717880405608"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0625" reward="-0.01239717880405608"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0625" reward="-0.01239717880405608"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.575" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.1" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.125" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.075" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.025" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.025" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.025" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.05" reward="-2.9154337310172357e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.17647058823529413" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.0784313725490196" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.11764705882352941" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.35294117647058826" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09803921568627451" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.0196078431372549" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.058823529411764705" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.0196078431372549" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.058823529411764705" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0196078431372549" reward="-0.0005845917939067003"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.2857142857142857" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.07142857142857142" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.10714285714285714" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.07142857142857142" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.21428571428571427" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.03571428571428571" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.03571428571428571" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.03571428571428571" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.03571428571428571" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Opponent/Defence/At/Side" probability="0.03571428571428571" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Loose/Defence/At/Side" probability="0.07142857142857142" reward="-0.00390946232867802"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.07692307692307693" reward="-6.472939006824761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.07692307692307693" reward="-6.472939006824761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.6538461538461539" reward="-6.472939006824761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.038461538461538464" reward="-6.472939006824761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.11538461538461539" reward="-6.472939006824761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.038461538461538464" reward="-6.472939006824761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.04918032786885246" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.06557377049180328" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.04918032786885246" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Behind" probability="0.01639344262295082" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.6229508196721312" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.08196721311475409" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.03278688524590164" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.01639344262295082" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.03278688524590164" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.01639344262295082" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.01639344262295082" reward="-0.000249420420292923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.0022123893805309734" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.05530973451327434" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.008849557522123894" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4911504424778761" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.06637168141592921" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.00663716814159292" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3008849557522124" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.00663716814159292" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.011061946902654867" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.004424778761061947" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.015486725663716814" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.004424778761061947" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.01327433628318584" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0022123893805309734" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0022123893805309734" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.GoalKick.Ours" probability="0.00663716814159292" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.0022123893805309734" reward="-0.0007693199494913903"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.02857142857142857" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.009523809523809525" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.5714285714285714" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.0761904761904762" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.26666666666666666" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.01904761904761905" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.009523809523809525" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.01904761904761905" reward="-0.0014672020226503568"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.045454545454545456" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.045454545454545456" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.045454545454545456" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.3181818181818182" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.2727272727272727" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.09090909090909091" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.13636363636363635" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="GotoBall" to="Loose/Defence/Near/Side" probability="0.045454545454545456" reward="3.9212342879256275e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.009259259259259259" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.32407407407407407" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.32407407407407407" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.1574074074074074" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.06481481481481481" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.027777777777777776" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.009259259259259259" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.009259259259259259" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.009259259259259259" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.027777777777777776" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.GoalKick.Ours" probability="0.037037037037037035" reward="-0.0013526360869325624"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.19361702127659575" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.01702127659574468" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6382978723404256" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.019148936170212766" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.019148936170212766" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.01276595744680851" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.02127659574468085" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.002127659574468085" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.002127659574468085" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.03829787234042553" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.010638297872340425" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.002127659574468085" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.014893617021276596" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Ours" probability="0.00425531914893617" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.002127659574468085" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.002127659574468085" reward="0.00024342731760860922"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.008403361344537815" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.2689075630252101" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.008403361344537815" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.008403361344537815" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6302521008403361" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.008403361344537815" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.01680672268907563" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.01680672268907563" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.008403361344537815" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.01680672268907563" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.008403361344537815" reward="0.0007935454884714045"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02795425667090216" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.005082592121982211" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8538754764930114" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0025412960609911056" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.026683608640406607" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0025412960609911056" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02795425667090216" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.0012706480304955528" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0012706480304955528" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.029224904701397714" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0038119440914866584" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.010165184243964422" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0038119440914866584" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.0025412960609911056" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.0012706480304955528" reward="-2.951962424048831e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.057971014492753624" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.6956521739130435" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.014492753623188406" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.014492753623188406" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.08695652173913043" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.014492753623188406" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.028985507246376812" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.028985507246376812" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.014492753623188406" reward="-0.0029652362717388766"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.04054054054054054" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.04054054054054054" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.013513513513513514" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.4594594594594595" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.28378378378378377" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.013513513513513514" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04054054054054054" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.013513513513513514" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.04054054054054054" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.013513513513513514" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.013513513513513514" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.GoalKick.Ours" probability="0.02702702702702703" reward="0.003526237345280851"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.07692307692307693" reward="0.0017675606147391106"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.7692307692307693" reward="0.0017675606147391106"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.07692307692307693" reward="0.0017675606147391106"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.07692307692307693" reward="0.0017675606147391106"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.09523809523809523" reward="0.001663249824658137"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.5714285714285714" reward="0.001663249824658137"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="0.001663249824658137"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.09523809523809523" reward="0.001663249824658137"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.047619047619047616" reward="0.001663249824658137"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.047619047619047616" reward="0.001663249824658137"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03597122302158273" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.762589928057554" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.007194244604316547" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0035971223021582736" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.11510791366906475" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.05755395683453238" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.007194244604316547" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.01079136690647482" reward="8.256068323684271e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0223463687150838" reward="0.0007601132463396343"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.776536312849162" reward="0.0007601132463396343"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.01675977653631285" reward="0.0007601132463396343"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.16201117318435754" reward="0.0007601132463396343"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0111731843575419" reward="0.0007601132463396343"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.0111731843575419" reward="0.0007601132463396343"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.2926829268292683" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.04878048780487805" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.1951219512195122" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.04878048780487805" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.17073170731707318" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0975609756097561" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.024390243902439025" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.04878048780487805" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.04878048780487805" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.024390243902439025" reward="-0.000613935338020568"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.05555555555555555" reward="0.00013632961133390147"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.2222222222222222" reward="0.00013632961133390147"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2777777777777778" reward="0.00013632961133390147"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16666666666666666" reward="0.00013632961133390147"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.2777777777777778" reward="0.00013632961133390147"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.006097560975609756" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.024390243902439025" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.012195121951219513" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.024390243902439025" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.024390243902439025" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3597560975609756" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06707317073170732" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.006097560975609756" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3170731707317073" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.08536585365853659" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.006097560975609756" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.018292682926829267" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.012195121951219513" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.012195121951219513" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.012195121951219513" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.006097560975609756" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.006097560975609756" reward="0.00044962078464439175"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.05405405405405406" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.21621621621621623" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16216216216216217" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.24324324324324326" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.13513513513513514" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02702702702702703" reward="0.005540120173397243"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.023255813953488372" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.03488372093023256" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.06976744186046512" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.7441860465116279" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.023255813953488372" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.011627906976744186" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.011627906976744186" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05813953488372093" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.011627906976744186" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.011627906976744186" reward="-0.00507143937169438"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.03048780487804878" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.04878048780487805" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.012195121951219513" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.10365853658536585" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.024390243902439025" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6402439024390244" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.012195121951219513" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.012195121951219513" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.08536585365853659" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.006097560975609756" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.006097560975609756" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.018292682926829267" reward="-0.0010163791328085903"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0023094688221709007" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0011547344110854503" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004618937644341801" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.005773672055427252" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.859122401847575" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.009237875288683603" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03810623556581986" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0011547344110854503" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.06466512702078522" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0023094688221709007" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.003464203233256351" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0023094688221709007" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0023094688221709007" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0011547344110854503" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.0023094688221709007" reward="-0.0005656779563268038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.009345794392523364" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8411214953271028" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.02336448598130841" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.004672897196261682" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.009345794392523364" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.07476635514018691" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.004672897196261682" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.03271028037383177" reward="0.0011775933977886963"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.02564102564102564" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02564102564102564" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.717948717948718" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.10256410256410256" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05128205128205128" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.02564102564102564" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02564102564102564" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.02564102564102564" reward="-0.0007128365277027203"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0625" reward="-0.0011610340957428115"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.875" reward="-0.0011610340957428115"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.0625" reward="-0.0011610340957428115"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.8571428571428571" reward="0.0011953271021676469"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.07142857142857142" reward="0.0011953271021676469"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.07142857142857142" reward="0.0011953271021676469"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.0033333333333333335" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0033333333333333335" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0033333333333333335" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0033333333333333335" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8566666666666667" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.006666666666666667" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.04666666666666667" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0033333333333333335" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.01" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.01" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.0033333333333333335" reward="0.00021480622371166167"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.016666666666666666" reward="-0.0015147633131428152"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05" reward="-0.0015147633131428152"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.9" reward="-0.0015147633131428152"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.016666666666666666" reward="-0.0015147633131428152"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.016666666666666666" reward="-0.0015147633131428152"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5384615384615384" reward="-0.00377970391772388"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.038461538461538464" reward="-0.00377970391772388"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.15384615384615385" reward="-0.00377970391772388"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.19230769230769232" reward="-0.00377970391772388"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.07692307692307693" reward="-0.00377970391772388"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.1" reward="9.627885706367118e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.2" reward="9.627885706367118e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Side" probability="0.1" reward="9.627885706367118e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.1" reward="9.627885706367118e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.4" reward="9.627885706367118e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.1" reward="9.627885706367118e-05"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.3333333333333333" reward="-0.001752430430024579"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6666666666666666" reward="-0.001752430430024579"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.34615384615384615" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.01282051282051282" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.02564102564102564" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.01282051282051282" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.02564102564102564" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.01282051282051282" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.2564102564102564" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.1794871794871795" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.02564102564102564" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.01282051282051282" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.01282051282051282" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0641025641025641" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.01282051282051282" reward="0.01719985930644899"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.12" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.08" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.24" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.08" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.08" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.08" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.04" reward="-0.0028420087871706915"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.0457516339869281" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.026143790849673203" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.013071895424836602" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Behind" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0457516339869281" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.058823529411764705" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.47058823529411764" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.026143790849673203" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08496732026143791" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.013071895424836602" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.013071895424836602" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.013071895424836602" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.013071895424836602" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.08496732026143791" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.013071895424836602" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Penalty.Ours" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.DroppedBall" probability="0.006535947712418301" reward="0.014463132326762568"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.07692307692307693" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.07692307692307693" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.3076923076923077" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.15384615384615385" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.07692307692307693" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.15384615384615385" reward="0.0012150539258374928"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.025" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.025" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.275" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.125" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.05" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.05" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.125" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.025" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.075" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.05" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.025" reward="-0.014528261862980374"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.1" reward="0.0842052746838313"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.1" reward="0.0842052746838313"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.5" reward="0.0842052746838313"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.1" reward="0.0842052746838313"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.2" reward="0.0842052746838313"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.03333333333333333" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.03333333333333333" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5666666666666667" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.13333333333333333" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03333333333333333" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.03333333333333333" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.06666666666666667" reward="-0.007080696345245702"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.15" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.05" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.35" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.25" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.05" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.05" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.1" reward="1.3996099963673251e-06"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.07661290322580645" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.012096774193548387" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Behind" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06048387096774194" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.04435483870967742" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.008064516129032258" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.4798387096774194" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.10483870967741936" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.024193548387096774" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.028225806451612902" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.008064516129032258" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.012096774193548387" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.020161290322580645" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.04435483870967742" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.028225806451612902" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.016129032258064516" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.004032258064516129" reward="0.00588857806808411"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.06" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.04" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.08" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.54" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.06" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Behind" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.08" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.02" reward="-0.0005631926834369424"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.0625" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.125" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.3125" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.1875" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.0625" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.1875" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0625" reward="-0.013882763297832714"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.022727272727272728" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.29545454545454547" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.13636363636363635" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.022727272727272728" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.022727272727272728" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.045454545454545456" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.022727272727272728" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.4090909090909091" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.022727272727272728" reward="-0.00743614208873268"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Opponent/Attack/Mid/Behind" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.125" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3125" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0625" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.125" reward="-0.004387337849485071"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.08333333333333333" reward="0.004002255779870546"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.16666666666666666" reward="0.004002255779870546"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.08333333333333333" reward="0.004002255779870546"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.3333333333333333" reward="0.004002255779870546"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.08333333333333333" reward="0.004002255779870546"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.16666666666666666" reward="0.004002255779870546"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="0.004002255779870546"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5612244897959183" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.05102040816326531" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.01020408163265306" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.030612244897959183" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.01020408163265306" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.10204081632653061" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.01020408163265306" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.17346938775510204" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.01020408163265306" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.01020408163265306" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.01020408163265306" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.02040816326530612" reward="-0.0006120814152487633"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.6363636363636364" reward="0.002664292125970771"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.18181818181818182" reward="0.002664292125970771"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.09090909090909091" reward="0.002664292125970771"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.09090909090909091" reward="0.002664292125970771"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.2727272727272727" reward="0.0037302098680586666"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.36363636363636365" reward="0.0037302098680586666"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.18181818181818182" reward="0.0037302098680586666"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.09090909090909091" reward="0.0037302098680586666"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.09090909090909091" reward="0.0037302098680586666"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.00847457627118644" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.1440677966101695" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.01694915254237288" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.4830508474576271" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.23728813559322035" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.00847457627118644" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01694915254237288" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.00847457627118644" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.00847457627118644" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.01694915254237288" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.00847457627118644" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0423728813559322" reward="0.0028210167673482045"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.14814814814814814" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Side" probability="0.012345679012345678" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.38271604938271603" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Side" probability="0.012345679012345678" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.3950617283950617" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.024691358024691357" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.012345679012345678" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.012345679012345678" reward="0.00752174390954919"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.004366812227074236" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.07423580786026202" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.008733624454148471" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0611353711790393" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6506550218340611" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.004366812227074236" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.026200873362445413" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.008733624454148471" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.004366812227074236" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.039301310043668124" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.07860262008733625" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.026200873362445413" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.008733624454148471" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.004366812227074236" reward="0.0040108515337249654"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.04938271604938271" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.012345679012345678" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.08641975308641975" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6049382716049383" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.024691358024691357" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.04938271604938271" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.012345679012345678" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.06172839506172839" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.04938271604938271" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.04938271604938271" reward="0.004580142279001087"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0035335689045936395" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.053003533568904596" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.01060070671378092" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.05653710247349823" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6643109540636042" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.01060070671378092" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03180212014134275" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.007067137809187279" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0035335689045936395" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0636042402826855" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.0353356890459364" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.04946996466431095" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.01060070671378092" reward="0.0038843585925728134"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.08888888888888889" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.044444444444444446" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.6555555555555556" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.011111111111111112" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.011111111111111112" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.03333333333333333" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.07777777777777778" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.011111111111111112" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.06666666666666667" reward="0.0032026133028593274"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.14285714285714285" reward="0.0007387154400869936"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.07142857142857142" reward="0.0007387154400869936"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.35714285714285715" reward="0.0007387154400869936"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.21428571428571427" reward="0.0007387154400869936"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.14285714285714285" reward="0.0007387154400869936"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.07142857142857142" reward="0.0007387154400869936"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.019305019305019305" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.04247104247104247" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.011583011583011582" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.007722007722007722" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.015444015444015444" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.007722007722007722" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.8455598455598455" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.003861003861003861" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.007722007722007722" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.011583011583011582" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.011583011583011582" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.DroppedBall" probability="0.015444015444015444" reward="-0.004953483604920158"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.07692307692307693" reward="-0.0041522582635044585"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.07692307692307693" reward="-0.0041522582635044585"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.07692307692307693" reward="-0.0041522582635044585"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.7692307692307693" reward="-0.0041522582635044585"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0625" reward="-0.015916437922135387"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0625" reward="-0.015916437922135387"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.0625" reward="-0.015916437922135387"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.75" reward="-0.015916437922135387"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.Corner.Ours" probability="0.0625" reward="-0.015916437922135387"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.047619047619047616" reward="-0.0037945124683863426"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.047619047619047616" reward="-0.0037945124683863426"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.8571428571428571" reward="-0.0037945124683863426"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.047619047619047616" reward="-0.0037945124683863426"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.33707865168539325" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07865168539325842" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.011235955056179775" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.02247191011235955" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.0449438202247191" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.011235955056179775" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.24719101123595505" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.033707865168539325" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.10112359550561797" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.011235955056179775" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.011235955056179775" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0898876404494382" reward="0.0019655952461103705"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Side" probability="0.07692307692307693" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.15384615384615385" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.07692307692307693" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.46153846153846156" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.07692307692307693" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.07692307692307693" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.07692307692307693" reward="9.184136125245082e-05"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.036458333333333336" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.015625" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.08854166666666667" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.015625" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.03125" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.046875" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.010416666666666666" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.390625" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.036458333333333336" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.026041666666666668" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.19270833333333334" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.010416666666666666" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.015625" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.015625" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.015625" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.005208333333333333" reward="0.00416527245098057"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.0625" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.0625" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.1875" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.0625" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.0625" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.3125" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.1875" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.0625" reward="-0.0023935615310259097"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="0.007543308289675224"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.1" reward="0.007543308289675224"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.4" reward="0.007543308289675224"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="0.007543308289675224"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.1" reward="0.007543308289675224"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.1" reward="0.007543308289675224"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.08333333333333333" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.125" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.20833333333333334" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.08333333333333333" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.125" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.08333333333333333" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.041666666666666664" reward="-0.006988825969438301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.06976744186046512" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.023255813953488372" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.046511627906976744" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.023255813953488372" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.6046511627906976" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.13953488372093023" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.023255813953488372" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.DroppedBall" probability="0.023255813953488372" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.023255813953488372" reward="-0.003556354439575489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.1111111111111111" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.5185185185185185" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.1111111111111111" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.04938271604938271" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.012345679012345678" reward="-0.001043250506466204"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08306709265175719" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.006389776357827476" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.006389776357827476" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.006389776357827476" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.01597444089456869" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.019169329073482427" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.038338658146964855" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.610223642172524" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.009584664536741214" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.11501597444089456" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.003194888178913738" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.006389776357827476" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.006389776357827476" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.009584664536741214" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.01597444089456869" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02875399361022364" reward="0.0004941768955136086"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.005494505494505495" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.08516483516483517" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.005494505494505495" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.008241758241758242" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Behind" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.005494505494505495" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.008241758241758242" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/At/Side" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.06043956043956044" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.01098901098901099" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Behind" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.6181318681318682" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.016483516483516484" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.09615384615384616" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.03296703296703297" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.016483516483516484" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.0027472527472527475" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.008241758241758242" reward="0.0018555152819490037"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.022222222222222223" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.022222222222222223" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.022222222222222223" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.044444444444444446" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.022222222222222223" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.35555555555555557" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.13333333333333333" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.06666666666666667" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.022222222222222223" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.15555555555555556" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.06666666666666667" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="MatchEnd" probability="0.06666666666666667" reward="0.002812049272587528"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.13333333333333333" reward="-0.0017694252747510399"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.26666666666666666" reward="-0.0017694252747510399"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.4" reward="-0.0017694252747510399"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.06666666666666667" reward="-0.0017694252747510399"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.06666666666666667" reward="-0.0017694252747510399"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.06666666666666667" reward="-0.0017694252747510399"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.006617707827531238"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.006617707827531238"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Behind" probability="0.08333333333333333" reward="-0.006617707827531238"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5833333333333334" reward="-0.006617707827531238"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.08333333333333333" reward="-0.006617707827531238"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.08333333333333333" reward="-0.006617707827531238"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.02643171806167401" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.03524229074889868" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.00881057268722467" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.00881057268722467" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.004405286343612335" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07488986784140969" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.004405286343612335" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6123348017621145" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.013215859030837005" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.004405286343612335" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.06167400881057269" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.05286343612334802" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03524229074889868" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.048458149779735685" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.00881057268722467" reward="-0.0037558188375124797"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.04225352112676056" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.014084507042253521" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.04225352112676056" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.014084507042253521" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.07042253521126761" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5633802816901409" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.04225352112676056" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.09859154929577464" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.07042253521126761" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.028169014084507043" reward="-0.003322293158999827"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.014084507042253521" reward="-0.003322293158999827"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.17" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.41" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.03" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.01" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.24" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.09" reward="0.060405301894029054"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.011904761904761904" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.09523809523809523" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.14285714285714285" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.03571428571428571" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.20238095238095238" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.011904761904761904" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.011904761904761904" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.047619047619047616" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.38095238095238093" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.047619047619047616" reward="-0.09114600635131713"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.011904761904761904" reward="-0.09114600635131713"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.02403846153846154" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.019230769230769232" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.009615384615384616" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.014423076923076924" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Behind" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.038461538461538464" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.10096153846153846" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.014423076923076924" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.014423076923076924" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.04326923076923077" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.009615384615384616" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.038461538461538464" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.04807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.09134615384615384" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.04326923076923077" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.009615384615384616" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.09134615384615384" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.004807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.04807692307692308" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.02403846153846154" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.0625" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.03365384615384615" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.057692307692307696" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.009615384615384616" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Penalty.Ours" probability="0.009615384615384616" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.019230769230769232" reward="0.06777528370828365"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03271028037383177" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.007009345794392523" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.016355140186915886" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.053738317757009345" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.035046728971962614" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.02570093457943925" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.1191588785046729" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.06542056074766354" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.018691588785046728" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.028037383177570093" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.018691588785046728" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.02336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Side" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.0514018691588785" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Far/Side" probability="0.004672897196261682" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.009345794392523364" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.1588785046728972" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.007009345794392523" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.0397196261682243" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.009345794392523364" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.028037383177570093" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08411214953271028" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.06074766355140187" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.011682242990654205" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.002336448598130841" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.02102803738317757" reward="-0.09025310773414605"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.009345794392523364" reward="-0.09025310773414605"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.05078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.02734375" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.35546875" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.0078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.00390625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Opponent/Defence/At/Side" probability="0.0078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0859375" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.0078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.01171875" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.01171875" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.015625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.00390625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.00390625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.0078125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.00390625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.1015625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.10546875" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.01171875" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.0703125" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.00390625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.015625" reward="0.050333035079288165"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Attack/Mid/Side" probability="0.005813953488372093" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/At/Side" probability="0.005813953488372093" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03488372093023256" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.029069767441860465" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.36046511627906974" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0755813953488372" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.011627906976744186" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.09302325581395349" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.005813953488372093" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.005813953488372093" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.09302325581395349" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.029069767441860465" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.01744186046511628" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.14534883720930233" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.03488372093023256" reward="-0.02729546775421101"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.05232558139534884" reward="-0.02729546775421101"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.02586206896551724" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.03017241379310345" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/At/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.004310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.004310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.034482758620689655" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.00646551724137931" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.09482758620689655" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.00646551724137931" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.004310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.008620689655172414" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.004310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.05387931034482758" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.004310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.036637931034482756" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.05603448275862069" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.00646551724137931" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.04310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.0668103448275862" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.008620689655172414" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.00646551724137931" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.05603448275862069" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.02586206896551724" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.0021551724137931034" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.004310344827586207" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.05172413793103448" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.09913793103448276" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.008620689655172414" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.015086206896551725" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.032327586206896554" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.1314655172413793" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.008620689655172414" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.034482758620689655" reward="0.05076893048136943"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03488372093023256" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.003875968992248062" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.007751937984496124" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.015503875968992248" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.04844961240310078" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.046511627906976744" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.015503875968992248" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.040697674418604654" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.046511627906976744" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.015503875968992248" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.005813953488372093" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.003875968992248062" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.007751937984496124" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.003875968992248062" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.005813953488372093" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.005813953488372093" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.003875968992248062" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Behind" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.009689922480620155" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.003875968992248062" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Side" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Behind" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.007751937984496124" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Behind" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.03488372093023256" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.005813953488372093" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.007751937984496124" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Side" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.005813953488372093" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.003875968992248062" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.001937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.01937984496124031" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.12015503875968993" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.01744186046511628" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.009689922480620155" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.009689922480620155" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.007751937984496124" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.009689922480620155" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.02131782945736434" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.029069767441860465" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.05426356589147287" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.09883720930232558" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.13372093023255813" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.015503875968992248" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.011627906976744186" reward="-0.05182074056917975"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.023255813953488372" reward="-0.05182074056917975"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.013888888888888888" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.013888888888888888" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.027777777777777776" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.05555555555555555" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.013888888888888888" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.027777777777777776" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.1111111111111111" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.1388888888888889" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.013888888888888888" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.125" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.013888888888888888" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.1111111111111111" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.027777777777777776" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.013888888888888888" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.05555555555555555" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.05555555555555555" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.18055555555555555" reward="0.042891543807527036"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.033783783783783786" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.013513513513513514" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.060810810810810814" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.04054054054054054" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.02027027027027027" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.006756756756756757" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.02702702702702703" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.2702702702702703" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.40540540540540543" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.02702702702702703" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.02702702702702703" reward="-0.031267340675227774"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="MatchEnd" probability="0.02702702702702703" reward="-0.031267340675227774"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Me/Defence/At/Ahead" probability="0.1" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/At/Side" probability="0.05" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.1" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.1" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Attack/Near/Side" probability="0.05" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.05" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Defence/Far/Behind" probability="0.35" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.05" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.05" reward="-0.0012997641102043527"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.05" reward="-0.0012997641102043527"/>
</coulomb-mdp>
