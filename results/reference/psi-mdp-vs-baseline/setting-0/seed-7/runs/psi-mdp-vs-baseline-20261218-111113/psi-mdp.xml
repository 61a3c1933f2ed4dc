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
  <state name="Stoppage.Penalty.Ours" terminal="true"/>
  <state name="Stoppage.Penalty.Theirs" terminal="true"/>
  <state name="Stoppage.DroppedBall"/>
  <state name="MatchEnd" terminal="true"/>
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <action name="Restart"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.04" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.12" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.24" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.08" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.2" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.08" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.08" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.12" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.04" reward="0.09112327962324114"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.18181818181818182" reward="0.07504679585725449"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Other.Open.Marked" probability="0.09090909090909091" reward="0.07504679585725449"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.2727272727272727" reward="0.07504679585725449"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.36363636363636365" reward="0.07504679585725449"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.09090909090909091" reward="0.07504679585725449"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2553191489361702" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.02127659574468085" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.0851063829787234" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.02127659574468085" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.14893617021276595" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.1276595744680851" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.10638297872340426" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.02127659574468085" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.02127659574468085" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.1702127659574468" reward="0.004087924411805437"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Ours" probability="0.02127659574468085" reward="0.004087924411805437"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.038461538461538464" reward="0.0018708758037341091"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.038461538461538464" reward="0.0018708758037341091"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.11538461538461539" reward="0.0018708758037341091"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6923076923076923" reward="0.0018708758037341091"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.038461538461538464" reward="0.0018708758037341091"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.07692307692307693" reward="0.0018708758037341091"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.07692307692307693" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.07692307692307693" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Closed.Marked" probability="0.07692307692307693" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.15384615384615385" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.38461538461538464" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.15384615384615385" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.07692307692307693" reward="0.002269034921077149"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.05172413793103448" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Other.Open.Pressed" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.05172413793103448" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.15517241379310345" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.2413793103448276" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05172413793103448" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.20689655172413793" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.034482758620689655" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.08620689655172414" reward="0.02209334034432509"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.Corner.Ours" probability="0.017241379310344827" reward="0.02209334034432509"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Pass.Open.Free" probability="0.022727272727272728" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.20454545454545456" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.045454545454545456" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.36363636363636365" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.022727272727272728" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.3181818181818182" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.022727272727272728" reward="0.003065499726525356"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.4166666666666667" reward="0.03159906414858647"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.08333333333333333" reward="0.03159906414858647"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.08333333333333333" reward="0.03159906414858647"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.4166666666666667" reward="0.03159906414858647"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.007352941176470588" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.08823529411764706" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.09558823529411764" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.04411764705882353" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.16911764705882354" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.08823529411764706" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.15441176470588236" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.007352941176470588" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.007352941176470588" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.03676470588235294" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.014705882352941176" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.03676470588235294" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.125" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.0661764705882353" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.029411764705882353" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.007352941176470588" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.014705882352941176" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.007352941176470588" reward="0.0010977166207491336"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.12307692307692308" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Closed.Pressed" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.3384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Marked" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.12307692307692308" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.03076923076923077" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.07692307692307693" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.16923076923076924" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.03076923076923077" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.015384615384615385" reward="0.0012428097408181842"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.023255813953488372" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.06976744186046512" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.13953488372093023" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.046511627906976744" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.4418604651162791" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.046511627906976744" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Marked" probability="0.023255813953488372" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.09302325581395349" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Teammate.Attack" probability="0.023255813953488372" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.046511627906976744" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.046511627906976744" reward="0.0015065354341578386"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.018518518518518517" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.3888888888888889" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.018518518518518517" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.18518518518518517" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.2037037037037037" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.09259259259259259" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.018518518518518517" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.Teammate.Attack" probability="0.018518518518518517" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.037037037037037035" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.018518518518518517" reward="0.010417865487025084"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.42857142857142855" reward="0.0031196965115426406"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.07142857142857142" reward="0.0031196965115426406"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.07142857142857142" reward="0.0031196965115426406"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.07142857142857142" reward="0.0031196965115426406"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2857142857142857" reward="0.0031196965115426406"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.07142857142857142" reward="0.0031196965115426406"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.05405405405405406" reward="0.003826006368444494"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.05405405405405406" reward="0.003826006368444494"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.7837837837837838" reward="0.003826006368444494"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Closed.Marked" probability="0.02702702702702703" reward="0.003826006368444494"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Teammate.Attack" probability="0.02702702702702703" reward="0.003826006368444494"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.02702702702702703" reward="0.003826006368444494"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.02702702702702703" reward="0.003826006368444494"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.07142857142857142" reward="0.004183984975967374"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.03571428571428571" reward="0.004183984975967374"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.32142857142857145" reward="0.004183984975967374"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.42857142857142855" reward="0.004183984975967374"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.03571428571428571" reward="0.004183984975967374"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.10714285714285714" reward="0.004183984975967374"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.13333333333333333" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Free" probability="0.06666666666666667" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.2" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.06666666666666667" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.06666666666666667" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.26666666666666666" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.2" reward="0.0034658803198856724"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.15384615384615385" reward="0.012474147216555369"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.23076923076923078" reward="0.012474147216555369"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.46153846153846156" reward="0.012474147216555369"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.07692307692307693" reward="0.012474147216555369"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.07692307692307693" reward="0.012474147216555369"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.02531645569620253" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.012658227848101266" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.02531645569620253" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.2911392405063291" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.10126582278481013" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.012658227848101266" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.012658227848101266" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Defence" probability="0.012658227848101266" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.0759493670886076" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.012658227848101266" reward="0.02468168285133977"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.4177215189873418" reward="0.02468168285133977"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.00625" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.00625" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.025" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.00625" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.05" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.28125" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Closed.Pressed" probability="0.00625" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.24375" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.0125" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.00625" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.06875" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.075" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.0125" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.0375" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.0375" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.01875" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.01875" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.08125" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.00625" reward="0.0012756324982558453"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.0641025641025641" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Free" probability="0.01282051282051282" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.2692307692307692" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.038461538461538464" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.11538461538461539" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.02564102564102564" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.01282051282051282" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.1794871794871795" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.1282051282051282" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.1282051282051282" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.01282051282051282" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.01282051282051282" reward="4.640652953968979e-05"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Shot.Open.Marked" probability="0.03125" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.40625" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.0625" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Closed.Marked" probability="0.03125" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.15625" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.03125" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.09375" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.09375" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.0625" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.03125" reward="0.00456512863065675"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.234375" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.03125" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.359375" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.25" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.078125" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.015625" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.KickOff.Theirs" probability="0.015625" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.015625" reward="-0.0009467342960419895"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.017241379310344827" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.09195402298850575" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.07471264367816093" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.1206896551724138" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Closed.Free" probability="0.011494252873563218" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Pressed" probability="0.005747126436781609" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.3275862068965517" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.017241379310344827" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.005747126436781609" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.005747126436781609" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.022988505747126436" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.10919540229885058" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.1724137931034483" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.005747126436781609" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.005747126436781609" reward="0.00887834892882049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.Corner.Theirs" probability="0.005747126436781609" reward="0.00887834892882049"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.00980392156862745" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.0392156862745098" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.00980392156862745" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.12745098039215685" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.0196078431372549" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.049019607843137254" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.049019607843137254" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.0784313725490196" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.12745098039215685" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.00980392156862745" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.0196078431372549" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.00980392156862745" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.20588235294117646" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.11764705882352941" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.0196078431372549" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.08823529411764706" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.00980392156862745" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.00980392156862745" reward="-0.002947741256356392"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.015706806282722512" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.06282722513089005" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.225130890052356" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.06806282722513089" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.07329842931937172" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.08900523560209424" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.14136125654450263" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.020942408376963352" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.07853403141361257" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.08376963350785341" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.015706806282722512" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.06282722513089005" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.010471204188481676" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Ours" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.015706806282722512" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.Corner.Theirs" probability="0.005235602094240838" reward="0.006736366410792177"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.03" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.05" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.18" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.01" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.28" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.05" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.13" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.07" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.11" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.01" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.03" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.02" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.02" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.Corner.Theirs" probability="0.01" reward="0.0046548582230803775"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.012345679012345678" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.12345679012345678" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3950617283950617" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.14814814814814814" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.20987654320987653" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.024691358024691357" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.037037037037037035" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Teammate.Defence" probability="0.012345679012345678" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Teammate.Midfield" probability="0.012345679012345678" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.012345679012345678" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.Corner.Theirs" probability="0.012345679012345678" reward="0.003247903881722731"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.008547008547008548" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.11965811965811966" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.39316239316239315" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.13675213675213677" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.23931623931623933" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.017094017094017096" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.03418803418803419" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.02564102564102564" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.008547008547008548" reward="0.006157822335190943"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.017094017094017096" reward="0.006157822335190943"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.04225352112676056" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.18309859154929578" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.2112676056338028" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.028169014084507043" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.29577464788732394" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.028169014084507043" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.07042253521126761" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.028169014084507043" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="MatchEnd" probability="0.014084507042253521" reward="-0.0006024509594083123"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Marked" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.03723404255319149" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.010638297872340425" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0797872340425532" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.015957446808510637" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.015957446808510637" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.3829787234042553" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.03723404255319149" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.11702127659574468" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Midfield" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.13829787234042554" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Midfield" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.005319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.031914893617021274" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.05319148936170213" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.031914893617021274" reward="-0.007464564256593256"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.005076142131979695" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.01015228426395939" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.005076142131979695" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.1065989847715736" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.050761421319796954" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.01015228426395939" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.13705583756345177" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.05583756345177665" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.005076142131979695" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.02030456852791878" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.015228426395939087" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.38071065989847713" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Defence" probability="0.005076142131979695" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.015228426395939087" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.05583756345177665" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.08629441624365482" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01015228426395939" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02030456852791878" reward="-0.001746177388635015"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.005076142131979695" reward="-0.001746177388635015"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.001321003963011889" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.001321003963011889" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.001321003963011889" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.001321003963011889" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.001321003963011889" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.5772787318361955" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.019815059445178335" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.06605019815059446" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.003963011889035667" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.2192866578599736" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.007926023778071334" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.002642007926023778" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.003963011889035667" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.019815059445178335" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01453104359313078" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.02774108322324967" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.017173051519154558" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.001321003963011889" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.005284015852047556" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0066050198150594455" reward="0.0018125755172241518"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0009722897423432182" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0014584346135148275" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0019445794846864365" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0019445794846864365" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6037919299951385" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.03986387943607195" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.07194944093339815" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.17890131259115216" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.0053475935828877" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.008750607681088965" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.012639766650461837" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.01652892561983471" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0004861448711716091" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.022848808945065628" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0009722897423432182" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.01166747690811862" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.003889158969372873" reward="0.0022512168337133318"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.16515151515151516" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.07424242424242425" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.42272727272727273" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.022727272727272728" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.007575757575757576" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.05454545454545454" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.045454545454545456" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.010606060606060607" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.1303030303030303" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.006060606060606061" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.006060606060606061" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.010606060606060607" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.010606060606060607" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0015151515151515152" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.01818181818181818" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.010606060606060607" reward="0.002957923218944395"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.0030303030303030303" reward="0.002957923218944395"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0036231884057971015" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0036231884057971015" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.0018115942028985507" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0018115942028985507" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.028985507246376812" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0036231884057971015" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.007246376811594203" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0036231884057971015" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.050724637681159424" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.009057971014492754" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.33695652173913043" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.09057971014492754" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.28442028985507245" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.06521739130434782" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0018115942028985507" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.016304347826086956" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.019927536231884056" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.009057971014492754" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.005434782608695652" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.021739130434782608" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0018115942028985507" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.028985507246376812" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0036231884057971015" reward="-0.007067900028383741"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0010422094841063053" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.001563314226159458" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005211047420531526" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0005211047420531526" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.01354872329338197" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0005211047420531526" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.005211047420531527" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.07451797811360084" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004168837936425221" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.4116727462219906" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.026055237102657634" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.34809796769150597" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.012506513809275664" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.006253256904637832" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001563314226159458" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.005732152162584679" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.011464304325169358" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.047420531526836895" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0005211047420531526" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.020323084940072955" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.001563314226159458" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0026055237102657635" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.0026055237102657635" reward="-0.006517812047076234"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0008658008658008658" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.004329004329004329" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.003463203463203463" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.02857142857142857" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0008658008658008658" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0008658008658008658" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004329004329004329" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.006060606060606061" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.006060606060606061" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.02943722943722944" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.02683982683982684" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.05367965367965368" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.3670995670995671" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.02683982683982684" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.050216450216450215" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.3220779220779221" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.003463203463203463" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.006060606060606061" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01471861471861472" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.01038961038961039" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0008658008658008658" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.01645021645021645" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.009523809523809525" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.DroppedBall" probability="0.0008658008658008658" reward="-0.005248521589926752"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.006060606060606061" reward="-0.005248521589926752"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0010131712259371835" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.005572441742654508" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.004559270516717325" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.001519756838905775" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.008611955420466059" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.005572441742654508" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.014690982776089158" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.004559270516717325" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.011144883485309016" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Pressed" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Pressed" probability="0.0010131712259371835" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Marked" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0010131712259371835" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0035460992907801418" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.001519756838905775" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.07497467071935157" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.007598784194528876" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.09017223910840932" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.019756838905775075" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4787234042553192" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.07244174265450862" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.00303951367781155" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.019250253292806486" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.024822695035460994" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.010638297872340425" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.015704154002026342" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.06028368794326241" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.03090172239108409" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.016210739614994935" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.001519756838905775" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0010131712259371835" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.0005065856129685917" reward="-0.001861538272078575"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00017094017094017094" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0011965811965811966" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005128205128205128" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.004786324786324786" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.005982905982905983" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0005128205128205128" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.002564102564102564" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Closed.Pressed" probability="0.00017094017094017094" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0056410256410256415" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00017094017094017094" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.09418803418803419" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0041025641025641026" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.1335042735042735" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0071794871794871795" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5422222222222223" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.03333333333333333" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.003418803418803419" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0010256410256410256" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01641025641025641" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.024786324786324785" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.018461538461538463" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.013846153846153847" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.02547008547008547" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.04290598290598291" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.005128205128205128" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0071794871794871795" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0008547008547008547" reward="0.003076645161911836"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.004273504273504274" reward="0.003076645161911836"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0009606147934678194" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0009606147934678194" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0009606147934678194" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0003202049311559398" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0006404098623118795" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.001280819724623759" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.008005123278898496" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.002241434518091579" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.001280819724623759" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.012167787383925712" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.012487992315081652" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.002241434518091579" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.009606147934678195" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.0003202049311559398" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0003202049311559398" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004803073967339097" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.005763688760806916" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.01408901697086135" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.059878322126160746" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.013768812039705411" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.018892090938200448" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.14153057957092538" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.045789305155299394" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07332692923471021" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.42459173871277617" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.004803073967339097" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.003202049311559398" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.022414345180915785" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.03426192763368556" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.011847582452769772" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008965738072366315" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.030419468459814282" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.021773935318603905" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.004162664105027218" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0006404098623118795" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.DroppedBall" probability="0.0006404098623118795" reward="-0.0051714493472658565"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.0006404098623118795" reward="-0.0051714493472658565"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.27816901408450706" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.4119718309859155" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.29577464788732394" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.014084507042253521" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.007211538461538462" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.007211538461538462" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.014423076923076924" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.10336538461538461" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.46153846153846156" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3870192307692308" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.019230769230769232" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.014084507042253521" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8556338028169014" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.11619718309859155" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.014084507042253521" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.00847457627118644" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.00847457627118644" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.4576271186440678" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.2076271186440678" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3177966101694915" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.MeWithoutChoice.Attack" probability="0.0045871559633027525" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.19954128440366972" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.46559633027522934" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.3211009174311927" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.009174311926605505" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.012396694214876033" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.004132231404958678" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.08264462809917356" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5516528925619835" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.34917355371900827" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.5089285714285714" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.3482142857142857" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.14285714285714285" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Attack" probability="0.010869565217391304" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.7934782608695652" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.1956521739130435" reward="0"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="context.Loose.Attack" probability="0.3333333333333333" reward="0"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="context.Loose.Midfield" probability="0.16666666666666666" reward="0"/>
</coulomb-mdp>
