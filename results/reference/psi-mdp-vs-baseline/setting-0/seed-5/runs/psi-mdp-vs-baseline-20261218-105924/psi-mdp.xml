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
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.09375" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.1875" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.28125" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0625" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.0625" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.09375" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.0625" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.03125" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.125" reward="0.06962786028902777"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="Near.Shot.Open.Marked" probability="0.05263157894736842" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="Near.Shot.Closed.Pressed" probability="0.21052631578947367" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.21052631578947367" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.05263157894736842" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.10526315789473684" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.10526315789473684" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.10526315789473684" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.10526315789473684" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Pressed" action="Kick" to="Stoppage.Penalty.Ours" probability="0.05263157894736842" reward="0.09338283635087405"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.5" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.125" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Pressed" probability="0.0625" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Marked" probability="0.125" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.0625" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0625" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.0625" reward="0.003974159612834575"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.3076923076923077" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.038461538461538464" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Pass.Open.Free" probability="0.038461538461538464" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Other.Open.Marked" probability="0.038461538461538464" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.07692307692307693" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.038461538461538464" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2692307692307692" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.11538461538461539" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.038461538461538464" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.038461538461538464" reward="0.12069096803832371"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.5882352941176471" reward="-0.011994522091789294"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.058823529411764705" reward="-0.011994522091789294"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.058823529411764705" reward="-0.011994522091789294"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.11764705882352941" reward="-0.011994522091789294"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.Loose.Attack" probability="0.11764705882352941" reward="-0.011994522091789294"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.058823529411764705" reward="-0.011994522091789294"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2835820895522388" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.014925373134328358" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.14925373134328357" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.014925373134328358" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.04477611940298507" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.014925373134328358" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.1044776119402985" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.04477611940298507" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.08955223880597014" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.08955223880597014" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.029850746268656716" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.014925373134328358" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.08955223880597014" reward="0.02009801345910632"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Penalty.Ours" probability="0.014925373134328358" reward="0.02009801345910632"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.043478260869565216" reward="-0.0029683235630242224"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.043478260869565216" reward="-0.0029683235630242224"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.08695652173913043" reward="-0.0029683235630242224"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.043478260869565216" reward="-0.0029683235630242224"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6521739130434783" reward="-0.0029683235630242224"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.13043478260869565" reward="-0.0029683235630242224"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.23684210526315788" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.05263157894736842" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.02631578947368421" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.34210526315789475" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.21052631578947367" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.02631578947368421" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.05263157894736842" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.02631578947368421" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.02631578947368421" reward="0.005900362853786895"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.08333333333333333" reward="0.00912745537609032"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.08333333333333333" reward="0.00912745537609032"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.08333333333333333" reward="0.00912745537609032"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.08333333333333333" reward="0.00912745537609032"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3333333333333333" reward="0.00912745537609032"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.3333333333333333" reward="0.00912745537609032"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.014925373134328358" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.23880597014925373" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.08955223880597014" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.34328358208955223" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Closed.Free" probability="0.014925373134328358" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.19402985074626866" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.04477611940298507" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.014925373134328358" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.029850746268656716" reward="0.002218465275164961"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.014925373134328358" reward="0.002218465275164961"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.009615384615384616" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.125" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.08653846153846154" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.019230769230769232" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.11538461538461539" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.04807692307692308" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.125" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.009615384615384616" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.009615384615384616" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.038461538461538464" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.019230769230769232" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.009615384615384616" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.25" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.009615384615384616" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.08653846153846154" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.019230769230769232" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.019230769230769232" reward="0.002216574118569872"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.0136986301369863" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.1780821917808219" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Closed.Pressed" probability="0.0273972602739726" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.0136986301369863" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.2602739726027397" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Marked" probability="0.0273972602739726" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.0821917808219178" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.0547945205479452" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.0136986301369863" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.0273972602739726" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.0684931506849315" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.136986301369863" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.0136986301369863" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.0684931506849315" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.0136986301369863" reward="0.009807371512344305"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.15625" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.03125" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.03125" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.375" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.15625" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Marked" probability="0.03125" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.15625" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.0625" reward="0.004946395811855186"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.35" reward="0.012473637047044728"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.35" reward="0.012473637047044728"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.2" reward="0.012473637047044728"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.1" reward="0.012473637047044728"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Near.Other.Open.Free" probability="0.027777777777777776" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.16666666666666666" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.25" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.1111111111111111" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.05555555555555555" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.027777777777777776" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3055555555555556" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.027777777777777776" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.027777777777777776" reward="0.016983725187312212"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.041666666666666664" reward="-0.0006264315508823256"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.041666666666666664" reward="-0.0006264315508823256"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.041666666666666664" reward="-0.0006264315508823256"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.7083333333333334" reward="-0.0006264315508823256"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.041666666666666664" reward="-0.0006264315508823256"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.08333333333333333" reward="-0.0006264315508823256"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Loose.Attack" probability="0.041666666666666664" reward="-0.0006264315508823256"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.06896551724137931" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.3448275862068966" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.2413793103448276" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.06896551724137931" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.06896551724137931" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.10344827586206896" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.034482758620689655" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.034482758620689655" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Ours" probability="0.034482758620689655" reward="-0.007802270846327787"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.04" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.04" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.24" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.2" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.24" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.04" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.04" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.16" reward="0.013377355892580633"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.015873015873015872" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.06349206349206349" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.1111111111111111" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.20634920634920634" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.015873015873015872" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.1111111111111111" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.4603174603174603" reward="0.028984778737822455"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.015873015873015872" reward="0.028984778737822455"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.00625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.05625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.03125" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.23125" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.23125" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.10625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.09375" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.00625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.0125" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.025" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.0375" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.025" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.1" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.KickOff.Ours" probability="0.00625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.00625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.00625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.0125" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.Corner.Theirs" probability="0.00625" reward="0.00011006691610490533"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.08333333333333333" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.16666666666666666" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.25" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.08333333333333333" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.08333333333333333" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.08333333333333333" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.08333333333333333" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.16666666666666666" reward="-0.0022912651145857036"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.022900763358778626" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.16793893129770993" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.061068702290076333" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.17557251908396945" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.030534351145038167" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.25190839694656486" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.007633587786259542" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.10687022900763359" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.13740458015267176" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.007633587786259542" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.015267175572519083" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.KickOff.Ours" probability="0.007633587786259542" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.Corner.Theirs" probability="0.007633587786259542" reward="0.00027320858027333247"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.027777777777777776" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.027777777777777776" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.08333333333333333" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Pressed" probability="0.027777777777777776" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.25" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.19444444444444445" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.3055555555555556" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.027777777777777776" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.027777777777777776" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.027777777777777776" reward="-0.0003006615806565612"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.009259259259259259" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05092592592592592" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.09259259259259259" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.14814814814814814" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.2222222222222222" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.004629629629629629" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.009259259259259259" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.004629629629629629" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.046296296296296294" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.004629629629629629" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.004629629629629629" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.17592592592592593" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.18055555555555555" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.KickOff.Ours" probability="0.009259259259259259" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.009259259259259259" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.004629629629629629" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.009259259259259259" reward="0.009073454047412631"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="MatchEnd" probability="0.013888888888888888" reward="0.009073454047412631"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.010309278350515464" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.041237113402061855" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.23195876288659795" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.005154639175257732" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.061855670103092786" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.04639175257731959" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Free" probability="0.005154639175257732" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.020618556701030927" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.08762886597938144" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.15979381443298968" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.005154639175257732" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.010309278350515464" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.08247422680412371" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.12371134020618557" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.010309278350515464" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.03608247422680412" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.04639175257731959" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.005154639175257732" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Ours" probability="0.005154639175257732" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.005154639175257732" reward="0.0046653711753691235"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.06315789473684211" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Marked" probability="0.010526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Free" probability="0.010526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.15789473684210525" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.05263157894736842" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.010526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.010526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.05263157894736842" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.18947368421052632" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.031578947368421054" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.021052631578947368" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.10526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.09473684210526316" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.010526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.042105263157894736" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.08421052631578947" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.010526315789473684" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Ours" probability="0.021052631578947368" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.021052631578947368" reward="0.0030711316065749773"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.047619047619047616" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.047619047619047616" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.01904761904761905" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.2" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.009523809523809525" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.20952380952380953" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.02857142857142857" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.21904761904761905" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Closed.Marked" probability="0.009523809523809525" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.0380952380952381" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.11428571428571428" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.009523809523809525" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Midfield" probability="0.009523809523809525" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.01904761904761905" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Ours" probability="0.01904761904761905" reward="0.0031912450965077"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.21428571428571427" reward="0.0012316057470057352"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.21428571428571427" reward="0.0012316057470057352"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.07142857142857142" reward="0.0012316057470057352"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.21428571428571427" reward="0.0012316057470057352"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.21428571428571427" reward="0.0012316057470057352"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.07142857142857142" reward="0.0012316057470057352"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.10204081632653061" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3877551020408163" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.22448979591836735" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.10204081632653061" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.04081632653061224" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Opponent.Midfield" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.Corner.Theirs" probability="0.02040816326530612" reward="0.005196820275329843"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.006711409395973154" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.11409395973154363" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.006711409395973154" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.3825503355704698" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.1476510067114094" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.21476510067114093" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.013422818791946308" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.013422818791946308" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.04697986577181208" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.04697986577181208" reward="0.0045459828611630285"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.006711409395973154" reward="0.0045459828611630285"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.1" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.05714285714285714" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.02857142857142857" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.014285714285714285" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.21428571428571427" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.014285714285714285" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.014285714285714285" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.37142857142857144" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.02857142857142857" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Midfield" probability="0.014285714285714285" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.08571428571428572" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.04285714285714286" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.014285714285714285" reward="-0.0005685603790094047"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0106951871657754" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.058823529411764705" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.026737967914438502" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.016042780748663103" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.06417112299465241" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.03208556149732621" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0053475935828877" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.45454545454545453" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.016042780748663103" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.10695187165775401" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.12834224598930483" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0053475935828877" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.016042780748663103" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.016042780748663103" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0374331550802139" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0053475935828877" reward="-0.004369917517302783"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.10545454545454545" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.025454545454545455" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.014545454545454545" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.12363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.04363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.007272727272727273" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.014545454545454545" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.007272727272727273" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.4909090909090909" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Defence" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.01818181818181818" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Attack" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Defence" probability="0.007272727272727273" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.08727272727272728" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.025454545454545455" reward="-0.0014345179188987873"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.0036363636363636364" reward="-0.0014345179188987873"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0034522439585730723" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.6098964326812428" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.018411967779056387" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.07364787111622555" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.005753739930955121" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.18642117376294592" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.004602991944764097" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0023014959723820483" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.00805523590333717" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.028768699654775604" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0023014959723820483" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.01380897583429229" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.006904487917146145" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Penalty.Ours" probability="0.0034522439585730723" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0011507479861910242" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0023014959723820483" reward="0.009218956146920887"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0008888888888888889" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0008888888888888889" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0013333333333333333" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0013333333333333333" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.00044444444444444447" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.00044444444444444447" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0008888888888888889" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6102222222222222" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.029333333333333333" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.06533333333333333" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0013333333333333333" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.19377777777777777" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.009333333333333334" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0022222222222222222" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.008444444444444444" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.012444444444444444" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.011111111111111112" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0008888888888888889" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.019555555555555555" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0008888888888888889" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.013777777777777778" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.007555555555555556" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Penalty.Ours" probability="0.0026666666666666666" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0008888888888888889" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.004" reward="0.007340098346331527"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.002886002886002886" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.001443001443001443" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.001443001443001443" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.16594516594516595" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.05627705627705628" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.4227994227994228" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.01875901875901876" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.010101010101010102" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.06637806637806638" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.03318903318903319" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.010101010101010102" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.16305916305916307" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.002886002886002886" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001443001443001443" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.004329004329004329" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.010101010101010102" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.001443001443001443" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.005772005772005772" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.008658008658008658" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.007215007215007215" reward="0.0006301749502524604"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.005772005772005772" reward="0.0006301749502524604"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.024489795918367346" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Closed.Pressed" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.061224489795918366" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Closed.Pressed" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.06326530612244897" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.026530612244897958" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.3163265306122449" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.07142857142857142" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.2510204081632653" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.061224489795918366" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.004081632653061225" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.004081632653061225" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.014285714285714285" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01020408163265306" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.004081632653061225" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.04285714285714286" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.004081632653061225" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.02040816326530612" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.0020408163265306124" reward="-0.004804767268157318"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.002109704641350211" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.010548523206751054" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0005274261603375527" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0026371308016877636" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.06381856540084388" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0010548523206751054" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.4340717299578059" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.031118143459915613" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.36023206751054854" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.015822784810126583" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.005274261603375527" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0015822784810126582" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.006856540084388186" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.011075949367088608" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.031118143459915613" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.017932489451476793" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0005274261603375527" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0010548523206751054" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.0026371308016877636" reward="-0.005665463496865304"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0031974420463629096" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0007993605115907274" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.002398081534772182" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.029576338928856916" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0007993605115907274" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.0007993605115907274" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.006394884092725819" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.005595523581135092" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.029576338928856916" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.02238209432454037" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.06794564348521183" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.40367705835331735" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.026378896882494004" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.04636290967226219" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.29576338928856916" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.002398081534772182" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0007993605115907274" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.008792965627498001" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.010391686650679457" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.004796163069544364" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.02478017585931255" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0015987210231814548" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.0015987210231814548" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0007993605115907274" reward="-0.0032136453644472833"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.002398081534772182" reward="-0.0032136453644472833"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0033594624860022394" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.007838745800671893" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Pass.Open.Free" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.005039193729003359" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0011198208286674132" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.007278835386338186" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.009518477043673012" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.014557670772676373" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0022396416573348264" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.010638297872340425" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Pressed" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0022396416573348264" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0005599104143337066" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.002799552071668533" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0011198208286674132" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0011198208286674132" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.09182530795072788" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.008958566629339306" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.07726763717805152" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.019036954087346025" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.45464725643896975" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.06662933930571109" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0016797312430011197" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0033594624860022394" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.03527435610302351" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.016237402015677492" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.006718924972004479" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.020716685330347144" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.06494960806270997" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0341545352743561" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.018477043673012318" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.002799552071668533" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.004479283314669653" reward="-0.004049820686510241"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.00018165304268846503" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00018165304268846503" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0014532243415077202" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0012715712988192551" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.007629427792915531" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.006902815622161671" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0014532243415077202" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0032697547683923707" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.004722979109900091" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0007266121707538601" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.11861943687556767" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004904632152588556" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.13006357856494097" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.007811080835603996" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5057220708446867" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.031970935513169846" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.004178019981834696" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0025431425976385103" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.027611262488646683" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.018710263396911897" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.019981834695731154" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.009990917347865577" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.032152588555858314" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.03923705722070845" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.005994550408719346" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.009264305177111716" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Penalty.Theirs" probability="0.0007266121707538601" reward="0.004410080185661454"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.0027247956403269754" reward="0.004410080185661454"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Marked" probability="0.0003078817733990148" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0003078817733990148" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0006157635467980296" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0024630541871921183" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0003078817733990148" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0003078817733990148" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0006157635467980296" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.010467980295566502" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.002770935960591133" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0024630541871921183" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.01293103448275862" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.011699507389162561" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0012315270935960591" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.009236453201970444" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0003078817733990148" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0003078817733990148" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.005233990147783251" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0040024630541871924" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.011699507389162561" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.06619458128078817" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.011699507389162561" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.01847290640394089" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.14131773399014777" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.044642857142857144" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07450738916256158" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.4356527093596059" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0018472906403940886" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0024630541871921183" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.022167487684729065" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.017549261083743842" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.009544334975369459" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.006157635467980296" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.03479064039408867" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.025554187192118227" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.003694581280788177" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.003694581280788177" reward="-0.003746082316452977"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.002770935960591133" reward="-0.003746082316452977"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.49" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.51" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.4827586206896552" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4827586206896552" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="MatchEnd" probability="0.034482758620689655" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.20161290322580644" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.5026881720430108" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.2956989247311828" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.010416666666666666" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.017361111111111112" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.11805555555555555" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.4305555555555556" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4236111111111111" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.004464285714285714" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8973214285714286" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.09821428571428571" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.00909090909090909" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.00909090909090909" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.5636363636363636" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.15454545454545454" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.2636363636363636" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.MeWithoutChoice.Midfield" probability="0.002" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.164" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.476" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.358" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.0023148148148148147" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.0023148148148148147" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.004629629629629629" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.07175925925925926" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.4513888888888889" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.4398148148148148" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.027777777777777776" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.4782608695652174" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.3695652173913043" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.10869565217391304" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="MatchEnd" probability="0.043478260869565216" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Attack" probability="0.018518518518518517" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.7222222222222222" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.25925925925925924" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Attack" probability="0.5" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Defence" probability="0.4166666666666667" reward="0"/>
  <transition from="Stoppage.Penalty.Ours" action="Restart" to="context.Loose.Midfield" probability="0.08333333333333333" reward="0"/>
</coulomb-mdp>
