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
  <state name="Near.Other.Closed.Pressed" terminal="true"/>
  <state name="Near.Other.Closed.Marked" terminal="true"/>
  <state name="Near.Other.Closed.Free" terminal="true"/>
  <state name="Mid.Shot.Open.Pressed"/>
  <state name="Mid.Shot.Open.Marked" terminal="true"/>
  <state name="Mid.Shot.Open.Free"/>
  <state name="Mid.Shot.Closed.Pressed" terminal="true"/>
  <state name="Mid.Shot.Closed.Marked" terminal="true"/>
  <state name="Mid.Shot.Closed.Free" terminal="true"/>
  <state name="Mid.Pass.Open.Pressed" terminal="true"/>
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
  <state name="Stoppage.Penalty.Ours"/>
  <state name="Stoppage.Penalty.Theirs"/>
  <state name="Stoppage.DroppedBall"/>
  <state name="MatchEnd" terminal="true"/>
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <action name="Restart"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.019230769230769232" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.15384615384615385" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.3076923076923077" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.23076923076923078" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.019230769230769232" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.057692307692307696" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.057692307692307696" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.07692307692307693" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.057692307692307696" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.019230769230769232" reward="-0.0015155811976336612"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.44" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.04" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Pressed" probability="0.04" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Marked" probability="0.12" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.12" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Closed.Marked" probability="0.04" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.16" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Stoppage.Penalty.Ours" probability="0.04" reward="0.0018082708792438622"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.2222222222222222" reward="0.1670877628902566"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.05555555555555555" reward="0.1670877628902566"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.5555555555555556" reward="0.1670877628902566"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.16666666666666666" reward="0.1670877628902566"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.44" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.08" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Marked" probability="0.04" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.08" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.Teammate.Attack" probability="0.04" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.Loose.Attack" probability="0.08" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.16" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.04" reward="-0.006588480260825927"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="MatchEnd" probability="0.04" reward="-0.006588480260825927"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2857142857142857" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.015873015873015872" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Pass.Open.Pressed" probability="0.031746031746031744" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.047619047619047616" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.015873015873015872" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.07936507936507936" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.06349206349206349" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.047619047619047616" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.06349206349206349" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.07936507936507936" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.1111111111111111" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.015873015873015872" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.07936507936507936" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Ours" probability="0.015873015873015872" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Ours" probability="0.015873015873015872" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.031746031746031744" reward="-0.004411880910468494"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Shot.Open.Pressed" probability="0.07692307692307693" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.15384615384615385" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Closed.Pressed" probability="0.07692307692307693" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.07692307692307693" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.07692307692307693" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.15384615384615385" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.15384615384615385" reward="-0.01645073561220903"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.23076923076923078" reward="-0.01645073561220903"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.1111111111111111" reward="0.013789408654678561"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.1111111111111111" reward="0.013789408654678561"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.05555555555555555" reward="0.013789408654678561"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6666666666666666" reward="0.013789408654678561"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.05555555555555555" reward="0.013789408654678561"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.04" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.04" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.02" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.06" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Closed.Free" probability="0.02" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.1" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Closed.Free" probability="0.02" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.2" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.06" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.1" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.22" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Ours" probability="0.02" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.02" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.02" reward="-0.002675481058900878"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.06" reward="-0.002675481058900878"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.2608695652173913" reward="0.004243898024155079"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.043478260869565216" reward="0.004243898024155079"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.30434782608695654" reward="0.004243898024155079"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.391304347826087" reward="0.004243898024155079"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.006896551724137931" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.0896551724137931" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.07586206896551724" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.034482758620689655" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.006896551724137931" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.1310344827586207" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.09655172413793103" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.0896551724137931" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.013793103448275862" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.013793103448275862" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.11724137931034483" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.020689655172413793" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.020689655172413793" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.020689655172413793" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.09655172413793103" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.013793103448275862" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.07586206896551724" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.04827586206896552" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.020689655172413793" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.006896551724137931" reward="0.005927395907951669"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.04" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.24" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.36" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.04" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.04" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.04" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.2" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.04" reward="-0.001587022156911193"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.03125" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.09375" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.0625" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.46875" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.03125" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Marked" probability="0.03125" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.03125" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.25" reward="0.0030047798371584072"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.4166666666666667" reward="0.0062247391299937215"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.19444444444444445" reward="0.0062247391299937215"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.25" reward="0.0062247391299937215"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.1111111111111111" reward="0.0062247391299937215"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.Loose.Attack" probability="0.027777777777777776" reward="0.0062247391299937215"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.3" reward="0.004125001499284139"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.1" reward="0.004125001499284139"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.05" reward="0.004125001499284139"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.15" reward="0.004125001499284139"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.35" reward="0.004125001499284139"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.05" reward="0.004125001499284139"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.9333333333333333" reward="-0.006561953425659584"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.06666666666666667" reward="-0.006561953425659584"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.027777777777777776" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.3055555555555556" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.4722222222222222" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.027777777777777776" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.027777777777777776" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.1111111111111111" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.027777777777777776" reward="0.0031811495046768193"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.18181818181818182" reward="0.0037928895881363073"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.09090909090909091" reward="0.0037928895881363073"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.09090909090909091" reward="0.0037928895881363073"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.36363636363636365" reward="0.0037928895881363073"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.18181818181818182" reward="0.0037928895881363073"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.09090909090909091" reward="0.0037928895881363073"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.25" reward="0.0075305826631874686"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3333333333333333" reward="0.0075305826631874686"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.3333333333333333" reward="0.0075305826631874686"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.08333333333333333" reward="0.0075305826631874686"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.011363636363636364" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.056818181818181816" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.26136363636363635" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.125" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.011363636363636364" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.011363636363636364" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.07954545454545454" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.03409090909090909" reward="0.028210103590757752"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.4090909090909091" reward="0.028210103590757752"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.013513513513513514" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.05405405405405406" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.013513513513513514" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.20270270270270271" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.24324324324324326" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.02702702702702703" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.10810810810810811" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.14864864864864866" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.02702702702702703" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.013513513513513514" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.04054054054054054" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.02702702702702703" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.06756756756756757" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.013513513513513514" reward="-0.0033955424689638128"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.016666666666666666" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.15" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.05" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.4666666666666667" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.016666666666666666" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.03333333333333333" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.05" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.03333333333333333" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.016666666666666666" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.06666666666666667" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.016666666666666666" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.05" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.03333333333333333" reward="0.0039214138820959955"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.01282051282051282" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.02564102564102564" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.21794871794871795" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.07692307692307693" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.14102564102564102" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.01282051282051282" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.038461538461538464" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.1282051282051282" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.14102564102564102" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.1282051282051282" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.02564102564102564" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.01282051282051282" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.038461538461538464" reward="-0.00181099887508034"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.4" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.2" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.06666666666666667" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.06666666666666667" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Teammate.Midfield" probability="0.06666666666666667" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Midfield" probability="0.06666666666666667" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Attack" probability="0.06666666666666667" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.06666666666666667" reward="-0.0018354040776534118"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.03125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4140625" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Pressed" probability="0.0078125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.0078125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.2578125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.0078125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.046875" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.0078125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.015625" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.03125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.KickOff.Ours" probability="0.0078125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.0078125" reward="0.0005568026120168936"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.017241379310344827" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.04597701149425287" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Pressed" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.09195402298850575" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.10344827586206896" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Closed.Free" probability="0.011494252873563218" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.3333333333333333" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.017241379310344827" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.011494252873563218" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Defence" probability="0.011494252873563218" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.017241379310344827" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.11494252873563218" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.16091954022988506" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.KickOff.Ours" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.011494252873563218" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.005747126436781609" reward="0.009184986582025477"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.019230769230769232" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.07692307692307693" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.18269230769230768" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.04807692307692308" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.0673076923076923" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.009615384615384616" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.057692307692307696" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.125" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.009615384615384616" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.009615384615384616" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.009615384615384616" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.15384615384615385" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.125" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.009615384615384616" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.0673076923076923" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.019230769230769232" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.009615384615384616" reward="-0.0008945107125856717"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.04430379746835443" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.15822784810126583" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.012658227848101266" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.0949367088607595" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.012658227848101266" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.012658227848101266" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.006329113924050633" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.11392405063291139" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.13924050632911392" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.006329113924050633" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.006329113924050633" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.012658227848101266" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.08227848101265822" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.10759493670886076" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.0379746835443038" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.0949367088607595" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.02531645569620253" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.006329113924050633" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Ours" probability="0.006329113924050633" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.012658227848101266" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.Corner.Theirs" probability="0.006329113924050633" reward="0.0027770101348474066"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.024096385542168676" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.024096385542168676" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.1927710843373494" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.13253012048192772" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.0963855421686747" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.1686746987951807" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.0963855421686747" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.14457831325301204" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Midfield" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.012048192771084338" reward="0.003251246833955907"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.006535947712418301" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.12418300653594772" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.013071895424836602" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4117647058823529" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.013071895424836602" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.11764705882352941" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.17647058823529413" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.0392156862745098" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.05228758169934641" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Attack" probability="0.006535947712418301" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.006535947712418301" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.0196078431372549" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.006535947712418301" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Move" to="MatchEnd" probability="0.006535947712418301" reward="0.0066777920538374745"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.018518518518518517" reward="0.010297064846122098"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.14814814814814814" reward="0.010297064846122098"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.5370370370370371" reward="0.010297064846122098"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.07407407407407407" reward="0.010297064846122098"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.18518518518518517" reward="0.010297064846122098"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.018518518518518517" reward="0.010297064846122098"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.018518518518518517" reward="0.010297064846122098"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.1044776119402985" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.2537313432835821" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.029850746268656716" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.34328358208955223" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Midfield" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.029850746268656716" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.08955223880597014" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.014925373134328358" reward="0.016151880390978188"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0223463687150838" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.01675977653631285" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.061452513966480445" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.01675977653631285" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.05027932960893855" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0670391061452514" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.027932960893854747" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.01675977653631285" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.36312849162011174" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0111731843575419" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.00558659217877095" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.12290502793296089" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.15083798882681565" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.0111731843575419" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01675977653631285" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0223463687150838" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.01675977653631285" reward="-0.006655089286793105"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.004545454545454545" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.022727272727272728" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.022727272727272728" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.00909090909090909" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.05454545454545454" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.031818181818181815" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.031818181818181815" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.10909090909090909" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.03636363636363636" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.004545454545454545" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.004545454545454545" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00909090909090909" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.4681818181818182" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Attack" probability="0.004545454545454545" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.00909090909090909" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03636363636363636" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.09545454545454546" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01818181818181818" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.022727272727272728" reward="-0.00290202612548288"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.004545454545454545" reward="-0.00290202612548288"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0011904761904761906" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0011904761904761906" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.002380952380952381" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0035714285714285713" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.002380952380952381" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.5904761904761905" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.016666666666666666" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.07738095238095238" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.007142857142857143" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.2" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0035714285714285713" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0035714285714285713" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.007142857142857143" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.013095238095238096" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01904761904761905" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.02857142857142857" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0011904761904761906" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.015476190476190477" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.004761904761904762" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0011904761904761906" reward="0.004019058601540741"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.0005002501250625312" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0005002501250625312" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0015007503751875938" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0005002501250625312" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0010005002501250625" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0005002501250625312" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.5887943971985993" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.02751375687843922" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.0865432716358179" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.005502751375687844" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.20060030015007504" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.0080040020010005" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0030015007503751876" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.00400200100050025" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.0080040020010005" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.016508254127063533" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0025012506253126563" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.01900950475237619" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0005002501250625312" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.014007003501750876" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.005502751375687844" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.0010005002501250625" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.004502251125562781" reward="0.0007098240683080012"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.001557632398753894" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.001557632398753894" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.003115264797507788" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.18847352024922118" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.040498442367601244" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.43302180685358255" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.018691588785046728" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.00778816199376947" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.06230529595015576" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.029595015576323987" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.010903426791277258" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.1573208722741433" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001557632398753894" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.003115264797507788" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.014018691588785047" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.006230529595015576" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.001557632398753894" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.00778816199376947" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.006230529595015576" reward="0.0019965372330493004"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.004672897196261682" reward="0.0019965372330493004"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0058823529411764705" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.00392156862745098" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.00196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.00392156862745098" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.00196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.03137254901960784" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.00196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.00196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.060784313725490195" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.00980392156862745" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.3176470588235294" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.12745098039215685" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.24313725490196078" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.054901960784313725" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.00196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.03333333333333333" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.00784313725490196" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.00196078431372549" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.00980392156862745" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.029411764705882353" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.025490196078431372" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.00392156862745098" reward="-0.007985720434404537"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0005350454788657035" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0016051364365971107" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.012306046013911182" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.001070090957731407" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006955591225254147" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.08132691278758694" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0032102728731942215" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.43713215623327983" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.02514713750668807" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.32370251471375067" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.011771000535045479" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.006955591225254147" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001070090957731407" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.002140181915462814" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.012841091492776886" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.03424291064740503" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0032102728731942215" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.027287319422150885" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.001070090957731407" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0016051364365971107" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.004815409309791332" reward="-0.0061404218952189026"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0008396305625524769" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0016792611251049538" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.033585222502099076" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0025188916876574307" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.005877413937867338" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.005877413937867338" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.03526448362720403" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.030226700251889168" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.05037783375314862" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.39210747271200674" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.022670025188916875" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.04953820319059614" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.29135180520570947" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.005877413937867338" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0016792611251049538" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.012594458438287154" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.014273719563392108" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.007556675062972292" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.022670025188916875" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0016792611251049538" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.005877413937867338" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0025188916876574307" reward="-0.006133120787464792"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.0033585222502099076" reward="-0.006133120787464792"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0032275416890801506" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.004303388918773534" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.008606777837547068" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0010758472296933835" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.005917159763313609" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0010758472296933835" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0005379236148466917" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.008068854222700376" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0005379236148466917" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.0037654653039268424" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.01506186121570737" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.002151694459386767" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.01237224314147391" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0005379236148466917" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0010758472296933835" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0010758472296933835" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0010758472296933835" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0016137708445400753" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0026896180742334587" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.0849919311457773" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.004303388918773534" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.078536847767617" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.013448090371167294" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4722969338353954" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.07477138246369015" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0016137708445400753" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.026358257127487898" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01613770844540075" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.009682625067240451" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.02420656266810113" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.062399139322216246" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02689618074233459" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.015599784830554062" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.006993006993006993" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.004303388918773534" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0005379236148466917" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.002151694459386767" reward="-0.00878179632482919"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.00016578249336870026" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Marked" probability="0.0003315649867374005" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00016578249336870026" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0016578249336870027" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.001326259946949602" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.005968169761273209" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0034814323607427057" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.000663129973474801" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0016578249336870027" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.004807692307692308" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0003315649867374005" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.09681697612732096" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.003812997347480106" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.11521883289124668" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.005968169761273209" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5631631299734748" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.03431697612732096" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0028183023872679043" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0011604774535809018" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01840185676392573" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01823607427055703" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.01856763925729443" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.013594164456233421" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.02403846153846154" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.04177718832891247" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.00613395225464191" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.007625994694960212" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.001326259946949602" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.001823607427055703" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.001823607427055703" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.0028183023872679043" reward="0.0034562301338714463"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0012574662055957245" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.002514932411191449" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0006287331027978623" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0006287331027978623" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.009430996541967935" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Closed.Free" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0022005658597925182" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.001886199308393587" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.012889028607356178" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.009430996541967935" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.002514932411191449" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.009745363093366866" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0006287331027978623" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0028292989625903803" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0044011317195850365" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.01351776171015404" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.0635020433825841" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.013203395158755108" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.01571832756994656" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.1364350833071361" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.04243948443885571" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07859163784973279" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.43099654196793463" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0044011317195850365" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0009430996541967935" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.0191763596353348" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02452059100911663" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.013203395158755108" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.010059729644765796" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.033322854448286705" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02672115686890915" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.0044011317195850365" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0031436655139893115" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Penalty.Ours" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Penalty.Theirs" probability="0.00031436655139893113" reward="-0.0033382364846695853"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.002514932411191449" reward="-0.0033382364846695853"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.025" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.025" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.4875" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4625" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.23376623376623376" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.4512987012987013" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.30194805194805197" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.012987012987012988" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.00872093023255814" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.01744186046511628" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.07848837209302326" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.48546511627906974" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3866279069767442" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.023255813953488372" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.007936507936507936" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8531746031746031" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.1388888888888889" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.5230769230769231" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.22692307692307692" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.23461538461538461" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="MatchEnd" probability="0.015384615384615385" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.MeWithoutChoice.Defence" probability="0.0021551724137931034" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.1875" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.4375" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.3728448275862069" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.004424778761061947" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.004424778761061947" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.06415929203539823" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.497787610619469" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4026548672566372" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.02654867256637168" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.4230769230769231" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.38461538461538464" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.19230769230769232" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.7403846153846154" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.25961538461538464" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Attack" probability="0.5" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5833333333333334" reward="0"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4166666666666667" reward="0"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="context.Loose.Defence" probability="0.8333333333333334" reward="0"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="context.Loose.Midfield" probability="0.16666666666666666" reward="0"/>
</coulomb-mdp>
