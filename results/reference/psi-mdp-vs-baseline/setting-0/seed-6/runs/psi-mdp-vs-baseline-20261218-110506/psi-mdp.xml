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
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.021739130434782608" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.10869565217391304" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.21739130434782608" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.34782608695652173" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.021739130434782608" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.021739130434782608" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.043478260869565216" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.043478260869565216" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.043478260869565216" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.13043478260869565" reward="0.03827305268008727"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.2727272727272727" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.09090909090909091" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Pressed" probability="0.09090909090909091" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Marked" probability="0.18181818181818182" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.09090909090909091" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Stoppage.FreeKick.Ours" probability="0.09090909090909091" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.18181818181818182" reward="0.0011482144917491202"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.058823529411764705" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Pass.Open.Free" probability="0.058823529411764705" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.058823529411764705" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.058823529411764705" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.6470588235294118" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.058823529411764705" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.Corner.Ours" probability="0.058823529411764705" reward="0.057468307561178066"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.7368421052631579" reward="0.0024850754788346193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.05263157894736842" reward="0.0024850754788346193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.05263157894736842" reward="0.0024850754788346193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.05263157894736842" reward="0.0024850754788346193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.05263157894736842" reward="0.0024850754788346193"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.05263157894736842" reward="0.0024850754788346193"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2857142857142857" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.02040816326530612" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.12244897959183673" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.14285714285714285" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.04081632653061224" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.08163265306122448" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.04081632653061224" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.10204081632653061" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.08163265306122448" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.02040816326530612" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.02040816326530612" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.02040816326530612" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Ours" probability="0.02040816326530612" reward="-0.004570572303796011"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Shot.Open.Pressed" probability="0.21739130434782608" reward="0.007006605343670671"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Shot.Closed.Pressed" probability="0.043478260869565216" reward="0.007006605343670671"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.043478260869565216" reward="0.007006605343670671"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Marked" probability="0.043478260869565216" reward="0.007006605343670671"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.043478260869565216" reward="0.007006605343670671"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.43478260869565216" reward="0.007006605343670671"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.17391304347826086" reward="0.007006605343670671"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.08333333333333333" reward="0.010914918619555668"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.08333333333333333" reward="0.010914918619555668"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.16666666666666666" reward="0.010914918619555668"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.08333333333333333" reward="0.010914918619555668"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.08333333333333333" reward="0.010914918619555668"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.5" reward="0.010914918619555668"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.26666666666666666" reward="0.008395629541732575"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.2" reward="0.008395629541732575"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.06666666666666667" reward="0.008395629541732575"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.4" reward="0.008395629541732575"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.06666666666666667" reward="0.008395629541732575"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.2037037037037037" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.16666666666666666" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.018518518518518517" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.2777777777777778" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.037037037037037035" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.12962962962962962" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.07407407407407407" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.07407407407407407" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.018518518518518517" reward="0.00149933314504533"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.06666666666666667" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.06666666666666667" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.13333333333333333" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.06666666666666667" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.06666666666666667" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.06666666666666667" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3333333333333333" reward="0.008035873745234427"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.2" reward="0.008035873745234427"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.0625" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.1875" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.4375" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.0625" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.125" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.0625" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.0625" reward="0.0024962520650802372"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Near.Pass.Open.Marked" probability="0.07692307692307693" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.07692307692307693" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Pressed" probability="0.3076923076923077" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Free" probability="0.15384615384615385" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.23076923076923078" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.07692307692307693" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.07692307692307693" reward="0.0012299284709122718"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.3103448275862069" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.034482758620689655" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.1206896551724138" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Closed.Free" probability="0.017241379310344827" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.3793103448275862" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.08620689655172414" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.034482758620689655" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.017241379310344827" reward="0.0035801490382999196"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.09090909090909091" reward="-0.0014691317997143868"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.36363636363636365" reward="-0.0014691317997143868"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.5454545454545454" reward="-0.0014691317997143868"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.10759493670886076" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.05063291139240506" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.012658227848101266" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.0379746835443038" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.17088607594936708" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.06962025316455696" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.08860759493670886" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.012658227848101266" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.0189873417721519" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.12025316455696203" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.012658227848101266" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.04430379746835443" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.10126582278481013" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.08227848101265822" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.006329113924050633" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.012658227848101266" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.03164556962025317" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.012658227848101266" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Ours" probability="0.006329113924050633" reward="0.01570454478162417"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.1111111111111111" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.05555555555555555" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.05555555555555555" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.16666666666666666" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.05555555555555555" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.3888888888888889" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.05555555555555555" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.1111111111111111" reward="0.010743139126434322"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.020833333333333332" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.10416666666666667" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.041666666666666664" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Pressed" probability="0.020833333333333332" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.041666666666666664" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.4375" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.041666666666666664" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.020833333333333332" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.14583333333333334" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Teammate.Attack" probability="0.020833333333333332" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.041666666666666664" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Ours" probability="0.020833333333333332" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.041666666666666664" reward="0.004343527554900971"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.3541666666666667" reward="0.0009169011860197801"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.4583333333333333" reward="0.0009169011860197801"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.125" reward="0.0009169011860197801"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.041666666666666664" reward="0.0009169011860197801"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.020833333333333332" reward="0.0009169011860197801"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.0625" reward="0.019558278826505168"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.125" reward="0.019558278826505168"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.125" reward="0.019558278826505168"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.6875" reward="0.019558278826505168"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.0625" reward="-0.005172812180389924"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.0625" reward="-0.005172812180389924"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.8125" reward="-0.005172812180389924"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.0625" reward="-0.005172812180389924"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.07407407407407407" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.07407407407407407" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.3333333333333333" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.4074074074074074" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.037037037037037035" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.037037037037037035" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.037037037037037035" reward="-0.0046131873621248504"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.10344827586206896" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.011494252873563218" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.1839080459770115" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.011494252873563218" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.2988505747126437" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.1839080459770115" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.011494252873563218" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.04597701149425287" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.08045977011494253" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.06896551724137931" reward="0.011137439134661382"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.07894736842105263" reward="0.024026207471836064"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.2894736842105263" reward="0.024026207471836064"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.10526315789473684" reward="0.024026207471836064"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.13157894736842105" reward="0.024026207471836064"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.3684210526315789" reward="0.024026207471836064"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.02631578947368421" reward="0.024026207471836064"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.09433962264150944" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.031446540880503145" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.2389937106918239" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.2138364779874214" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.012578616352201259" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.11949685534591195" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.10062893081761007" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.031446540880503145" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.018867924528301886" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.031446540880503145" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.06289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.KickOff.Ours" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.006289308176100629" reward="-0.000806000886099387"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.25" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Closed.Pressed" probability="0.0625" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.1875" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.0625" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.0625" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.125" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.125" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.125" reward="-0.006408402613909958"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.008695652173913044" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.017391304347826087" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.2956521739130435" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.0782608695652174" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.1391304347826087" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.02608695652173913" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.20869565217391303" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.11304347826086956" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.0782608695652174" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.02608695652173913" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.008695652173913044" reward="0.0009588403297711466"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Mid.Pass.Open.Marked" probability="0.03125" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.34375" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.0625" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.0625" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.125" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.09375" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.125" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.125" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="MatchEnd" probability="0.03125" reward="0.004177331897405879"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.013888888888888888" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.19444444444444445" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.041666666666666664" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.375" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.2916666666666667" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.041666666666666664" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.013888888888888888" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Opponent.Midfield" probability="0.013888888888888888" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.013888888888888888" reward="-0.002010880662381068"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.009302325581395349" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.13488372093023257" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Pressed" probability="0.009302325581395349" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.11162790697674418" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.06046511627906977" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.26976744186046514" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.009302325581395349" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.037209302325581395" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.009302325581395349" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Defence" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.12558139534883722" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.18604651162790697" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.004651162790697674" reward="0.008021371545680922"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.04310344827586207" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.21551724137931033" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.034482758620689655" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.02586206896551724" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.0603448275862069" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.017241379310344827" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.06896551724137931" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.1206896551724138" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.034482758620689655" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.1206896551724138" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.13793103448275862" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.05172413793103448" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.KickOff.Ours" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.008620689655172414" reward="0.004796650651394938"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.006535947712418301" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.006535947712418301" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.0457516339869281" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.19607843137254902" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.026143790849673203" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.1503267973856209" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.05228758169934641" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.032679738562091505" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.13071895424836602" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.006535947712418301" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.0196078431372549" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.0718954248366013" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.1503267973856209" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.0392156862745098" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.0392156862745098" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.006535947712418301" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.013071895424836602" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.Corner.Theirs" probability="0.006535947712418301" reward="0.00710995662278573"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.009259259259259259" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.037037037037037035" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.018518518518518517" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.21296296296296297" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.037037037037037035" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.2222222222222222" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.05555555555555555" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.1574074074074074" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.027777777777777776" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.17592592592592593" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Teammate.Midfield" probability="0.009259259259259259" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.009259259259259259" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.KickOff.Theirs" probability="0.009259259259259259" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Ours" probability="0.009259259259259259" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.009259259259259259" reward="0.0010520043198801415"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.024154589371980676" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.07246376811594203" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4396135265700483" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.1497584541062802" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.2028985507246377" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.024154589371980676" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.014492753623188406" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.024154589371980676" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Attack" probability="0.004830917874396135" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.004830917874396135" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.028985507246376812" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.00966183574879227" reward="0.004328770013516228"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.18181818181818182" reward="-0.0002585350553411829"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.09090909090909091" reward="-0.0002585350553411829"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.36363636363636365" reward="-0.0002585350553411829"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.09090909090909091" reward="-0.0002585350553411829"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.18181818181818182" reward="-0.0002585350553411829"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.09090909090909091" reward="-0.0002585350553411829"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.025974025974025976" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.06493506493506493" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Closed.Marked" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.025974025974025976" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.18181818181818182" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.07792207792207792" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Shot.Open.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Pass.Open.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.2987012987012987" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.05194805194805195" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.025974025974025976" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.09090909090909091" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.012987012987012988" reward="0.00258374252136297"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0106951871657754" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.06417112299465241" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0106951871657754" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.026737967914438502" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.058823529411764705" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0213903743315508" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0106951871657754" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.37967914438502676" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0213903743315508" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.0053475935828877" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.09090909090909091" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Midfield" probability="0.016042780748663103" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.15508021390374332" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Midfield" probability="0.0053475935828877" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.026737967914438502" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.026737967914438502" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0106951871657754" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0106951871657754" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0427807486631016" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.0053475935828877" reward="-0.00441188697587895"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.008097165991902834" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.008097165991902834" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.012145748987854251" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0728744939271255" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.048582995951417005" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.008097165991902834" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.07692307692307693" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.05263157894736842" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.008097165991902834" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.024291497975708502" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.4534412955465587" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Defence" probability="0.004048582995951417" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.044534412955465584" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.08906882591093117" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.016194331983805668" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02834008097165992" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.03643724696356275" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.004048582995951417" reward="-0.004010609792191636"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.004048582995951417" reward="-0.004010609792191636"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.0011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.004651162790697674" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.6104651162790697" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.05232558139534884" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.004651162790697674" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.19186046511627908" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0069767441860465115" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0011627906976744186" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.00813953488372093" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.019767441860465116" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.015116279069767442" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.03372093023255814" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.018604651162790697" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.002325581395348837" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.009302325581395349" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0034883720930232558" reward="0.0030603592969207743"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0004385964912280702" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0004385964912280702" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0008771929824561404" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.002631578947368421" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0017543859649122807" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0004385964912280702" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0017543859649122807" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6074561403508771" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.02631578947368421" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.05964912280701754" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0021929824561403508" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.19780701754385965" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.005701754385964913" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0013157894736842105" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0061403508771929825" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.015789473684210527" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.017105263157894738" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0013157894736842105" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.018859649122807017" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.0008771929824561404" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.015789473684210527" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0013157894736842105" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.011403508771929825" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.002631578947368421" reward="0.00408798451826815"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.002793296089385475" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.0013966480446927375" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.002793296089385475" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0013966480446927375" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.14804469273743018" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.07402234636871509" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.4371508379888268" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.00558659217877095" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.055865921787709494" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.04189944134078212" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.009776536312849162" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.15921787709497207" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.00558659217877095" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.009776536312849162" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.015363128491620111" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.002793296089385475" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0013966480446927375" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.009776536312849162" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.0013966480446927375" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.012569832402234637" reward="0.006020985287083823"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.0013966480446927375" reward="0.006020985287083823"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.002178649237472767" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.013071895424836602" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.006535947712418301" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.002178649237472767" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.04139433551198257" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.002178649237472767" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.002178649237472767" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.002178649237472767" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.030501089324618737" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.013071895424836602" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.32461873638344224" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.11546840958605664" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.3093681917211329" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.06318082788671024" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.002178649237472767" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.010893246187363835" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.017429193899782137" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.006535947712418301" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008714596949891068" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.015250544662309368" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.010893246187363835" reward="-0.007299747933395365"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0005515719801434088" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.003309431880860452" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005515719801434088" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.009928295642581356" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00827357970215113" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0005515719801434088" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.06508549365692223" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0027578599007170436" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.42029784886927746" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.03033645890788748" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.3359073359073359" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.019305019305019305" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.005515719801434087" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0011031439602868175" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.006618863761720904" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.011583011583011582" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.041919470490899065" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0027578599007170436" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.024269167126309985" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0011031439602868175" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.002206287920573635" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.002206287920573635" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.003861003861003861" reward="-0.00449690494353883"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.004583651642475172" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.023682200152788387" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004583651642475172" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.006875477463712758" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.007639419404125287" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.02826585179526356" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.03666921313980138" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.061879297173414824" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.4110007639419404" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.029793735676088617" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.04354469060351413" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.28036669213139803" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0030557677616501145" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0038197097020626434" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.002291825821237586" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.013750954927425516" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.007639419404125287" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.023682200152788387" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0015278838808250573" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.0007639419404125286" reward="-0.003258893846373287"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.006230529595015576" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.004153686396677051" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Marked" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.003115264797507788" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Marked" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.001557632398753894" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.008826583592938734" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.006749740394600207" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Closed.Free" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.021806853582554516" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.002596053997923157" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.008826583592938734" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.001557632398753894" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Closed.Pressed" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Free" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0010384215991692627" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0020768431983385254" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.08982346832814123" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.011941848390446522" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.07424714434060228" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.01557632398753894" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.46780893042575283" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.08099688473520249" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0005192107995846313" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0020768431983385254" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01973001038421599" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01973001038421599" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.009865005192107996" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.024922118380062305" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.06645898234683281" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.028037383177570093" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.009865005192107996" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.002596053997923157" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.0036344755970924196" reward="-0.007144404177443293"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.0003630422944273008" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0009076057360682519" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0012706480304955528" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.005990197858050463" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.004174986385913959" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0010891268832819024" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0029043383554184063" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0049010709747685606" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0007260845888546016" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.11798874568887276" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004174986385913959" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.13033218369940097" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.00943909965510982" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5144309312034852" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.028680341259756763" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.004174986385913959" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.002359774913777455" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.020330368487928845" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02686512978762026" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.020148847340715193" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.011072789980032674" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.026320566345979308" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0464694136866945" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.005082592121982211" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.0063532401524777635" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.0034489017970593576" reward="0.0035605344827174916"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0006224712107065049" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0006224712107065049" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0006224712107065049" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0009337068160597573" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0006224712107065049" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0006224712107065049" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0003112356053532524" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.0003112356053532524" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.01027077497665733" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.001556178026766262" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.002178649237472767" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.013071895424836602" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.014005602240896359" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.001556178026766262" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.008403361344537815" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0003112356053532524" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0006224712107065049" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0056022408963585435" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.005913476501711796" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.014316837846249611" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.0718954248366013" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.011826953003423592" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.01680672268907563" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.14534702769996888" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.04637410519763461" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.06909430438842204" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.4304388422035481" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0024898848428260194" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0018674136321195146" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01805166511048864" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.025521319638966696" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.010582010582010581" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.004357298474945534" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.03299097416744476" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02054154995331466" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.0034235916588857764" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.0009337068160597573" reward="-0.0031501410094085815"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.004979769685652039" reward="-0.0031501410094085815"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.20253164556962025" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.5126582278481012" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.2848101265822785" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.01" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.1025" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.4925" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.375" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.02" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8692307692307693" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.11538461538461539" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.015384615384615385" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.029166666666666667" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.0125" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.5458333333333333" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.12916666666666668" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.2833333333333333" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Teammate.Attack" probability="0.0021551724137931034" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Teammate.Defence" probability="0.004310344827586207" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.1875" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.41379310344827586" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.3922413793103448" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.008771929824561403" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.08552631578947369" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.5394736842105263" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.36622807017543857" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.4473684210526316" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.34210526315789475" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.15789473684210525" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="MatchEnd" probability="0.05263157894736842" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.7" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3" reward="0"/>
</coulomb-mdp>
