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
  <state name="Mid.Shot.Open.Marked" terminal="true"/>
  <state name="Mid.Shot.Open.Free"/>
  <state name="Mid.Shot.Closed.Pressed" terminal="true"/>
  <state name="Mid.Shot.Closed.Marked" terminal="true"/>
  <state name="Mid.Shot.Closed.Free" terminal="true"/>
  <state name="Mid.Pass.Open.Pressed" terminal="true"/>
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
  <state name="Stoppage.Penalty.Theirs" terminal="true"/>
  <state name="Stoppage.DroppedBall" terminal="true"/>
  <state name="MatchEnd" terminal="true"/>
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <action name="Restart"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.04081632653061224" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.14285714285714285" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.3673469387755102" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.1836734693877551" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.02040816326530612" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.04081632653061224" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.061224489795918366" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.04081632653061224" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.10204081632653061" reward="0.0032940299166652216"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.3125" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.125" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Marked" probability="0.125" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.0625" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0625" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.125" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.1875" reward="0.011612494290275818"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.13333333333333333" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Pass.Open.Free" probability="0.06666666666666667" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.06666666666666667" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.06666666666666667" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.26666666666666666" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.13333333333333333" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.06666666666666667" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.13333333333333333" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.Penalty.Ours" probability="0.06666666666666667" reward="0.13082442026271435"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.6190476190476191" reward="0.0070590215080320595"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.047619047619047616" reward="0.0070590215080320595"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.047619047619047616" reward="0.0070590215080320595"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.047619047619047616" reward="0.0070590215080320595"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.23809523809523808" reward="0.0070590215080320595"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.36" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.06" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.24" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.04" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.04" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.02" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.06" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.1" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.02" reward="0.0062612836527660976"/>
  <transition from="Near.Other.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.07692307692307693" reward="-0.0075183803206823755"/>
  <transition from="Near.Other.Closed.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.9230769230769231" reward="-0.0075183803206823755"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.038461538461538464" reward="0.0003811110453375422"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.07692307692307693" reward="0.0003811110453375422"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.8076923076923077" reward="0.0003811110453375422"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.038461538461538464" reward="0.0003811110453375422"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.038461538461538464" reward="0.0003811110453375422"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.09090909090909091" reward="0.00032276711315582825"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.09090909090909091" reward="0.00032276711315582825"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Closed.Free" probability="0.09090909090909091" reward="0.00032276711315582825"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.36363636363636365" reward="0.00032276711315582825"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.09090909090909091" reward="0.00032276711315582825"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.2727272727272727" reward="0.00032276711315582825"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.047619047619047616" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Closed.Free" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.30158730158730157" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.09523809523809523" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.047619047619047616" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.06349206349206349" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2698412698412698" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.06349206349206349" reward="0.023006173082365307"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.015873015873015872" reward="0.023006173082365307"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.1" reward="0.002202567428497949"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Free" probability="0.1" reward="0.002202567428497949"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.6" reward="0.002202567428497949"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.1" reward="0.002202567428497949"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.1" reward="0.002202567428497949"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.011764705882352941" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.36470588235294116" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Pressed" probability="0.011764705882352941" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.047058823529411764" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.2235294117647059" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.29411764705882354" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.03529411764705882" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.011764705882352941" reward="0.002460672840629265"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.08333333333333333" reward="0.0013430741178134008"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.08333333333333333" reward="0.0013430741178134008"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.08333333333333333" reward="0.0013430741178134008"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.08333333333333333" reward="0.0013430741178134008"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.08333333333333333" reward="0.0013430741178134008"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.5833333333333334" reward="0.0013430741178134008"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.10526315789473684" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.05263157894736842" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.10526315789473684" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.05263157894736842" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.02631578947368421" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.05263157894736842" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.02631578947368421" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.3684210526315789" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.05263157894736842" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.07894736842105263" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.02631578947368421" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.05263157894736842" reward="-0.00893559097033996"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Shot.Open.Pressed" probability="0.006578947368421052" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.039473684210526314" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.1513157894736842" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Closed.Pressed" probability="0.013157894736842105" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.05263157894736842" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.2236842105263158" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Marked" probability="0.05921052631578947" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.13815789473684212" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.006578947368421052" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.039473684210526314" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.019736842105263157" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.07236842105263158" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.09868421052631579" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.006578947368421052" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.KickOff.Ours" probability="0.006578947368421052" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.006578947368421052" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.03289473684210526" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.02631578947368421" reward="0.004642346114106072"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.044444444444444446" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.08888888888888889" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.022222222222222223" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.13333333333333333" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.4444444444444444" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.022222222222222223" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Marked" probability="0.022222222222222223" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.022222222222222223" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.1111111111111111" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.08888888888888889" reward="0.002864221823043274"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.2391304347826087" reward="0.006614302963590862"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.391304347826087" reward="0.006614302963590862"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.2608695652173913" reward="0.006614302963590862"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.08695652173913043" reward="0.006614302963590862"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.Loose.Attack" probability="0.021739130434782608" reward="0.006614302963590862"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.16666666666666666" reward="0.003126746555525842"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.16666666666666666" reward="0.003126746555525842"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.25" reward="0.003126746555525842"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.08333333333333333" reward="0.003126746555525842"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3333333333333333" reward="0.003126746555525842"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.07692307692307693" reward="-0.003458942228768879"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.9230769230769231" reward="-0.003458942228768879"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.09090909090909091" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.3181818181818182" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.13636363636363635" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.13636363636363635" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.09090909090909091" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.045454545454545456" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.045454545454545456" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.09090909090909091" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.045454545454545456" reward="0.0074479017195533456"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.0425531914893617" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.014184397163120567" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.0070921985815602835" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.22695035460992907" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.0070921985815602835" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.2978723404255319" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.02127659574468085" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.14893617021276595" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03546099290780142" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.07092198581560284" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.06382978723404255" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Defence" probability="0.014184397163120567" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.03546099290780142" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Stoppage.KickOff.Theirs" probability="0.0070921985815602835" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.0070921985815602835" reward="0.011770776505897064"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.058823529411764705" reward="0.020166228261517954"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.17647058823529413" reward="0.020166228261517954"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.058823529411764705" reward="0.020166228261517954"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.17647058823529413" reward="0.020166228261517954"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.47058823529411764" reward="0.020166228261517954"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.058823529411764705" reward="0.020166228261517954"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.05434782608695652" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.010869565217391304" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.2391304347826087" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3695652173913043" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.010869565217391304" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.021739130434782608" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.06521739130434782" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.06521739130434782" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.010869565217391304" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.05434782608695652" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.010869565217391304" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.010869565217391304" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.010869565217391304" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.06521739130434782" reward="-0.003787730941111485"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.0684931506849315" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.0273972602739726" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.1780821917808219" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.3287671232876712" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.0547945205479452" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.0273972602739726" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.0136986301369863" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.0273972602739726" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.0410958904109589" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.136986301369863" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.0821917808219178" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="MatchEnd" probability="0.0136986301369863" reward="0.0010948416809551957"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.02564102564102564" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.28205128205128205" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.02564102564102564" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.08547008547008547" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.02564102564102564" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.24786324786324787" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.09401709401709402" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.10256410256410256" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.02564102564102564" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.KickOff.Ours" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.008547008547008548" reward="-0.0017966049867297674"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.3" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.1" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.1" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.1" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Midfield" probability="0.1" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.1" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.2" reward="0.00511107842966058"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.0058823529411764705" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.17058823529411765" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.11176470588235295" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.32941176470588235" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.24705882352941178" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.047058823529411764" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.058823529411764705" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.011764705882352941" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.011764705882352941" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.0058823529411764705" reward="0.001633599890960573"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.024193548387096774" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.14516129032258066" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.07258064516129033" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.08870967741935484" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.21774193548387097" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.03225806451612903" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.10483870967741936" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.25806451612903225" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.Corner.Theirs" probability="0.008064516129032258" reward="0.006468414636487398"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.01984126984126984" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.027777777777777776" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.2698412698412698" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Closed.Pressed" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.051587301587301584" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.06349206349206349" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.011904761904761904" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.05555555555555555" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.17063492063492064" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.08333333333333333" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.08333333333333333" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.03968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.05952380952380952" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.011904761904761904" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.007936507936507936" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Ours" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Theirs" probability="0.003968253968253968" reward="0.006017083041366178"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.125" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.125" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.041666666666666664" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.16666666666666666" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.16666666666666666" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.041666666666666664" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.08333333333333333" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.08333333333333333" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.041666666666666664" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.08333333333333333" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.041666666666666664" reward="0.01752833515296418"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.030612244897959183" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.02040816326530612" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.2857142857142857" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.25510204081632654" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.04081632653061224" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.1326530612244898" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.02040816326530612" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.11224489795918367" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.01020408163265306" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.02040816326530612" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.01020408163265306" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.KickOff.Ours" probability="0.01020408163265306" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Ours" probability="0.01020408163265306" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.02040816326530612" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.Corner.Theirs" probability="0.01020408163265306" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.01020408163265306" reward="0.003501880117487397"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.5357142857142857" reward="0.004428387625716277"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.25" reward="0.004428387625716277"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.14285714285714285" reward="0.004428387625716277"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03571428571428571" reward="0.004428387625716277"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.03571428571428571" reward="0.004428387625716277"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.18012422360248448" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.37888198757763975" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.09937888198757763" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.18012422360248448" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.031055900621118012" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.049689440993788817" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.012422360248447204" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.024844720496894408" reward="0.003746101539054221"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.Corner.Theirs" probability="0.006211180124223602" reward="0.003746101539054221"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.02" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.12" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.24" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.04" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.02" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.4" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.02" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Midfield" probability="0.02" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.04" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.06" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02" reward="-0.003108334522275975"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.005263157894736842" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.031578947368421054" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.06315789473684211" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.010526315789473684" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.042105263157894736" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.08421052631578947" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.02631578947368421" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.015789473684210527" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.3473684210526316" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.015789473684210527" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.010526315789473684" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.06842105263157895" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.18947368421052632" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.005263157894736842" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.005263157894736842" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.010526315789473684" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.010526315789473684" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.015789473684210527" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.03684210526315789" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.005263157894736842" reward="-0.008188659930645551"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Pass.Open.Marked" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.024390243902439025" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.07317073170731707" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.024390243902439025" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.032520325203252036" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.09349593495934959" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.036585365853658534" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.02032520325203252" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.012195121951219513" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.012195121951219513" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.44715447154471544" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.008130081300813009" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Attack" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.032520325203252036" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Attack" probability="0.008130081300813009" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Defence" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.044715447154471545" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.012195121951219513" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.04065040650406504" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.044715447154471545" reward="-0.0009120131466018714"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.0040650406504065045" reward="-0.0009120131466018714"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.001215066828675577" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.002430133657351154" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.001215066828675577" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.001215066828675577" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0036452004860267314" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.6184690157958688" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.013365735115431349" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.04981773997569866" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.002430133657351154" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.16646415552855406" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.006075334143377886" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.00850546780072904" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.007290400972053463" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02916160388821385" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.05103280680437424" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02551640340218712" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.00850546780072904" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0036452004860267314" reward="0.005084841337323912"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0004621072088724584" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0018484288354898336" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0009242144177449168" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0018484288354898336" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6113678373382625" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.03373382624768946" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.06146025878003697" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0036968576709796672" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.1913123844731978" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.007855822550831794" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0027726432532347504" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.004158964879852125" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.010166358595194085" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.012476894639556377" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.02356746765249538" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.018022181146025877" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.010166358595194085" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.004158964879852125" reward="0.002563929642735355"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.0025673940949935813" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.15019255455712452" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.05391527599486521" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.4749679075738126" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.01540436456996149" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.0025673940949935813" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03979460847240052" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.024390243902439025" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.012836970474967908" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.15019255455712452" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0025673940949935813" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.006418485237483954" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.019255455712451863" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.011553273427471117" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.010269576379974325" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0012836970474967907" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.007702182284980745" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.010269576379974325" reward="0.0026646182789348246"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.0038510911424903724" reward="0.0026646182789348246"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.01037344398340249" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.002074688796680498" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.002074688796680498" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.008298755186721992" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.03319502074688797" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.002074688796680498" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.004149377593360996" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.006224066390041493" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.004149377593360996" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004149377593360996" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.06224066390041494" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.008298755186721992" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.3049792531120332" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.10995850622406639" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.27385892116182575" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.04771784232365145" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.002074688796680498" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.02074688796680498" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.026970954356846474" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008298755186721992" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.03319502074688797" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.01037344398340249" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.002074688796680498" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.012448132780082987" reward="-0.007920844180862259"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0010863661053775121" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.011950027159152634" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0005431830526887561" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.005431830526887561" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0005431830526887561" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.07387289516567083" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.006518196632265073" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.45464421510048886" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.031504617055947856" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.3155893536121673" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.016295491580662683" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.005431830526887561" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.004888647474198805" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.005431830526887561" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.027702335687126562" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0032590983161325366" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.027702335687126562" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0027159152634437804" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0016295491580662683" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.0010863661053775121" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.0021727322107550242" reward="-0.0017142075608011591"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0032679738562091504" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0008169934640522876" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.02287581699346405" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0024509803921568627" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0032679738562091504" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.012254901960784314" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.03839869281045752" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.024509803921568627" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.051470588235294115" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.4027777777777778" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.017973856209150325" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.04411764705882353" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.3112745098039216" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.005718954248366013" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.011437908496732025" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.017973856209150325" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0032679738562091504" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0016339869281045752" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.017973856209150325" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.004084967320261438" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0008169934640522876" reward="-0.005132855795304169"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.0016339869281045752" reward="-0.005132855795304169"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0020953378732320588" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0010476689366160294" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.006809848088004191" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Pass.Open.Free" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.007333682556312206" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.011000523834468309" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.013619696176008382" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.003666841278156103" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.00890518596123625" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0010476689366160294" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Marked" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0010476689366160294" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0010476689366160294" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Marked" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0010476689366160294" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.07019381875327396" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.006286013619696176" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.0822420115243583" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.01571503404924044" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4787847040335254" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.0680984808800419" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0020953378732320588" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.025144054478784705" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.014667365112624411" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.015191199580932426" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.026191723415400735" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.06338397066526978" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.03823991618648507" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.010476689366160294" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.006809848088004191" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.006809848088004191" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0005238344683080147" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.001571503404924044" reward="-0.0098138142180086"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0001818512456810329" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0012729587197672304" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0012729587197672304" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.006364793598836152" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.004909983633387889" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0009092562284051646" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0018185124568103291" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0070921985815602835" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0005455537370430987" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.10674668121476633" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004728132387706856" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.12093107837788689" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.006546644844517185" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5320967448627023" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.03436988543371522" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0014548099654482633" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0016366612111292963" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.016548463356973995" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.020185488270594652" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.019639934533551555" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.013456992180396435" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0298236042916894" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0430987452264048" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.004182578650663757" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.011638479723586106" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.0018185124568103291" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.0010911074740861974" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0003637024913620658" reward="0.004222301491591119"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.005273686124749955" reward="0.004222301491591119"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Marked" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0009239297813366184" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0018478595626732369" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.009239297813366184" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.001539882968894364" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0012319063751154912" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.012627040344933785" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.012319063751154912" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0021558361564521095" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.008315368032029567" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0036957191253464737" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.006159531875577456" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.015398829688943641" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.06806282722513089" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.012935016938712659" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.01971050200184786" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.13550970126270404" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.046812442254388666" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.06713889744379427" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.43886664613489373" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.001539882968894364" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.002771789344009855" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.020634431783184477" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.021558361564521098" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.012319063751154912" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008007391438250694" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.028333846627656298" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.025562057283646442" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.004311672312904219" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.004619648906683092" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Penalty.Theirs" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.DroppedBall" probability="0.0003079765937788728" reward="-0.0033034680898301255"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.0033877425315676007" reward="-0.0033034680898301255"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.MeWithoutChoice.Defence" probability="0.0033333333333333335" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.24333333333333335" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.49333333333333335" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.26" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.002976190476190476" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.020833333333333332" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.10119047619047619" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.41369047619047616" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4494047619047619" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.011904761904761904" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.004310344827586207" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8146551724137931" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.1810344827586207" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.023333333333333334" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.006666666666666667" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.01" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.51" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.15333333333333332" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.2966666666666667" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.MeWithoutChoice.Midfield" probability="0.002136752136752137" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.17735042735042736" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.452991452991453" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.36752136752136755" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.004098360655737705" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.06147540983606557" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.0389344262295082" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.06762295081967214" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.48360655737704916" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3442622950819672" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.4722222222222222" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.4166666666666667" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.1111111111111111" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Attack" probability="0.006944444444444444" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.75" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.24305555555555555" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Attack" probability="0.5357142857142857" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Defence" probability="0.42857142857142855" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Midfield" probability="0.03571428571428571" reward="0"/>
</coulomb-mdp>
