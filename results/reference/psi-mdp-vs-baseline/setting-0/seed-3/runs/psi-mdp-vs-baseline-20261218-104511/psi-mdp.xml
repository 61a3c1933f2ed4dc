<?xml version="1.0"?>
<coulomb-mdp format="1" name="psi" gamma="0.9">
  <state name="Near.Shot.Open.Pressed"/>
  <state name="Near.Shot.Open.Marked"/>
  <state name="Near.Shot.Open.Free"/>
  <state name="Near.Shot.Closed.Pressed"/>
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
  <state name="Near.Other.Closed.Pressed"/>
  <state name="Near.Other.Closed.Marked" terminal="true"/>
  <state name="Near.Other.Closed.Free" terminal="true"/>
  <state name="Mid.Shot.Open.Pressed"/>
  <state name="Mid.Shot.Open.Marked"/>
  <state name="Mid.Shot.Open.Free"/>
  <state name="Mid.Shot.Closed.Pressed" terminal="true"/>
  <state name="Mid.Shot.Closed.Marked" terminal="true"/>
  <state name="Mid.Shot.Closed.Free" terminal="true"/>
  <state name="Mid.Pass.Open.Pressed"/>
  <state name="Mid.Pass.Open.Marked"/>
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
  <state name="Far.Shot.Open.Marked" terminal="true"/>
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
  <state name="Far.Other.Closed.Pressed"/>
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
  <state name="Stoppage.Penalty.Theirs"/>
  <state name="Stoppage.DroppedBall" terminal="true"/>
  <state name="MatchEnd" terminal="true"/>
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <action name="Restart"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.05660377358490566" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.07547169811320754" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.2830188679245283" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.16981132075471697" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.018867924528301886" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.03773584905660377" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.018867924528301886" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.03773584905660377" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.09433962264150944" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.018867924528301886" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.018867924528301886" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.1509433962264151" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.018867924528301886" reward="0.01780771707923176"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.3888888888888889" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.05555555555555555" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Marked" probability="0.1111111111111111" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.1111111111111111" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.2222222222222222" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.05555555555555555" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.05555555555555555" reward="0.0026843045531239713"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.6428571428571429" reward="0.003821089563050557"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Other.Open.Pressed" probability="0.07142857142857142" reward="0.003821089563050557"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.07142857142857142" reward="0.003821089563050557"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.07142857142857142" reward="0.003821089563050557"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="context.Teammate.Attack" probability="0.07142857142857142" reward="0.003821089563050557"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.07142857142857142" reward="0.003821089563050557"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.3157894736842105" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.10526315789473684" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Pass.Open.Free" probability="0.05263157894736842" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.10526315789473684" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.10526315789473684" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.21052631578947367" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.10526315789473684" reward="0.11821490624425554"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.5416666666666666" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.041666666666666664" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.125" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.041666666666666664" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.041666666666666664" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.Loose.Attack" probability="0.041666666666666664" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.08333333333333333" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.041666666666666664" reward="-0.01572341622939193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.041666666666666664" reward="-0.01572341622939193"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2375" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.0125" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.0125" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.15" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.0125" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.125" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.0625" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0625" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.025" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.0375" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.0625" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.0375" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.1375" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Ours" probability="0.0125" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.0125" reward="0.0036968499831361704"/>
  <transition from="Near.Other.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.07142857142857142" reward="-0.006461138939458061"/>
  <transition from="Near.Other.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.07142857142857142" reward="-0.006461138939458061"/>
  <transition from="Near.Other.Closed.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.7857142857142857" reward="-0.006461138939458061"/>
  <transition from="Near.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.07142857142857142" reward="-0.006461138939458061"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.07692307692307693" reward="0.009727781643970814"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.15384615384615385" reward="0.009727781643970814"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.07692307692307693" reward="0.009727781643970814"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6923076923076923" reward="0.009727781643970814"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Pressed" probability="0.20833333333333334" reward="0.0022086418713529285"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.08333333333333333" reward="0.0022086418713529285"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.08333333333333333" reward="0.0022086418713529285"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.4583333333333333" reward="0.0022086418713529285"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.125" reward="0.0022086418713529285"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.041666666666666664" reward="0.0022086418713529285"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.13114754098360656" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.22950819672131148" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.01639344262295082" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.39344262295081966" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.01639344262295082" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.14754098360655737" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.03278688524590164" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.01639344262295082" reward="0.005226072943888444"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.01639344262295082" reward="0.005226072943888444"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.1" reward="0.00013650711018170435"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.1" reward="0.00013650711018170435"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.1" reward="0.00013650711018170435"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.7" reward="0.00013650711018170435"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.05555555555555555" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Pressed" probability="0.2222222222222222" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Free" probability="0.05555555555555555" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.4444444444444444" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.05555555555555555" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.1111111111111111" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.05555555555555555" reward="0.0023481141489716823"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.011764705882352941" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Pass.Open.Free" probability="0.023529411764705882" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Other.Open.Pressed" probability="0.011764705882352941" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.011764705882352941" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.2823529411764706" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.058823529411764705" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.2235294117647059" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.32941176470588235" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.011764705882352941" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.011764705882352941" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.023529411764705882" reward="0.00171999296948883"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.08333333333333333" reward="0.005814277103137192"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.08333333333333333" reward="0.005814277103137192"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.16666666666666666" reward="0.005814277103137192"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.5833333333333334" reward="0.005814277103137192"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.08333333333333333" reward="0.005814277103137192"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.10135135135135136" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.006756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.0472972972972973" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.04054054054054054" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.16891891891891891" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.06756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.14189189189189189" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.006756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.10810810810810811" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.013513513513513514" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.02702702702702703" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.006756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.12162162162162163" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.006756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.02027027027027027" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.033783783783783786" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.006756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.006756756756756757" reward="-0.001686764253675582"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.044444444444444446" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.06666666666666667" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.022222222222222223" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.15555555555555556" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Marked" probability="0.022222222222222223" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.06666666666666667" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.022222222222222223" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.044444444444444446" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.044444444444444446" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.13333333333333333" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.2222222222222222" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.044444444444444446" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.022222222222222223" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.022222222222222223" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.06666666666666667" reward="0.002747967177769923"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.03225806451612903" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.08064516129032258" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.016129032258064516" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.0967741935483871" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Free" probability="0.03225806451612903" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.45161290322580644" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.016129032258064516" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.0967741935483871" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.08064516129032258" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Teammate.Attack" probability="0.016129032258064516" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Opponent.Attack" probability="0.016129032258064516" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.03225806451612903" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.03225806451612903" reward="0.0028856895421473057"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Near.Other.Open.Pressed" probability="0.014084507042253521" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.30985915492957744" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.3380281690140845" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.23943661971830985" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.07042253521126761" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.014084507042253521" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.Loose.Attack" probability="0.014084507042253521" reward="0.005819850243801974"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.2" reward="0.01536968793291447"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.2" reward="0.01536968793291447"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.1" reward="0.01536968793291447"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.1" reward="0.01536968793291447"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3" reward="0.01536968793291447"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.1" reward="0.01536968793291447"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.045454545454545456" reward="0.0007605035528798965"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.9090909090909091" reward="0.0007605035528798965"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.045454545454545456" reward="0.0007605035528798965"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.034482758620689655" reward="-0.002725006568720953"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.20689655172413793" reward="-0.002725006568720953"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.6551724137931034" reward="-0.002725006568720953"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.06896551724137931" reward="-0.002725006568720953"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.034482758620689655" reward="-0.002725006568720953"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.05405405405405406" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.013513513513513514" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.21621621621621623" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.1891891891891892" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.20270270270270271" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.013513513513513514" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.10810810810810811" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.08108108108108109" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.10810810810810811" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.013513513513513514" reward="0.018247957105192558"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05555555555555555" reward="0.030920168376991315"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.1111111111111111" reward="0.030920168376991315"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.25" reward="0.030920168376991315"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.027777777777777776" reward="0.030920168376991315"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.08333333333333333" reward="0.030920168376991315"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.4722222222222222" reward="0.030920168376991315"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.05309734513274336" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.02654867256637168" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.26548672566371684" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.2831858407079646" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.008849557522123894" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.008849557522123894" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.07079646017699115" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.09734513274336283" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.008849557522123894" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.035398230088495575" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.035398230088495575" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.035398230088495575" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.05309734513274336" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.017699115044247787" reward="-9.727048831820893e-05"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.038461538461538464" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.07692307692307693" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.11538461538461539" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.38461538461538464" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.038461538461538464" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.038461538461538464" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.07692307692307693" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.038461538461538464" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.07692307692307693" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.11538461538461539" reward="0.001167907174853979"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.009345794392523364" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.018691588785046728" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.24299065420560748" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.07476635514018691" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.1588785046728972" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.009345794392523364" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.018691588785046728" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.16822429906542055" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.009345794392523364" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.11214953271028037" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.11214953271028037" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.009345794392523364" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.037383177570093455" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.009345794392523364" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.009345794392523364" reward="-0.0013268043052400036"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.02702702702702703" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.10810810810810811" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.5405405405405406" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.1891891891891892" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.05405405405405406" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.02702702702702703" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Teammate.Defence" probability="0.05405405405405406" reward="0.0005245125875507396"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.011627906976744186" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.09883720930232558" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Pressed" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.08139534883720931" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.10465116279069768" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.22674418604651161" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.023255813953488372" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.023255813953488372" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Defence" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.046511627906976744" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.19186046511627908" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.13953488372093023" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.Corner.Theirs" probability="0.005813953488372093" reward="0.008849220387847787"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="MatchEnd" probability="0.011627906976744186" reward="0.008849220387847787"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.0594059405940594" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.12871287128712872" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.009900990099009901" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.04950495049504951" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.0891089108910891" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.009900990099009901" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.09900990099009901" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.12871287128712872" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.009900990099009901" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.10891089108910891" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.1485148514851485" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.039603960396039604" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.04950495049504951" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.0297029702970297" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.0297029702970297" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.009900990099009901" reward="-0.004551977301023015"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.005952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.07142857142857142" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Marked" probability="0.005952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.17857142857142858" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.011904761904761904" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.10119047619047619" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.05357142857142857" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.041666666666666664" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.011904761904761904" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.05952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.09523809523809523" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.011904761904761904" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.005952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.07142857142857142" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.10714285714285714" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.05952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.06547619047619048" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.005952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.011904761904761904" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.011904761904761904" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.Corner.Theirs" probability="0.005952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.005952380952380952" reward="0.008730609247768539"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.08641975308641975" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.012345679012345678" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.04938271604938271" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.19753086419753085" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.012345679012345678" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.2345679012345679" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.037037037037037035" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.06172839506172839" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.07407407407407407" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.18518518518518517" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.024691358024691357" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.024691358024691357" reward="0.0029350384048515005"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Mid.Other.Open.Marked" probability="0.08333333333333333" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Shot.Open.Marked" probability="0.041666666666666664" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.125" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.16666666666666666" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.08333333333333333" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.25" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.20833333333333334" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.041666666666666664" reward="0.00540047075020027"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.027586206896551724" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.1724137931034483" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.006896551724137931" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3448275862068966" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.1310344827586207" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.19310344827586207" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.034482758620689655" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.05517241379310345" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.006896551724137931" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.006896551724137931" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.020689655172413793" reward="0.00469138657336111"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.2" reward="-0.0006368854094539613"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.3333333333333333" reward="-0.0006368854094539613"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.13333333333333333" reward="-0.0006368854094539613"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.2" reward="-0.0006368854094539613"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.06666666666666667" reward="-0.0006368854094539613"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.06666666666666667" reward="-0.0006368854094539613"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.6363636363636364" reward="-0.008941431185386416"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.09090909090909091" reward="-0.008941431185386416"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="context.Opponent.Defence" probability="0.09090909090909091" reward="-0.008941431185386416"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.18181818181818182" reward="-0.008941431185386416"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0297029702970297" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.09900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.1782178217821782" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.039603960396039604" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Other.Open.Free" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.40594059405940597" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.0297029702970297" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.0594059405940594" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.04950495049504951" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="MatchEnd" probability="0.009900990099009901" reward="0.0011228589811691607"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0738255033557047" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.03355704697986577" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.020134228187919462" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0738255033557047" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.06711409395973154" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.006711409395973154" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.2684563758389262" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.006711409395973154" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.026845637583892617" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.09395973154362416" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Midfield" probability="0.006711409395973154" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.19463087248322147" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.040268456375838924" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.020134228187919462" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.053691275167785234" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.006711409395973154" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.006711409395973154" reward="-0.003927256409602546"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.031818181818181815" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.05454545454545454" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.05454545454545454" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.013636363636363636" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.10454545454545454" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.045454545454545456" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.013636363636363636" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.004545454545454545" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.004545454545454545" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.43636363636363634" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Defence" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.031818181818181815" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Attack" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Defence" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.08636363636363636" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.004545454545454545" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.00909090909090909" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.004545454545454545" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.04090909090909091" reward="-0.0015651701759795858"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.004545454545454545" reward="-0.0015651701759795858"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0024906600249066002" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0037359900373599006" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.0012453300124533001" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.6089663760896638" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.009962640099626401" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.0547945205479452" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.0037359900373599006" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.19053549190535493" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0049813200498132005" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.007471980074719801" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.014943960149439602" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.023661270236612703" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0012453300124533001" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0460772104607721" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.012453300124533" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.0062266500622665" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.0024906600249066002" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0049813200498132005" reward="0.005320220526267563"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0004553734061930783" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0004553734061930783" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.002276867030965392" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0004553734061930783" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0009107468123861566" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0009107468123861566" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0018214936247723133" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.5769581056466302" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.027777777777777776" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.05145719489981785" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.007741347905282332" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.20355191256830601" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.008652094717668488" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.002276867030965392" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.006375227686703097" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.013205828779599272" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.020947176684881604" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.00546448087431694" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.02686703096539162" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0031876138433515485" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.01912568306010929" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.010473588342440802" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.001366120218579235" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.007285974499089253" reward="0.004595421043262051"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0015151515151515152" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.0015151515151515152" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.0015151515151515152" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.13333333333333333" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.07272727272727272" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.41363636363636364" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.010606060606060607" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.010606060606060607" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.04090909090909091" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.045454545454545456" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.013636363636363636" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.1787878787878788" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0030303030303030303" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0015151515151515152" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.010606060606060607" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.021212121212121213" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0030303030303030303" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.00909090909090909" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0030303030303030303" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.013636363636363636" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.004545454545454545" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Penalty.Ours" probability="0.0015151515151515152" reward="0.0025880550786199358"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.004545454545454545" reward="0.0025880550786199358"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.007766990291262136" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.001941747572815534" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Marked" probability="0.001941747572815534" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.013592233009708738" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.001941747572815534" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.036893203883495145" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.001941747572815534" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.001941747572815534" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.07184466019417475" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.019417475728155338" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.3262135922330097" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.0912621359223301" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.24271844660194175" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.04271844660194175" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.005825242718446602" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.009708737864077669" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.019417475728155338" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.019417475728155338" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.003883495145631068" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.007766990291262136" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.03300970873786408" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.003883495145631068" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.027184466019417475" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.007766990291262136" reward="0.005770904773666166"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.000564334085778781" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.002257336343115124" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.000564334085778781" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.01072234762979684" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Free" probability="0.000564334085778781" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006207674943566591" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.000564334085778781" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.07505643340857787" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0056433408577878106" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.4345372460496614" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.028216704288939052" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.3182844243792325" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.011851015801354402" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.007336343115124154" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001128668171557562" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.008465011286681716" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.009593679458239277" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.03724604966139955" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.003386004514672686" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.023137697516930022" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.001693002257336343" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.003386004514672686" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.003386004514672686" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.002257336343115124" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.0039503386004514675" reward="-0.00467187595190423"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0017482517482517483" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0008741258741258741" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0017482517482517483" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.024475524475524476" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0008741258741258741" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0034965034965034965" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.004370629370629371" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.009615384615384616" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.038461538461538464" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.03146853146853147" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.06118881118881119" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.395979020979021" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.019230769230769232" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.045454545454545456" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.2867132867132867" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0034965034965034965" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0008741258741258741" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.015734265734265736" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.013111888111888112" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.006118881118881119" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.021853146853146852" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0034965034965034965" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.005244755244755245" reward="-0.00437909458454232"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.004370629370629371" reward="-0.00437909458454232"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0026096033402922755" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.008350730688935281" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0020876826722338203" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Pass.Open.Free" probability="0.0005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0020876826722338203" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.005741127348643006" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.010438413361169102" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.019311064718162838" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.003131524008350731" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.009916492693110648" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Pressed" probability="0.0010438413361169101" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Marked" probability="0.0005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0015657620041753654" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0026096033402922755" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.08402922755741127" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.0041753653444676405" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.08507306889352818" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.016701461377870562" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4812108559498956" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.06837160751565761" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0010438413361169101" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0015657620041753654" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.018789144050104383" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.018789144050104383" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.010960334029227558" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.015135699373695199" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.06732776617954071" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.038100208768267224" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.008872651356993737" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.005219206680584551" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0010438413361169101" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.0015657620041753654" reward="-0.008877792782582468"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.00034548281223009154" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00017274140611504577" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0024183796856106408" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0008637070305752289" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0065641734323717395" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0057004664017965105" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0008637070305752289" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0013819312489203662" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.005182242183451373" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00034548281223009154" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.11608222490931076" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0048367593712212815" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.1204007600621869" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.007082397650716877" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5422352737951287" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.03178441872516842" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.004145793746761098" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0032820867161858698" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01761962342373467" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.021074451546035586" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.022801865607186042" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.009500777336327518" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.022974607013301087" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.03644843669027466" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.005182242183451373" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0074278804629469685" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.0010364484366902746" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0006909656244601831" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.001554672655035412" reward="0.0013902258352376043"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.000630119722747322" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.000945179584120983" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.012287334593572778" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.001890359168241966" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.001890359168241966" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.009136735979836169" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.011027095148078135" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.002520478890989288" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.00945179584120983" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.000630119722747322" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.000630119722747322" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.000315059861373661" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004725897920604915" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.002520478890989288" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.01543793320730939" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.06647763074984248" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.01638311279143037" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.01890359168241966" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.13074984247006932" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.04473850031505986" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07057340894770006" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.44076874606175176" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.001890359168241966" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001890359168241966" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.014807813484562067" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.029930686830497794" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.011657214870825458" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.006931316950220542" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.03465658475110271" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.022999369880277253" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.002835538752362949" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.00630119722747322" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Penalty.Theirs" probability="0.000315059861373661" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.DroppedBall" probability="0.000630119722747322" reward="-0.004455407142713065"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.002520478890989288" reward="-0.004455407142713065"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.48" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.52" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5096153846153846" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.49038461538461536" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.24666666666666667" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.25333333333333335" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.01" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.0075" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.0025" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.125" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.425" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.42" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.01" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.007142857142857143" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8678571428571429" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.125" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.0038461538461538464" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.007692307692307693" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.0038461538461538464" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.49615384615384617" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.15384615384615385" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3346153846153846" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.MeWithoutChoice.Attack" probability="0.0021551724137931034" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.MeWithoutChoice.Midfield" probability="0.004310344827586207" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Teammate.Attack" probability="0.0021551724137931034" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Teammate.Defence" probability="0.004310344827586207" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.21767241379310345" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.4267241379310345" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.3426724137931034" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.0022522522522522522" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.006756756756756757" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.018018018018018018" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.07657657657657657" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5180180180180181" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3783783783783784" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.4642857142857143" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.35714285714285715" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.13095238095238096" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="MatchEnd" probability="0.047619047619047616" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Attack" probability="0.008333333333333333" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.7333333333333333" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.25833333333333336" reward="0"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.16666666666666666" reward="0"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="MatchEnd" probability="0.3333333333333333" reward="0"/>
</coulomb-mdp>
