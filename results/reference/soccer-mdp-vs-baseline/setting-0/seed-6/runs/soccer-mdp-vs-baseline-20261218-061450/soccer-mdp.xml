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
  <state name="Opponent/Attack/At/Ahead"/>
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
  <state name="Opponent/Midfield/At/Ahead" terminal="true"/>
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
  <state name="Loose/Attack/Near/Behind" terminal="true"/>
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
  <state name="Loose/Midfield/Near/Behind" terminal="true"/>
  <state name="Loose/Midfield/Mid/Ahead"/>
  <state name="Loose/Midfield/Mid/Side"/>
  <state name="Loose/Midfield/Mid/Behind" terminal="true"/>
  <state name="Loose/Midfield/Far/Ahead"/>
  <state name="Loose/Midfield/Far/Side" terminal="true"/>
  <state name="Loose/Midfield/Far/Behind" terminal="true"/>
  <state name="MatchEnd" terminal="true"/>
  <action name="Shoot"/>
  <action name="Pass"/>
  <action name="Dribble"/>
  <action name="GotoGoal"/>
  <action name="GotoBall"/>
  <action name="Intercept"/>
  <action name="Support"/>
  <action name="MarkOpponent"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6571428571428571" reward="5.568149091208801e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.017142857142857144" reward="5.568149091208801e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.045714285714285714" reward="5.568149091208801e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.011428571428571429" reward="5.568149091208801e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.08571428571428572" reward="5.568149091208801e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.005714285714285714" reward="5.568149091208801e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.17714285714285713" reward="5.568149091208801e-05"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6482758620689655" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.034482758620689655" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.06896551724137931" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.006896551724137931" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.020689655172413793" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.006896551724137931" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.20689655172413793" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.006896551724137931" reward="-0.001329579616988052"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7979669631512071" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.011435832274459974" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.02795425667090216" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0038119440914866584" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.02795425667090216" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0012706480304955528" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.12833545108005082" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.0012706480304955528" reward="-0.0005017414888244837"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.8933333333333333" reward="-0.0018662192149235515"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.013333333333333334" reward="-0.0018662192149235515"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.013333333333333334" reward="-0.0018662192149235515"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.05333333333333334" reward="-0.0018662192149235515"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.02666666666666667" reward="-0.0018662192149235515"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.711864406779661" reward="-0.005097413342703537"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.03389830508474576" reward="-0.005097413342703537"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.05084745762711865" reward="-0.005097413342703537"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.1694915254237288" reward="-0.005097413342703537"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.03389830508474576" reward="-0.005097413342703537"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.022727272727272728" reward="-0.0038265766957549545"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7954545454545454" reward="-0.0038265766957549545"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.022727272727272728" reward="-0.0038265766957549545"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.022727272727272728" reward="-0.0038265766957549545"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.13636363636363635" reward="-0.0038265766957549545"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.00487012987012987" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.006493506493506494" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7678571428571429" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.056818181818181816" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.01461038961038961" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.0016233766233766235" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.0016233766233766235" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.003246753246753247" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.1331168831168831" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.00487012987012987" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.00487012987012987" reward="0.000313338208012408"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.023809523809523808" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.031746031746031744" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7619047619047619" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.007936507936507936" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.06349206349206349" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.007936507936507936" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/Near/Side" probability="0.007936507936507936" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.007936507936507936" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.03968253968253968" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.03968253968253968" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.007936507936507936" reward="9.418385086635038e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.02564102564102564" reward="-0.00258536169881149"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.02564102564102564" reward="-0.00258536169881149"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6923076923076923" reward="-0.00258536169881149"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.05128205128205128" reward="-0.00258536169881149"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.10256410256410256" reward="-0.00258536169881149"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.07692307692307693" reward="-0.00258536169881149"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Side" probability="0.02564102564102564" reward="-0.00258536169881149"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.2727272727272727" reward="0.0019226780373444322"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.18181818181818182" reward="0.0019226780373444322"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.09090909090909091" reward="0.0019226780373444322"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.09090909090909091" reward="0.0019226780373444322"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Opponent/Attack/At/Ahead" probability="0.09090909090909091" reward="0.0019226780373444322"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.2727272727272727" reward="0.0019226780373444322"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.0967741935483871" reward="0.003785268030849212"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2903225806451613" reward="0.003785268030849212"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.03225806451612903" reward="0.003785268030849212"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2903225806451613" reward="0.003785268030849212"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06451612903225806" reward="0.003785268030849212"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.22580645161290322" reward="0.003785268030849212"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.05714285714285714" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6285714285714286" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.009523809523809525" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.047619047619047616" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.009523809523809525" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.23809523809523808" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.009523809523809525" reward="-0.00013971164320877798"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.07692307692307693" reward="-0.0008831304925724358"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.6153846153846154" reward="-0.0008831304925724358"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.07692307692307693" reward="-0.0008831304925724358"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.23076923076923078" reward="-0.0008831304925724358"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.375" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.16666666666666666" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.16666666666666666" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.041666666666666664" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.125" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.041666666666666664" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.00013459698850086296"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.15789473684210525" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.18421052631578946" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.05263157894736842" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3157894736842105" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.18421052631578946" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02631578947368421" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.02631578947368421" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Side" probability="0.02631578947368421" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.02631578947368421" reward="-0.0005659132932476196"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.25" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.041666666666666664" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.25" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.08333333333333333" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.08333333333333333" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.125" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.041666666666666664" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.041666666666666664" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.041666666666666664" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/At/Side" probability="0.041666666666666664" reward="-4.676483350787812e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.125" reward="-0.01356227920190438"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.5625" reward="-0.01356227920190438"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0625" reward="-0.01356227920190438"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.1875" reward="-0.01356227920190438"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.0625" reward="-0.01356227920190438"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.02564102564102564" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.1282051282051282" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.07692307692307693" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.07692307692307693" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.01282051282051282" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.11538461538461539" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Behind" probability="0.01282051282051282" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.038461538461538464" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.01282051282051282" reward="-0.0004087589282356484"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.0037174721189591076" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.022304832713754646" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.011152416356877323" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4646840148698885" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.10037174721189591" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2936802973977695" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0037174721189591076" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.011152416356877323" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.022304832713754646" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05204460966542751" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0037174721189591076" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.0037174721189591076" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.007434944237918215" reward="-0.0018938606198127923"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.4883720930232558" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.09302325581395349" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.20930232558139536" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.06976744186046512" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.023255813953488372" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06976744186046512" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Near/Side" probability="0.023255813953488372" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.023255813953488372" reward="-0.0005767928251320685"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.010752688172043012" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.010752688172043012" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3333333333333333" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.17204301075268819" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.021505376344086023" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3118279569892473" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.06451612903225806" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.010752688172043012" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.043010752688172046" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.021505376344086023" reward="-0.0003800521187637429"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05555555555555555" reward="-0.0002391631636960752"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.8611111111111112" reward="-0.0002391631636960752"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.05555555555555555" reward="-0.0002391631636960752"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.013888888888888888" reward="-0.0002391631636960752"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.013888888888888888" reward="-0.0002391631636960752"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.05263157894736842" reward="-3.140391775357959e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.9122807017543859" reward="-3.140391775357959e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.03508771929824561" reward="-3.140391775357959e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.017921146953405017" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7813620071684588" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.007168458781362007" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.053763440860215055" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08960573476702509" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0035842293906810036" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.035842293906810034" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.007168458781362007" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0035842293906810036" reward="0.00021570807901430332"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.02333804809052334" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.002828854314002829" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8415841584158416" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.006364922206506365" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.04101838755304102" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05233380480905234" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0007072135785007072" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.0014144271570014145" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.02263083451202263" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Side" probability="0.0007072135785007072" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.0014144271570014145" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.002828854314002829" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.002828854314002829" reward="0.00045166570665649956"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.04" reward="-0.004264449774130517"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.68" reward="-0.004264449774130517"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.16" reward="-0.004264449774130517"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04" reward="-0.004264449774130517"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.04" reward="-0.004264449774130517"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.04" reward="-0.004264449774130517"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.09090909090909091" reward="-0.0005938299863654093"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.7272727272727273" reward="-0.0005938299863654093"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.13636363636363635" reward="-0.0005938299863654093"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.045454545454545456" reward="-0.0005938299863654093"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.11049723756906077" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7182320441988951" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.0055248618784530384" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.0055248618784530384" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.11049723756906077" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.04419889502762431" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.0055248618784530384" reward="4.366722318280257e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.07223476297968397" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7358916478555305" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.002257336343115124" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.002257336343115124" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.006772009029345372" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.13544018058690746" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.045146726862302484" reward="0.0007094489305444272"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.7391304347826086" reward="-0.0003544290033019116"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.21739130434782608" reward="-0.0003544290033019116"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.043478260869565216" reward="-0.0003544290033019116"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.35135135135135137" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Side" probability="0.013513513513513514" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.013513513513513514" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.02702702702702703" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.10810810810810811" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.10810810810810811" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.20270270270270271" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.08108108108108109" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.013513513513513514" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.04054054054054054" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.02702702702702703" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.013513513513513514" reward="-0.0010281384212658749"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.05555555555555555" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.05555555555555555" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.3333333333333333" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2222222222222222" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.2222222222222222" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.05555555555555555" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.05555555555555555" reward="-0.0011479202679165737"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.02127659574468085" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.010638297872340425" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.010638297872340425" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05319148936170213" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.02127659574468085" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07446808510638298" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.0425531914893617" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.010638297872340425" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.43617021276595747" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.07446808510638298" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.010638297872340425" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1595744680851064" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.02127659574468085" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05319148936170213" reward="0.00034802902711041805"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.007575757575757576" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.007575757575757576" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.007575757575757576" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.022727272727272728" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.045454545454545456" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.03787878787878788" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.44696969696969696" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.09848484848484848" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.007575757575757576" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.25" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.045454545454545456" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.015151515151515152" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.007575757575757576" reward="-0.00010913691502377571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.06666666666666667" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.06666666666666667" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.2" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.13333333333333333" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.26666666666666666" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.13333333333333333" reward="-0.0001578121990058193"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.018518518518518517" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.018518518518518517" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.018518518518518517" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.018518518518518517" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.25925925925925924" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.18518518518518517" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2777777777777778" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.07407407407407407" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.037037037037037035" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.07407407407407407" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.018518518518518517" reward="0.0016728130933193293"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.03854389721627409" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.13062098501070663" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.13062098501070663" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.008565310492505354" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.5931477516059958" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.017130620985010708" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.014989293361884369" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0021413276231263384" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.04068522483940043" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.004282655246252677" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.006423982869379015" reward="-5.0587622379720984e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.011764705882352941" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.08235294117647059" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.08235294117647059" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.09411764705882353" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.023529411764705882" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6235294117647059" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.011764705882352941" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.011764705882352941" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.011764705882352941" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.047058823529411764" reward="-0.0010234904811541002"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.004739336492890996" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03317535545023697" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.009478672985781991" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8815165876777251" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.018957345971563982" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.04739336492890995" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.004739336492890996" reward="-0.000379882189190915"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.05555555555555555" reward="0.00044700893132426845"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8333333333333334" reward="0.00044700893132426845"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.027777777777777776" reward="0.00044700893132426845"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="0.00044700893132426845"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.041666666666666664" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.75" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.041666666666666664" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Side" probability="0.041666666666666664" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.041666666666666664" reward="4.1666171462921786e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1" reward="0.00033833547354369145"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.8" reward="0.00033833547354369145"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.1" reward="0.00033833547354369145"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.005555555555555556" reward="-7.77829779822103e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.005555555555555556" reward="-7.77829779822103e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.044444444444444446" reward="-7.77829779822103e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8722222222222222" reward="-7.77829779822103e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.06111111111111111" reward="-7.77829779822103e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.011111111111111112" reward="-7.77829779822103e-05"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.35294117647058826" reward="-0.005936121343560497"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.058823529411764705" reward="-0.005936121343560497"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.11764705882352941" reward="-0.005936121343560497"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.058823529411764705" reward="-0.005936121343560497"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.4117647058823529" reward="-0.005936121343560497"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.28" reward="-0.003952761339613749"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.08" reward="-0.003952761339613749"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.08" reward="-0.003952761339613749"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.12" reward="-0.003952761339613749"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.04" reward="-0.003952761339613749"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.36" reward="-0.003952761339613749"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.04" reward="-0.003952761339613749"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.20833333333333334" reward="-0.009311844686836572"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.20833333333333334" reward="-0.009311844686836572"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5833333333333334" reward="-0.009311844686836572"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.2549019607843137" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Side" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.0392156862745098" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.0392156862745098" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.21568627450980393" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.23529411764705882" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.0392156862745098" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0392156862745098" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0196078431372549" reward="-0.0027709503701637637"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.043478260869565216" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.043478260869565216" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.17391304347826086" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.2608695652173913" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.13043478260869565" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.08695652173913043" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.13043478260869565" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.043478260869565216" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.043478260869565216" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.043478260869565216" reward="-0.004994415678459445"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.042105263157894736" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.021052631578947368" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.09473684210526316" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.042105263157894736" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.031578947368421054" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.042105263157894736" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.4631578947368421" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.06315789473684211" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07368421052631578" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.010526315789473684" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.021052631578947368" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.021052631578947368" reward="-0.00276789907788382"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.03225806451612903" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.03225806451612903" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0967741935483871" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12903225806451613" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.16129032258064516" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0967741935483871" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.16129032258064516" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.06451612903225806" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.03225806451612903" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0967741935483871" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0967741935483871" reward="-0.009152834518683527"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.043478260869565216" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.043478260869565216" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Side" probability="0.043478260869565216" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.21739130434782608" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.043478260869565216" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.4782608695652174" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.043478260869565216" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.08695652173913043" reward="-0.003981441998068053"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.11594202898550725" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.007246376811594203" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.10144927536231885" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.021739130434782608" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5289855072463768" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.043478260869565216" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.007246376811594203" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.10869565217391304" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.021739130434782608" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="-0.003877104508642118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Mid/Side" probability="0.058823529411764705" reward="-0.01669202186480138"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.058823529411764705" reward="-0.01669202186480138"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5882352941176471" reward="-0.01669202186480138"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.23529411764705882" reward="-0.01669202186480138"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.058823529411764705" reward="-0.01669202186480138"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.1" reward="-0.019103659501201742"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.4" reward="-0.019103659501201742"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.3" reward="-0.019103659501201742"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.019103659501201742"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Behind" probability="0.1" reward="-0.019103659501201742"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.15789473684210525" reward="-0.006861028794603441"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.05263157894736842" reward="-0.006861028794603441"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.05263157894736842" reward="-0.006861028794603441"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.631578947368421" reward="-0.006861028794603441"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.10526315789473684" reward="-0.006861028794603441"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5945945945945946" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.08108108108108109" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.02702702702702703" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.08108108108108109" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.013513513513513514" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.16216216216216217" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.04054054054054054" reward="-8.05197211463234e-05"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.35714285714285715" reward="-0.006627032550370046"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.5" reward="-0.006627032550370046"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Side" probability="0.07142857142857142" reward="-0.006627032550370046"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.006627032550370046"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.21481481481481482" reward="0.007869817163417813"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.42962962962962964" reward="0.007869817163417813"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.3111111111111111" reward="0.007869817163417813"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.014814814814814815" reward="0.007869817163417813"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.022222222222222223" reward="0.007869817163417813"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.007407407407407408" reward="0.007869817163417813"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.06060606060606061" reward="-0.0056265274173357485"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.15151515151515152" reward="-0.0056265274173357485"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.696969696969697" reward="-0.0056265274173357485"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.030303030303030304" reward="-0.0056265274173357485"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.06060606060606061" reward="-0.0056265274173357485"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.01020408163265306" reward="-0.0022628258123635284"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.10204081632653061" reward="-0.0022628258123635284"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.061224489795918366" reward="-0.0022628258123635284"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.7755102040816326" reward="-0.0022628258123635284"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.05102040816326531" reward="-0.0022628258123635284"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.005660377358490566" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.09056603773584905" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0018867924528301887" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.007547169811320755" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.08867924528301886" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7283018867924528" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.005660377358490566" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.052830188679245285" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0037735849056603774" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.009433962264150943" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.0018867924528301887" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.0037735849056603774" reward="-0.0007041441104098759"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.05263157894736842" reward="-0.0035167009535551057"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.05263157894736842" reward="-0.0035167009535551057"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.8596491228070176" reward="-0.0035167009535551057"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.03508771929824561" reward="-0.0035167009535551057"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.030303030303030304" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.030303030303030304" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.09090909090909091" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Behind" probability="0.030303030303030304" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.5454545454545454" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.15151515151515152" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.09090909090909091" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.030303030303030304" reward="0.004412993650031993"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.023255813953488372" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.023255813953488372" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.09302325581395349" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Opponent/Defence/Far/Side" probability="0.023255813953488372" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.046511627906976744" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.06976744186046512" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.18604651162790697" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.5348837209302325" reward="-0.0056224769407548485"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Opponent/Defence/Mid/Behind" probability="0.07142857142857142" reward="-0.005923894169435132"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.9285714285714286" reward="-0.005923894169435132"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.022900763358778626" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.15267175572519084" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.022900763358778626" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.015267175572519083" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.05343511450381679" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.09923664122137404" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.6183206106870229" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.015267175572519083" reward="-0.010681655008995492"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.058823529411764705" reward="-0.013918318867534168"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.11764705882352941" reward="-0.013918318867534168"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.058823529411764705" reward="-0.013918318867534168"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.7647058823529411" reward="-0.013918318867534168"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.53" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.04" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.27" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.01" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.04" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.02" reward="0.0018633775634442238"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.1875" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Side" probability="0.0625" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.1875" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.125" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.0625" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.0625" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.25" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.0625" reward="0.0008709118078637597"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.05084745762711865" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.025423728813559324" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.07627118644067797" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.00847457627118644" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.00847457627118644" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.0423728813559322" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.01694915254237288" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.11016949152542373" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03389830508474576" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.00847457627118644" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3220338983050847" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.025423728813559324" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.00847457627118644" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.211864406779661" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.03389830508474576" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.01694915254237288" reward="0.004006588901006149"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.10344827586206896" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.06896551724137931" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.27586206896551724" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.13793103448275862" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.13793103448275862" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.034482758620689655" reward="0.0028035259237484318"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.061224489795918366" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.02040816326530612" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.04081632653061224" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.02040816326530612" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.02040816326530612" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.10204081632653061" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.02040816326530612" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5102040816326531" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.20408163265306123" reward="0.0012532778426263954"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.01639344262295082" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.01639344262295082" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.01639344262295082" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.06557377049180328" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.01639344262295082" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.04918032786885246" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.03278688524590164" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.03278688524590164" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.5081967213114754" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.03278688524590164" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.18032786885245902" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.03278688524590164" reward="-0.004633044973896225"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0847457627118644" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.01977401129943503" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.00847457627118644" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.011299435028248588" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.07909604519774012" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.005649717514124294" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.559322033898305" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.005649717514124294" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.19491525423728814" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.002824858757062147" reward="0.0013215919109963036"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.017241379310344827" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06896551724137931" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.017241379310344827" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.017241379310344827" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Behind" probability="0.017241379310344827" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.017241379310344827" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5862068965517241" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.25862068965517243" reward="0.003082996062467337"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.037037037037037035" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.037037037037037035" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.037037037037037035" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.037037037037037035" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.037037037037037035" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5185185185185185" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.1111111111111111" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.14814814814814814" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.037037037037037035" reward="0.00880528931170338"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.3" reward="-0.020415391847118675"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.020415391847118675"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.020415391847118675"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0045662100456621" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0410958904109589" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0091324200913242" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.0867579908675799" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0045662100456621" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.1689497716894977" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.0045662100456621" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.639269406392694" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0410958904109589" reward="-0.015804340400254833"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.1" reward="-0.011241337563429724"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.2" reward="-0.011241337563429724"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.011241337563429724"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.011241337563429724"/>
</coulomb-mdp>
