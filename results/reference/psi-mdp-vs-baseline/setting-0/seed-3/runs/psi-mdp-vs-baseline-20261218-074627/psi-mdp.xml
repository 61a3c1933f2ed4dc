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
  <state name="Near.Other.Open.Marked"/>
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
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.045454545454545456" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.09090909090909091" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.3409090909090909" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.20454545454545456" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.022727272727272728" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06818181818181818" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.22727272727272727" reward="0.01945630788019074"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.2692307692307692" reward="0.0003257716965978444"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.38461538461538464" reward="0.0003257716965978444"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.07692307692307693" reward="0.0003257716965978444"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.15384615384615385" reward="0.0003257716965978444"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.11538461538461539" reward="0.0003257716965978444"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.6923076923076923" reward="-0.007585646586138992"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.07692307692307693" reward="-0.007585646586138992"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.07692307692307693" reward="-0.007585646586138992"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.15384615384615385" reward="-0.007585646586138992"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.4444444444444444" reward="0.059249735601830444"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.05555555555555555" reward="0.059249735601830444"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3888888888888889" reward="0.059249735601830444"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.1111111111111111" reward="0.059249735601830444"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.55" reward="0.05169119849155618"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Marked" probability="0.05" reward="0.05169119849155618"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="MatchEnd" probability="0.4" reward="0.05169119849155618"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.3333333333333333" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Pass.Open.Pressed" probability="0.015873015873015872" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.06349206349206349" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.06349206349206349" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.1111111111111111" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.047619047619047616" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.07936507936507936" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06349206349206349" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.2222222222222222" reward="-0.002129929640933859"/>
  <transition from="Near.Other.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.08333333333333333" reward="0.00012210803649008328"/>
  <transition from="Near.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.5833333333333334" reward="0.00012210803649008328"/>
  <transition from="Near.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.08333333333333333" reward="0.00012210803649008328"/>
  <transition from="Near.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.25" reward="0.00012210803649008328"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.2" reward="6.519233710425903e-05"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.1" reward="6.519233710425903e-05"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.5" reward="6.519233710425903e-05"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.2" reward="6.519233710425903e-05"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.0625" reward="0.004145405090264888"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.1875" reward="0.004145405090264888"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.0625" reward="0.004145405090264888"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.125" reward="0.004145405090264888"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.3125" reward="0.004145405090264888"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.25" reward="0.004145405090264888"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.045454545454545456" reward="0.004724350485857027"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.045454545454545456" reward="0.004724350485857027"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.13636363636363635" reward="0.004724350485857027"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.18181818181818182" reward="0.004724350485857027"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.09090909090909091" reward="0.004724350485857027"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2727272727272727" reward="0.004724350485857027"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.22727272727272727" reward="0.004724350485857027"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.07142857142857142" reward="0.0006646651390973034"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.6428571428571429" reward="0.0006646651390973034"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.21428571428571427" reward="0.0006646651390973034"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="MatchEnd" probability="0.07142857142857142" reward="0.0006646651390973034"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.2727272727272727" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.09090909090909091" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.21212121212121213" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.30303030303030304" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.030303030303030304" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.030303030303030304" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.06060606060606061" reward="0.009202051060553022"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Near.Pass.Open.Free" probability="0.02631578947368421" reward="0.0025031016230886377"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.15789473684210525" reward="0.0025031016230886377"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.02631578947368421" reward="0.0025031016230886377"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.07894736842105263" reward="0.0025031016230886377"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.2894736842105263" reward="0.0025031016230886377"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.42105263157894735" reward="0.0025031016230886377"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.008" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.136" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.04" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.096" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.12" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.064" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.096" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.016" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.008" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.016" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.056" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.224" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.04" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.08" reward="0.008172184034168395"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.16666666666666666" reward="0.0009455982340636198"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.08333333333333333" reward="0.0009455982340636198"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.16666666666666666" reward="0.0009455982340636198"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.25" reward="0.0009455982340636198"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.16666666666666666" reward="0.0009455982340636198"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.16666666666666666" reward="0.0009455982340636198"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.15789473684210525" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Pressed" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.10526315789473684" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Free" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.34210526315789475" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.10526315789473684" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Marked" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Teammate.Attack" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.02631578947368421" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.10526315789473684" reward="0.002996957275555232"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Near.Other.Open.Free" probability="0.017543859649122806" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.2982456140350877" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.3508771929824561" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.21052631578947367" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.017543859649122806" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.017543859649122806" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.03508771929824561" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.Loose.Attack" probability="0.017543859649122806" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="MatchEnd" probability="0.03508771929824561" reward="0.0027219242436910167"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.07692307692307693" reward="-0.006350935520175346"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.8461538461538461" reward="-0.006350935520175346"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="context.Opponent.Attack" probability="0.07692307692307693" reward="-0.006350935520175346"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.03125" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.03125" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.34375" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.5" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.03125" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.03125" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.03125" reward="0.000765961582171875"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.15" reward="0.0019437623779483006"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.35" reward="0.0019437623779483006"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.35" reward="0.0019437623779483006"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.05" reward="0.0019437623779483006"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.1" reward="0.0019437623779483006"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.09090909090909091" reward="0.003199716157846577"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.09090909090909091" reward="0.003199716157846577"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.5454545454545454" reward="0.003199716157846577"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.18181818181818182" reward="0.003199716157846577"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.09090909090909091" reward="0.003199716157846577"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.008333333333333333" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.4583333333333333" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.09166666666666666" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.016666666666666666" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.008333333333333333" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.008333333333333333" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.03333333333333333" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.025" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.3416666666666667" reward="0.020409796524021293"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.008333333333333333" reward="0.020409796524021293"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.019736842105263157" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.046052631578947366" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.019736842105263157" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.375" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3355263157894737" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03289473684210526" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.013157894736842105" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.006578947368421052" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="MatchEnd" probability="0.1118421052631579" reward="0.0011972871942112246"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.08695652173913043" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.021739130434782608" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.15217391304347827" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.34782608695652173" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.021739130434782608" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.043478260869565216" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.043478260869565216" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.021739130434782608" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.06521739130434782" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.08695652173913043" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="MatchEnd" probability="0.10869565217391304" reward="0.0018249200902747582"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.0058823529411764705" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.041176470588235294" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.2823529411764706" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.047058823529411764" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.058823529411764705" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.0058823529411764705" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.03529411764705882" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.3" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.0058823529411764705" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.023529411764705882" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.011764705882352941" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Teammate.Midfield" probability="0.0058823529411764705" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.023529411764705882" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.0058823529411764705" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.14705882352941177" reward="-0.0006621439629074424"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.38461538461538464" reward="0.0012104018447246282"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.23076923076923078" reward="0.0012104018447246282"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.07692307692307693" reward="0.0012104018447246282"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.15384615384615385" reward="0.0012104018447246282"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="MatchEnd" probability="0.15384615384615385" reward="0.0012104018447246282"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.003257328990228013" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.19543973941368079" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.06514657980456026" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3517915309446254" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.009771986970684038" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.003257328990228013" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.2703583061889251" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.048859934853420196" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.016286644951140065" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Teammate.Defence" probability="0.003257328990228013" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.003257328990228013" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.013029315960912053" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.003257328990228013" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.013029315960912053" reward="0.0012908145364566952"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.014285714285714285" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.12857142857142856" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.08571428571428572" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.17142857142857143" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.11428571428571428" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.02857142857142857" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.05714285714285714" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.014285714285714285" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.12857142857142856" reward="0.007757510629171484"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.2571428571428571" reward="0.007757510629171484"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.017142857142857144" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.04" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.005714285714285714" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.29714285714285715" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.005714285714285714" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.02857142857142857" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.09142857142857143" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.02857142857142857" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.05142857142857143" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.08" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.005714285714285714" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.04" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.09142857142857143" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.03428571428571429" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.04" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.14285714285714285" reward="0.00023364345762880433"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.008" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.08" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Marked" probability="0.008" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Closed.Pressed" probability="0.008" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.256" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.008" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.096" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.056" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.016" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.056" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.064" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.008" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.008" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.032" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.08" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.04" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.064" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.112" reward="0.006689275735272639"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.015503875968992248" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.03875968992248062" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.34108527131782945" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.007751937984496124" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.007751937984496124" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.3488372093023256" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.05426356589147287" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.06201550387596899" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.007751937984496124" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.015503875968992248" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.007751937984496124" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.09302325581395349" reward="0.005278294084795632"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.008620689655172414" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.017241379310344827" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.008620689655172414" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.10344827586206896" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.008620689655172414" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.47413793103448276" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.008620689655172414" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.07758620689655173" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.1724137931034483" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.02586206896551724" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.02586206896551724" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Teammate.Defence" probability="0.008620689655172414" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Teammate.Midfield" probability="0.008620689655172414" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.017241379310344827" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Move" to="MatchEnd" probability="0.034482758620689655" reward="0.0032681209173631015"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.08333333333333333" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.010416666666666666" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.4583333333333333" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Pressed" probability="0.010416666666666666" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.07291666666666667" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.23958333333333334" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.041666666666666664" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.052083333333333336" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.010416666666666666" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.010416666666666666" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="MatchEnd" probability="0.010416666666666666" reward="0.0031283889403959683"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.9166666666666666" reward="-7.905521578066327e-05"/>
  <transition from="Far.Other.Closed.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.08333333333333333" reward="-7.905521578066327e-05"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.2" reward="-0.01297171240509622"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.4" reward="-0.01297171240509622"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.1" reward="-0.01297171240509622"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.2" reward="-0.01297171240509622"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.1" reward="-0.01297171240509622"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.007194244604316547" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Marked" probability="0.007194244604316547" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.03597122302158273" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.050359712230215826" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.02877697841726619" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.07194244604316546" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.1079136690647482" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.02158273381294964" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.014388489208633094" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.2014388489208633" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.007194244604316547" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.02877697841726619" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.14388489208633093" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.17985611510791366" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.09352517985611511" reward="-0.005119180421264425"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0125" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0125" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0125" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.0375" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.1875" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0875" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.0625" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Closed.Pressed" probability="0.0125" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.15" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.1625" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.05" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.0125" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0125" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.1625" reward="0.0020356739854535066"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.025" reward="0.0020356739854535066"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0016474464579901153" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.0016474464579901153" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.5304777594728172" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.036243822075782535" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.051070840197693576" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.15485996705107083" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0016474464579901153" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.22240527182866557" reward="0.003726220797178482"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.000550357732526142" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.000550357732526142" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.001651073197578426" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.000550357732526142" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.000550357732526142" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.000550357732526142" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.001651073197578426" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.001100715465052284" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.5674188222344524" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.031920748486516236" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.053384700055035775" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0049532195927352776" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.14199229499174462" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.007705008255365988" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.18547055586130984" reward="0.0032510892265931483"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.001392757660167131" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.001392757660167131" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.001392757660167131" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.001392757660167131" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.001392757660167131" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.116991643454039" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.05153203342618384" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.5181058495821727" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.005571030640668524" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.008356545961002786" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03203342618384401" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.016713091922005572" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.011142061281337047" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.09192200557103064" reward="-0.0006891488816617703"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.14066852367688024" reward="-0.0006891488816617703"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0017421602787456446" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0017421602787456446" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.012195121951219513" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.003484320557491289" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0017421602787456446" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.047038327526132406" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0017421602787456446" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.05749128919860627" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.006968641114982578" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.367595818815331" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.06445993031358885" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.2613240418118467" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.04006968641114982" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.13240418118466898" reward="-0.005433322609926431"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0010075566750629723" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.014105793450881612" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00654911838790932" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.058438287153652395" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.003526448362720403" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.40604534005037785" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.031234256926952142" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.3758186397984887" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.018639798488664986" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.08463476070528968" reward="-0.008874894719917883"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0010162601626016261" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0020325203252032522" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0010162601626016261" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.023373983739837397" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0020325203252032522" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0020325203252032522" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0010162601626016261" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.007113821138211382" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.042682926829268296" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.021341463414634148" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.07723577235772358" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.32621951219512196" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.023373983739837397" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.07926829268292683" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.31402439024390244" reward="-0.007987983208883866"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.07621951219512195" reward="-0.007987983208883866"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0016120365394948952" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0010746910263299302" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.005910800644814616" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0016120365394948952" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Pass.Open.Free" probability="0.0010746910263299302" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.006448146157979581" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Marked" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.006985491671144546" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Closed.Pressed" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Marked" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.011821601289629231" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.016657710908113917" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0026867275658248252" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.011284255776464266" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0005373455131649651" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0026867275658248252" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0010746910263299302" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.07791509940891994" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.007522837184309511" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.11391724879097259" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.01934443847393874" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.48683503492745833" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.05857066093498119" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.16066630843632457" reward="-0.0033084911606745325"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Marked" probability="0.00016165535079211123" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0006466214031684449" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.00048496605237633366" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.005819592628516004" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.004203039120594891" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.00016165535079211123" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0019398642095053346" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00662786938247656" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00032331070158422246" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.0921435499515034" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004849660523763337" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.14064015518913675" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.008567733591981895" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5444552214678305" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.0316844487552538" reward="0.001455203080821553"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.15729065632072423" reward="0.001455203080821553"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Closed.Free" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0013351134846461949" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.011014686248331108" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.002336448598130841" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0026702269692923898" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.009679572763684913" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Closed.Free" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.00801068090787717" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.002336448598130841" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.009679572763684913" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.0003337783711615487" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0033377837116154874" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0043391188251001335" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.013684913217623497" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.05540720961281709" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.01568758344459279" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.02870493991989319" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.13451268357810414" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.0527369826435247" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07576769025367157" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.4252336448598131" reward="-0.007054178837620806"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.1411882510013351" reward="-0.007054178837620806"/>
</coulomb-mdp>
