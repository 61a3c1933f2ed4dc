<?xml version="1.0"?>
<coulomb-mdp format="1" name="psi" gamma="0.9">
  <state name="Near.Shot.Open.Pressed"/>
  <state name="Near.Shot.Open.Marked" terminal="true"/>
  <state name="Near.Shot.Open.Free"/>
  <state name="Near.Shot.Closed.Pressed" terminal="true"/>
  <state name="Near.Shot.Closed.Marked" terminal="true"/>
  <state name="Near.Shot.Closed.Free" terminal="true"/>
  <state name="Near.Pass.Open.Pressed" terminal="true"/>
  <state name="Near.Pass.Open.Marked" terminal="true"/>
  <state name="Near.Pass.Open.Free" terminal="true"/>
  <state name="Near.Pass.Closed.Pressed" terminal="true"/>
  <state name="Near.Pass.Closed.Marked" terminal="true"/>
  <state name="Near.Pass.Closed.Free" terminal="true"/>
  <state name="Near.Other.Open.Pressed"/>
  <state name="Near.Other.Open.Marked" terminal="true"/>
  <state name="Near.Other.Open.Free" terminal="true"/>
  <state name="Near.Other.Closed.Pressed" terminal="true"/>
  <state name="Near.Other.Closed.Marked" terminal="true"/>
  <state name="Near.Other.Closed.Free" terminal="true"/>
  <state name="Mid.Shot.Open.Pressed"/>
  <state name="Mid.Shot.Open.Marked"/>
  <state name="Mid.Shot.Open.Free"/>
  <state name="Mid.Shot.Closed.Pressed" terminal="true"/>
  <state name="Mid.Shot.Closed.Marked" terminal="true"/>
  <state name="Mid.Shot.Closed.Free" terminal="true"/>
  <state name="Mid.Pass.Open.Pressed"/>
  <state name="Mid.Pass.Open.Marked" terminal="true"/>
  <state name="Mid.Pass.Open.Free"/>
  <state name="Mid.Pass.Closed.Pressed" terminal="true"/>
  <state name="Mid.Pass.Closed.Marked" terminal="true"/>
  <state name="Mid.Pass.Closed.Free" terminal="true"/>
  <state name="Mid.Other.Open.Pressed"/>
  <state name="Mid.Other.Open.Marked"/>
  <state name="Mid.Other.Open.Free"/>
  <state name="Mid.Other.Closed.Pressed"/>
  <state name="Mid.Other.Closed.Marked" terminal="true"/>
  <state name="Mid.Other.Closed.Free" terminal="true"/>
  <state name="Far.Shot.Open.Pressed"/>
  <state name="Far.Shot.Open.Marked"/>
  <state name="Far.Shot.Open.Free"/>
  <state name="Far.Shot.Closed.Pressed" terminal="true"/>
  <state name="Far.Shot.Closed.Marked" terminal="true"/>
  <state name="Far.Shot.Closed.Free" terminal="true"/>
  <state name="Far.Pass.Open.Pressed"/>
  <state name="Far.Pass.Open.Marked"/>
  <state name="Far.Pass.Open.Free"/>
  <state name="Far.Pass.Closed.Pressed" terminal="true"/>
  <state name="Far.Pass.Closed.Marked" terminal="true"/>
  <state name="Far.Pass.Closed.Free" terminal="true"/>
  <state name="Far.Other.Open.Pressed"/>
  <state name="Far.Other.Open.Marked"/>
  <state name="Far.Other.Open.Free"/>
  <state name="Far.Other.Closed.Pressed" terminal="true"/>
  <state name="Far.Other.Closed.Marked" terminal="true"/>
  <state name="Far.Other.Closed.Free" terminal="true"/>
  <state name="context.MeWithoutChoice.Attack"/>
  <state name="context.MeWithoutChoice.Defence"/>
  <state name="context.MeWithoutChoice.Midfield"/>
  <state name="context.Teammate.Attack"/>
  <state name="context.Teammate.Defence"/>
  <state name="context.Teammate.Midfield"/>
  <state name="context.Opponent.Attack"/>
  <state name="context.Opponent.Defence"/>
  <state name="context.Opponent.Midfield"/>
  <state name="context.Loose.Attack"/>
  <state name="context.Loose.Defence"/>
  <state name="context.Loose.Midfield"/>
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
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <action name="Restart"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.10344827586206896" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.10344827586206896" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.1724137931034483" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.10344827586206896" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.034482758620689655" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.1724137931034483" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06896551724137931" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.034482758620689655" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.034482758620689655" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.13793103448275862" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.034482758620689655" reward="0.03685873803265969"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Pressed" probability="0.0625" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.1875" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.0625" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Other.Open.Marked" probability="0.0625" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.125" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.0625" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3125" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.0625" reward="0.056840292442056024"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.0625" reward="0.056840292442056024"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.34146341463414637" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.07317073170731707" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.04878048780487805" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.024390243902439025" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.07317073170731707" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.12195121951219512" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.12195121951219512" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.14634146341463414" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Ours" probability="0.024390243902439025" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.024390243902439025" reward="-0.0007165373179816523"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Shot.Open.Pressed" probability="0.1" reward="-0.014732388476664016"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.2" reward="-0.014732388476664016"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.1" reward="-0.014732388476664016"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.1" reward="-0.014732388476664016"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.2" reward="-0.014732388476664016"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.2" reward="-0.014732388476664016"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.1" reward="-0.014732388476664016"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.07692307692307693" reward="-0.005887518777316525"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.07692307692307693" reward="-0.005887518777316525"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.07692307692307693" reward="-0.005887518777316525"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.5384615384615384" reward="-0.005887518777316525"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.15384615384615385" reward="-0.005887518777316525"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="-0.005887518777316525"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.058823529411764705" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.058823529411764705" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Pressed" probability="0.11764705882352941" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.17647058823529413" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.23529411764705882" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.29411764705882354" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.058823529411764705" reward="0.00012889391564897641"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.0196078431372549" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.0784313725490196" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Pass.Open.Free" probability="0.0392156862745098" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.23529411764705882" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.3137254901960784" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.19607843137254902" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.058823529411764705" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.0392156862745098" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.0196078431372549" reward="0.0060379125655017594"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.07692307692307693" reward="0.004636021882506321"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.38461538461538464" reward="0.004636021882506321"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.38461538461538464" reward="0.004636021882506321"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.15384615384615385" reward="0.004636021882506321"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Near.Pass.Open.Pressed" probability="0.05263157894736842" reward="0.0008993459136668984"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.10526315789473684" reward="0.0008993459136668984"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6842105263157895" reward="0.0008993459136668984"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.10526315789473684" reward="0.0008993459136668984"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.05263157894736842" reward="0.0008993459136668984"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.02040816326530612" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Pass.Open.Free" probability="0.061224489795918366" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.32653061224489793" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.061224489795918366" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.24489795918367346" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.20408163265306123" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.02040816326530612" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.Opponent.Attack" probability="0.02040816326530612" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.02040816326530612" reward="0.0014421946323928106"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.02040816326530612" reward="0.0014421946323928106"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.0851063829787234" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.05673758865248227" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.06382978723404255" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.1702127659574468" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.04964539007092199" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.09929078014184398" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.02127659574468085" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.0070921985815602835" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.06382978723404255" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.03546099290780142" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.14184397163120568" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.0070921985815602835" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.09929078014184398" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.014184397163120567" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.028368794326241134" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.03546099290780142" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.02127659574468085" reward="0.0029533389940877217"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.02702702702702703" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.05405405405405406" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.08108108108108109" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.35135135135135137" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Marked" probability="0.05405405405405406" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.02702702702702703" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.05405405405405406" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.08108108108108109" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.24324324324324326" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.02702702702702703" reward="0.00013110653933137055"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.09375" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.125" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Closed.Marked" probability="0.03125" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.0625" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.59375" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0625" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.03125" reward="0.0035540325569004025"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.4117647058823529" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.19607843137254902" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.19607843137254902" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.11764705882352941" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Closed.Free" probability="0.0196078431372549" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0196078431372549" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.0196078431372549" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.0196078431372549" reward="0.005538327555012264"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.058823529411764705" reward="-0.003879697728200662"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.8235294117647058" reward="-0.003879697728200662"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Teammate.Attack" probability="0.058823529411764705" reward="-0.003879697728200662"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.058823529411764705" reward="-0.003879697728200662"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.037037037037037035" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.3333333333333333" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.48148148148148145" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.037037037037037035" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.037037037037037035" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.037037037037037035" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.037037037037037035" reward="0.0036457460622903648"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.09090909090909091" reward="-6.757865266827292e-05"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Free" probability="0.09090909090909091" reward="-6.757865266827292e-05"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.09090909090909091" reward="-6.757865266827292e-05"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.36363636363636365" reward="-6.757865266827292e-05"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.18181818181818182" reward="-6.757865266827292e-05"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.18181818181818182" reward="-6.757865266827292e-05"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.08571428571428572" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.14285714285714285" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.21428571428571427" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.014285714285714285" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.014285714285714285" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.07142857142857142" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.04285714285714286" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.014285714285714285" reward="0.009122001298993512"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.015151515151515152" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.045454545454545456" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.21212121212121213" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.19696969696969696" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.030303030303030304" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.09090909090909091" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.030303030303030304" reward="0.021323871264549817"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.3787878787878788" reward="0.021323871264549817"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.011235955056179775" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.07865168539325842" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.033707865168539325" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.19101123595505617" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3258426966292135" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.011235955056179775" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.10112359550561797" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.11235955056179775" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.02247191011235955" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.02247191011235955" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.011235955056179775" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.056179775280898875" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.02247191011235955" reward="-0.00012079549792888427"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.0684931506849315" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.0273972602739726" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.0821917808219178" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Free" probability="0.0136986301369863" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.4794520547945205" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.0136986301369863" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.0136986301369863" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.0547945205479452" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.0273972602739726" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.0410958904109589" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.0410958904109589" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.0136986301369863" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.1095890410958904" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.0136986301369863" reward="0.007344282790110867"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.015151515151515152" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.045454545454545456" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.045454545454545456" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.30303030303030304" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.030303030303030304" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.10606060606060606" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.09090909090909091" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.21212121212121213" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.06060606060606061" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.030303030303030304" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.030303030303030304" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.Corner.Theirs" probability="0.015151515151515152" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.015151515151515152" reward="0.0018305451255415228"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Shot.Open.Pressed" probability="0.02127659574468085" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Shot.Open.Marked" probability="0.0425531914893617" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.2978723404255319" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.23404255319148937" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.02127659574468085" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.10638297872340426" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.06382978723404255" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.0425531914893617" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Teammate.Midfield" probability="0.0425531914893617" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Defence" probability="0.02127659574468085" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Attack" probability="0.02127659574468085" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.0425531914893617" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.02127659574468085" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Stoppage.GoalKick.Ours" probability="0.02127659574468085" reward="0.008783939714078513"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.011111111111111112" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.17222222222222222" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.07777777777777778" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.3111111111111111" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03333333333333333" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.03333333333333333" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Teammate.Midfield" probability="0.005555555555555556" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.005555555555555556" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.022222222222222223" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.011111111111111112" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.KickOff.Theirs" probability="0.005555555555555556" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.005555555555555556" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.005555555555555556" reward="0.0025307116800240377"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.006578947368421052" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.09210526315789473" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.07236842105263158" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.08552631578947369" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.013157894736842105" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.3092105263157895" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.019736842105263157" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.02631578947368421" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.17763157894736842" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.18421052631578946" reward="0.009673232421266774"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.013157894736842105" reward="0.009673232421266774"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.009345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.037383177570093455" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.2523364485981308" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.018691588785046728" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.009345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.09345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.09345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.16822429906542055" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.018691588785046728" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.009345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.037383177570093455" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.14953271028037382" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.028037383177570093" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.04672897196261682" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.009345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.009345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.009345794392523364" reward="-0.0029710767838583897"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.01775147928994083" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.05325443786982249" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.1893491124260355" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.011834319526627219" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.10059171597633136" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.05325443786982249" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.011834319526627219" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.047337278106508875" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.1301775147928994" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.03550295857988166" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.005917159763313609" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.005917159763313609" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.05325443786982249" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.10650887573964497" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.04142011834319527" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.08875739644970414" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.011834319526627219" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.029585798816568046" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.Corner.Theirs" probability="0.005917159763313609" reward="0.0036058844603911793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.017241379310344827" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.1206896551724138" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.017241379310344827" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.16379310344827586" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.15517241379310345" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.19827586206896552" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.08620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.13793103448275862" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.017241379310344827" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.KickOff.Theirs" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.DroppedBall" probability="0.008620689655172414" reward="0.005099804614800902"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Shot.Open.Marked" probability="0.058823529411764705" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.23529411764705882" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.17647058823529413" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.29411764705882354" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.11764705882352941" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.058823529411764705" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Stoppage.Corner.Theirs" probability="0.058823529411764705" reward="0.0005315270746773332"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.014423076923076924" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.16346153846153846" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.014423076923076924" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.46634615384615385" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.16826923076923078" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.11057692307692307" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.004807692307692308" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.009615384615384616" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.02403846153846154" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.004807692307692308" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.014423076923076924" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.004807692307692308" reward="0.0029195132734291026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.03225806451612903" reward="0.0028361483762156026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.12903225806451613" reward="0.0028361483762156026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.41935483870967744" reward="0.0028361483762156026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.16129032258064516" reward="0.0028361483762156026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.1935483870967742" reward="0.0028361483762156026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.03225806451612903" reward="0.0028361483762156026"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.03225806451612903" reward="0.0028361483762156026"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.07142857142857142" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.10714285714285714" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.03571428571428571" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.21428571428571427" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.26785714285714285" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.03571428571428571" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.017857142857142856" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.05357142857142857" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.08928571428571429" reward="1.402507333293524e-05"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.00510204081632653" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.01020408163265306" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.061224489795918366" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.025510204081632654" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.02040816326530612" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.09693877551020408" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.025510204081632654" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.01020408163265306" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.3673469387755102" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.01020408163265306" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.01020408163265306" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.07142857142857142" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.1989795918367347" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.025510204081632654" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.00510204081632653" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.00510204081632653" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.025510204081632654" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.02040816326530612" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.00510204081632653" reward="-0.002641580209906288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Shot.Open.Marked" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.08040201005025126" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.04020100502512563" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.01507537688442211" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.1306532663316583" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.04522613065326633" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.010050251256281407" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.01507537688442211" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.01507537688442211" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.38190954773869346" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Defence" probability="0.010050251256281407" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.010050251256281407" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Defence" probability="0.010050251256281407" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03015075376884422" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Attack" probability="0.02512562814070352" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Defence" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.08542713567839195" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.035175879396984924" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02512562814070352" reward="-0.001277802972697685"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.005025125628140704" reward="-0.001277802972697685"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0037688442211055275" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.6055276381909548" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.017587939698492462" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.06407035175879397" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.0037688442211055275" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.17964824120603015" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.002512562814070352" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0037688442211055275" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.008793969849246231" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02135678391959799" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.002512562814070352" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.03391959798994975" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02512562814070352" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.0037688442211055275" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.0037688442211055275" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.001256281407035176" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.011306532663316583" reward="0.0033857239192136485"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0004633920296570899" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0013901760889712697" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0023169601482854493" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0013901760889712697" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0004633920296570899" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0004633920296570899" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0009267840593141798" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6265060240963856" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.027340129749768304" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.05421686746987952" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.003243744207599629" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.19138090824837814" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.010194624652455977" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0009267840593141798" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0018535681186283596" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.009267840593141797" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.014365152919369786" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0037071362372567192" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.022242817423540315" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.015755329008341055" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.005097312326227989" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.0013901760889712697" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0004633920296570899" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.004633920296570899" reward="0.0013748061561450974"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.002702702702702703" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.0013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.13243243243243244" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.05" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.4810810810810811" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.010810810810810811" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.00945945945945946" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.04054054054054054" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.02837837837837838" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.016216216216216217" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.16216216216216217" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.004054054054054054" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.008108108108108109" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008108108108108109" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.012162162162162163" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.00945945945945946" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.DroppedBall" probability="0.0013513513513513514" reward="0.0009507085457226265"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.002702702702702703" reward="0.0009507085457226265"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.003527336860670194" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.001763668430335097" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.007054673721340388" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.001763668430335097" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.031746031746031744" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.001763668430335097" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.001763668430335097" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.04409171075837742" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.008818342151675485" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.37037037037037035" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.07760141093474426" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.2786596119929453" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.04409171075837742" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01763668430335097" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.024691358024691357" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.012345679012345678" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.026455026455026454" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.03880070546737213" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.007054673721340388" reward="-0.005690101643866875"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0006218905472636816" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.009328358208955223" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0006218905472636816" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006840796019900498" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.05970149253731343" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.003109452736318408" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.39800995024875624" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.03855721393034826" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.35634328358208955" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.012437810945273632" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.00808457711442786" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0006218905472636816" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01554726368159204" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01554726368159204" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.034203980099502485" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.004975124378109453" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0236318407960199" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0006218905472636816" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.004975124378109453" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0024875621890547263" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.0037313432835820895" reward="-0.008476290059030679"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0009569377990430622" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0009569377990430622" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.004784688995215311" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.02583732057416268" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0009569377990430622" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0009569377990430622" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.003827751196172249" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.004784688995215311" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.003827751196172249" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.02583732057416268" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.031578947368421054" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.08038277511961722" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.35406698564593303" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.03062200956937799" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.04401913875598086" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.32248803827751193" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.003827751196172249" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0019138755980861245" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01818181818181818" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.010526315789473684" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.00861244019138756" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.012440191387559809" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.005741626794258373" reward="-0.004664965579612826"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.0028708133971291866" reward="-0.004664965579612826"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.004759386567953464" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Pass.Open.Free" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.005817028027498678" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.01956636700158646" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0021152829190904283" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.013220518244315178" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Closed.Marked" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0015864621893178213" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Marked" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Marked" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Free" probability="0.0005288207297726071" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0015864621893178213" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0010576414595452142" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.08408249603384453" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.008989952406134321" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.0893707033315706" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.014806980433632998" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.45901639344262296" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.0745637228979376" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0031729243786356425" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0031729243786356425" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.025912215758857746" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.021152829190904283" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.012162876784769964" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.01639344262295082" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.06874669487043893" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.028556319407720784" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.015335801163405606" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.0015864621893178213" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.0021152829190904283" reward="-0.004970680628059702"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00034264176803152307" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.001027925304094569" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.001027925304094569" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.005139626520472846" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.003940380332362515" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0011992461881103306" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0029124550282679457" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006852835360630461" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00034264176803152307" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.10159328422134659" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004625663868425561" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.11392838787048142" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.005482268288504369" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5482268288504368" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.03460681857118383" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.004796984752441323" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0023984923762206613" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.015590200445434299" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.023984923762206612" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.023128319342127807" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008394723316772315" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.026212095254411514" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.046941922220318656" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.00565358917252013" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.009765290388898406" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.0005139626520472845" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.0013705670721260923" reward="0.0020586608888853077"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0003029385034837928" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0003029385034837928" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.001514692517418964" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0003029385034837928" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0003029385034837928" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.009391093607997577" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0018176310209027568" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.002726446531354135" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.014238109663738261" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.00969403211148137" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.004241139048773099" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.007876401090578612" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0003029385034837928" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004847016055740685" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.004847016055740685" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.017267494698576188" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.06664647076643442" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.014238109663738261" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.017267494698576188" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.12784004847016056" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.04453196001211754" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.06573765525598303" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.4519842471978188" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0051499545592244775" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0024235080278703423" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.022114510754316873" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02059981823689791" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.014843986670705847" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.006361708573159649" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.028476219327476522" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.023629203271735837" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.003938200545289306" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0024235080278703423" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Penalty.Theirs" probability="0.0003029385034837928" reward="-0.004828840910705626"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.001514692517418964" reward="-0.004828840910705626"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.48214285714285715" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.5178571428571429" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5113636363636364" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.48863636363636365" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Teammate.Defence" probability="0.0030864197530864196" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Teammate.Midfield" probability="0.009259259259259259" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.24074074074074073" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.4783950617283951" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.26851851851851855" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.010638297872340425" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.007978723404255319" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.0026595744680851063" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.09840425531914894" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.44680851063829785" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4122340425531915" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.02127659574468085" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.014084507042253521" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8591549295774648" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.11267605633802817" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.014084507042253521" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.5175438596491229" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.19298245614035087" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.2894736842105263" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.18468468468468469" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.44594594594594594" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.36036036036036034" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.009009009009009009" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.09836065573770492" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5184426229508197" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3668032786885246" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.01639344262295082" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.5" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.30357142857142855" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.19642857142857142" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Attack" probability="0.02" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.75" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.23" reward="0"/>
</coulomb-mdp>
