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
  <state name="MatchEnd" terminal="true"/>
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.13636363636363635" reward="-0.006729228090615877"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.22727272727272727" reward="-0.006729228090615877"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.2727272727272727" reward="-0.006729228090615877"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.13636363636363635" reward="-0.006729228090615877"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.045454545454545456" reward="-0.006729228090615877"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.18181818181818182" reward="-0.006729228090615877"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.18181818181818182" reward="0.0012257123666503562"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.09090909090909091" reward="0.0012257123666503562"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.09090909090909091" reward="0.0012257123666503562"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.18181818181818182" reward="0.0012257123666503562"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.45454545454545453" reward="0.0012257123666503562"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.6666666666666666" reward="0.000854576513329783"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Pass.Open.Free" probability="0.1111111111111111" reward="0.000854576513329783"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.05555555555555555" reward="0.000854576513329783"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.16666666666666666" reward="0.000854576513329783"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.45454545454545453" reward="0.0019294327591551149"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.18181818181818182" reward="0.0019294327591551149"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="MatchEnd" probability="0.36363636363636365" reward="0.0019294327591551149"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.45161290322580644" reward="0.004367243802306056"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.0967741935483871" reward="0.004367243802306056"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.06451612903225806" reward="0.004367243802306056"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.03225806451612903" reward="0.004367243802306056"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.0967741935483871" reward="0.004367243802306056"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06451612903225806" reward="0.004367243802306056"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.1935483870967742" reward="0.004367243802306056"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.022727272727272728" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.045454545454545456" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.06818181818181818" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.045454545454545456" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6590909090909091" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.06818181818181818" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.022727272727272728" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.022727272727272728" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.022727272727272728" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.022727272727272728" reward="-0.005717177703622823"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.08333333333333333" reward="0.0008817945772495336"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Pressed" probability="0.16666666666666666" reward="0.0008817945772495336"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.16666666666666666" reward="0.0008817945772495336"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.08333333333333333" reward="0.0008817945772495336"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.4166666666666667" reward="0.0008817945772495336"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.08333333333333333" reward="0.0008817945772495336"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.18181818181818182" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.09090909090909091" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.01818181818181818" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.4909090909090909" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.12727272727272726" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.05454545454545454" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.01818181818181818" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.01818181818181818" reward="0.0008984305268977803"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.07692307692307693" reward="0.008420341451102011"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.15384615384615385" reward="0.008420341451102011"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.23076923076923078" reward="0.008420341451102011"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3076923076923077" reward="0.008420341451102011"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.23076923076923078" reward="0.008420341451102011"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.07142857142857142" reward="0.0009420390305968892"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.07142857142857142" reward="0.0009420390305968892"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.8571428571428571" reward="0.0009420390305968892"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.011494252873563218" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Near.Pass.Open.Free" probability="0.022988505747126436" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.39080459770114945" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.034482758620689655" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.19540229885057472" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.011494252873563218" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.2988505747126437" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.011494252873563218" reward="0.002171624716095668"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.022988505747126436" reward="0.002171624716095668"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.07142857142857142" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.10714285714285714" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.03571428571428571" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.21428571428571427" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.08928571428571429" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.14285714285714285" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.017857142857142856" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.017857142857142856" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.017857142857142856" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.125" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.03571428571428571" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.125" reward="-0.005386764536258507"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Shot.Open.Pressed" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.009950248756218905" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Pressed" probability="0.13432835820895522" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Marked" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Closed.Pressed" probability="0.009950248756218905" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.029850746268656716" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Marked" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.25870646766169153" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Marked" probability="0.03980099502487562" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.14427860696517414" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.014925373134328358" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.014925373134328358" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.009950248756218905" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.06965174129353234" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.004975124378109453" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.16417910447761194" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.009950248756218905" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.05472636815920398" reward="0.0005474751568970049"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.06382978723404255" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.0851063829787234" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.06382978723404255" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.5957446808510638" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.02127659574468085" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.10638297872340426" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Marked" probability="0.0425531914893617" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.02127659574468085" reward="0.0021593042225916677"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.2777777777777778" reward="0.005311335726387902"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.48148148148148145" reward="0.005311335726387902"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.2037037037037037" reward="0.005311335726387902"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.018518518518518517" reward="0.005311335726387902"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="MatchEnd" probability="0.018518518518518517" reward="0.005311335726387902"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.35714285714285715" reward="0.001651077817262071"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.21428571428571427" reward="0.001651077817262071"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.07142857142857142" reward="0.001651077817262071"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2857142857142857" reward="0.001651077817262071"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="MatchEnd" probability="0.07142857142857142" reward="0.001651077817262071"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.023809523809523808" reward="-0.0024270743469647555"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.07142857142857142" reward="-0.0024270743469647555"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.8333333333333334" reward="-0.0024270743469647555"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.023809523809523808" reward="-0.0024270743469647555"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Loose.Attack" probability="0.023809523809523808" reward="-0.0024270743469647555"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="MatchEnd" probability="0.023809523809523808" reward="-0.0024270743469647555"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.061224489795918366" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.24489795918367346" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.5102040816326531" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.02040816326530612" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.04081632653061224" reward="0.002566414658603198"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.11764705882352941" reward="0.005626896430146856"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.35294117647058826" reward="0.005626896430146856"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.11764705882352941" reward="0.005626896430146856"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.29411764705882354" reward="0.005626896430146856"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.058823529411764705" reward="0.005626896430146856"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.058823529411764705" reward="0.005626896430146856"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.02564102564102564" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05128205128205128" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.16666666666666666" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Pressed" probability="0.01282051282051282" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.01282051282051282" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.08974358974358974" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.01282051282051282" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.01282051282051282" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.02564102564102564" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.07692307692307693" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.08974358974358974" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.41025641025641024" reward="0.024431058745811557"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.01282051282051282" reward="0.024431058745811557"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.03488372093023256" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.046511627906976744" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.29069767441860467" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.32558139534883723" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.011627906976744186" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.023255813953488372" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.06976744186046512" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.023255813953488372" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.046511627906976744" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.023255813953488372" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.011627906976744186" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="MatchEnd" probability="0.09302325581395349" reward="-0.0025503912878295375"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.00625" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.025" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.04375" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.11875" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.55625" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.00625" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.04375" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.03125" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.00625" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.00625" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.01875" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.05" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.05" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="MatchEnd" probability="0.0375" reward="0.00332576278461722"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Pressed" probability="0.011764705882352941" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.03529411764705882" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.35294117647058826" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.03529411764705882" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.17647058823529413" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.17647058823529413" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.07058823529411765" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.011764705882352941" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.011764705882352941" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.11764705882352941" reward="0.0014266271867523716"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Shot.Open.Marked" probability="0.023255813953488372" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.46511627906976744" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.023255813953488372" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.11627906976744186" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.023255813953488372" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.06976744186046512" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.023255813953488372" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Teammate.Defence" probability="0.023255813953488372" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Attack" probability="0.046511627906976744" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.046511627906976744" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.13953488372093023" reward="0.007987423881544399"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.0072992700729927005" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.08029197080291971" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.051094890510948905" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.29927007299270075" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.014598540145985401" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.014598540145985401" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.36496350364963503" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.0948905109489051" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.014598540145985401" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.0072992700729927005" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.014598540145985401" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.0364963503649635" reward="0.0007494700637723491"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.00625" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05625" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Pressed" probability="0.00625" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.0875" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.11875" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Closed.Free" probability="0.00625" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.26875" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.025" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.025" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.00625" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.00625" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.0125" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.13125" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.21875" reward="0.007902246512961906"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="MatchEnd" probability="0.025" reward="0.007902246512961906"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.010810810810810811" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.06486486486486487" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.3567567567567568" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.005405405405405406" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Free" probability="0.005405405405405406" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.04864864864864865" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.0972972972972973" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03783783783783784" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.07567567567567568" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.021621621621621623" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.005405405405405406" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.04864864864864865" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.08648648648648649" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.032432432432432434" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.10270270270270271" reward="0.0029458623150487905"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.005235602094240838" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.13612565445026178" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.27225130890052357" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.12041884816753927" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.041884816753926704" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.03664921465968586" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.041884816753926704" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.09424083769633508" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.010471204188481676" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.005235602094240838" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.031413612565445025" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.06282722513089005" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.041884816753926704" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.041884816753926704" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.05759162303664921" reward="0.0030133668830018426"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.0392156862745098" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.00980392156862745" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.0392156862745098" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.20588235294117646" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.00980392156862745" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.35294117647058826" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.06862745098039216" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.10784313725490197" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Closed.Marked" probability="0.00980392156862745" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.029411764705882353" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.00980392156862745" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.11764705882352941" reward="0.0025181564139315424"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.25" reward="0.0005831859376156"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.4166666666666667" reward="0.0005831859376156"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.08333333333333333" reward="0.0005831859376156"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="MatchEnd" probability="0.25" reward="0.0005831859376156"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.007692307692307693" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.11538461538461539" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.015384615384615385" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4846153846153846" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.1" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.17692307692307693" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.015384615384615385" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.03076923076923077" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.007692307692307693" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.023076923076923078" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Move" to="MatchEnd" probability="0.023076923076923078" reward="0.004472495134949313"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.1111111111111111" reward="0.001046786230087217"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.4444444444444444" reward="0.001046786230087217"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.06944444444444445" reward="0.001046786230087217"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.2916666666666667" reward="0.001046786230087217"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.05555555555555555" reward="0.001046786230087217"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.013888888888888888" reward="0.001046786230087217"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.013888888888888888" reward="0.001046786230087217"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.1" reward="0.011732135049084734"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="Far.Pass.Closed.Pressed" probability="0.1" reward="0.011732135049084734"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.6" reward="0.011732135049084734"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.2" reward="0.011732135049084734"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.7" reward="-0.0018605511029014675"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.1" reward="-0.0018605511029014675"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.1" reward="-0.0018605511029014675"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Teammate.Midfield" probability="0.1" reward="-0.0018605511029014675"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.03205128205128205" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.07051282051282051" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.01282051282051282" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.07051282051282051" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Closed.Pressed" probability="0.00641025641025641" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.09615384615384616" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.02564102564102564" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.00641025641025641" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.28205128205128205" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00641025641025641" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.00641025641025641" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.10256410256410256" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.17307692307692307" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.10897435897435898" reward="-0.002947505271999962"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.00909090909090909" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.01818181818181818" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.13636363636363635" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.045454545454545456" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.03636363636363636" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.23636363636363636" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.12727272727272726" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.03636363636363636" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00909090909090909" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.22727272727272727" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.01818181818181818" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.045454545454545456" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Defence" probability="0.00909090909090909" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.03636363636363636" reward="-0.00394001222424594"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.00909090909090909" reward="-0.00394001222424594"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.002793296089385475" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.5754189944134078" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.018156424581005588" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.05865921787709497" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.006983240223463687" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.1857541899441341" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0013966480446927375" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.15083798882681565" reward="0.008385268237880172"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0005063291139240507" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.0005063291139240507" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005063291139240507" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0020253164556962027" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0015189873417721519" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0020253164556962027" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.5751898734177215" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.029873417721518986" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.05822784810126582" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0035443037974683543" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.17569620253164556" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.009113924050632912" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.14126582278481012" reward="0.002889526503380699"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0013605442176870747" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.0013605442176870747" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.12653061224489795" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.055782312925170066" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.4530612244897959" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.010884353741496598" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.010884353741496598" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.05714285714285714" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.021768707482993196" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.012244897959183673" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.145578231292517" reward="0.0008664380608613641"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.10340136054421768" reward="0.0008664380608613641"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.00411522633744856" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.00823045267489712" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Closed.Pressed" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.00411522633744856" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0411522633744856" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00205761316872428" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.06584362139917696" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.006172839506172839" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.31275720164609055" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.08024691358024691" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.29835390946502055" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.0411522633744856" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.12345679012345678" reward="-0.0057624473077098354"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0005446623093681918" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005446623093681918" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.009259259259259259" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006535947712418301" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.06372549019607843" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004357298474945534" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.3927015250544662" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.02505446623093682" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.3720043572984749" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.020697167755991286" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.10457516339869281" reward="-0.005474209626503442"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Shot.Open.Pressed" probability="0.000877963125548727" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0026338893766461808" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.001755926251097454" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.021071115013169446" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.000877963125548727" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0052677787532923615" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.003511852502194908" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.009657594381035996" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.04302019315188762" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.021071115013169446" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.05179982440737489" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.36259877085162423" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.021949078138718173" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.056189640035118525" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.32748024582967517" reward="-0.002557776980405744"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.07023705004389816" reward="-0.002557776980405744"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0024024024024024023" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.0036036036036036037" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.003003003003003003" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0024024024024024023" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.004804804804804805" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.007207207207207207" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.016816816816816817" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.004804804804804805" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.013813813813813814" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0012012012012012011" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Marked" probability="0.0006006006006006006" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0012012012012012011" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0012012012012012011" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.0894894894894895" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.007807807807807808" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.10270270270270271" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.018618618618618618" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4720720720720721" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.06966966966966967" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.17297297297297298" reward="-0.00755604262942355"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00016204829039053638" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0014584346135148275" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0017825311942959" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0071301247771836" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.004213255550153946" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0009722897423432182" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0009722897423432182" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0064819316156214555" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0004861448711716091" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.09901150542861772" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0037271106789823366" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.12980068060281963" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.007940366229136282" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5491816561335278" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.032895802949278886" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.15378382758061904" reward="0.0012816948737468198"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0003114294612270321" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Pressed" probability="0.0003114294612270321" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0015571473061351605" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.002491435689816257" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0003114294612270321" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.009342883836810962" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0018685767673621925" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.002802865151043289" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.012145748987854251" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.011211460604173155" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.002491435689816257" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.008720024914356897" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0006228589224540642" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004671441918405481" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.006851448146994706" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.015260043600124572" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.06913734039240112" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.014325755216443475" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.024291497975708502" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.13765182186234817" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.03456867019620056" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07598878853939582" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.4341326689504827" reward="-0.0038847120710094477"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.12893179694799128" reward="-0.0038847120710094477"/>
</coulomb-mdp>
