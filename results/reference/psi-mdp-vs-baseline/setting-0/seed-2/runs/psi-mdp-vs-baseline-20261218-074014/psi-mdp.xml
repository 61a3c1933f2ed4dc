<?xml version="1.0"?>
<coulomb-mdp format="1" name="psi" gamma="0.9">
  <state name="Near.Shot.Open.Pressed"/>
  <state name="Near.Shot.Open.Marked" terminal="true"/>
  <state name="Near.Shot.Open.Free" terminal="true"/>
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
  <state name="Mid.Shot.Open.Pressed" terminal="true"/>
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
  <state name="MatchEnd" terminal="true"/>
  <action name="Play"/>
  <action name="Move"/>
  <action name="Kick"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.13043478260869565" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.21739130434782608" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.21739130434782608" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.08695652173913043" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.043478260869565216" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.043478260869565216" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.2608695652173913" reward="0.0008275782719544536"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.6" reward="0.012056204719228105"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.1" reward="0.012056204719228105"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.1" reward="0.012056204719228105"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="MatchEnd" probability="0.2" reward="0.012056204719228105"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.39473684210526316" reward="0.014547556006691057"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.13157894736842105" reward="0.014547556006691057"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.13157894736842105" reward="0.014547556006691057"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.07894736842105263" reward="0.014547556006691057"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.07894736842105263" reward="0.014547556006691057"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.02631578947368421" reward="0.014547556006691057"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.15789473684210525" reward="0.014547556006691057"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Pressed" probability="0.16666666666666666" reward="-0.000557282533755059"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.08333333333333333" reward="-0.000557282533755059"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.5" reward="-0.000557282533755059"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.Opponent.Attack" probability="0.08333333333333333" reward="-0.000557282533755059"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.08333333333333333" reward="-0.000557282533755059"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.08333333333333333" reward="-0.000557282533755059"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.037037037037037035" reward="0.04497750036673905"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.037037037037037035" reward="0.04497750036673905"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.14814814814814814" reward="0.04497750036673905"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.1111111111111111" reward="0.04497750036673905"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.037037037037037035" reward="0.04497750036673905"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2962962962962963" reward="0.04497750036673905"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="MatchEnd" probability="0.3333333333333333" reward="0.04497750036673905"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.047619047619047616" reward="0.0010223555280838713"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.14285714285714285" reward="0.0010223555280838713"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.047619047619047616" reward="0.0010223555280838713"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.7142857142857143" reward="0.0010223555280838713"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.047619047619047616" reward="0.0010223555280838713"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.16666666666666666" reward="0.01208329103323843"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Marked" probability="0.1111111111111111" reward="0.01208329103323843"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.1111111111111111" reward="0.01208329103323843"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.16666666666666666" reward="0.01208329103323843"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.05555555555555555" reward="0.01208329103323843"/>
  <transition from="Mid.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3888888888888889" reward="0.01208329103323843"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.09876543209876543" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.06172839506172839" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.06172839506172839" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.1111111111111111" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.04938271604938271" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.07407407407407407" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.06172839506172839" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.037037037037037035" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.024691358024691357" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.024691358024691357" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.2222222222222222" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.012345679012345678" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.08641975308641975" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.012345679012345678" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.06172839506172839" reward="-0.0013378143473315824"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Shot.Open.Marked" probability="0.07692307692307693" reward="0.017246285506769297"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.3076923076923077" reward="0.017246285506769297"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.3076923076923077" reward="0.017246285506769297"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.15384615384615385" reward="0.017246285506769297"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.07692307692307693" reward="0.017246285506769297"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.07692307692307693" reward="0.017246285506769297"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.03225806451612903" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.0967741935483871" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.16129032258064516" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.12903225806451613" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.2903225806451613" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.03225806451612903" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Closed.Pressed" probability="0.03225806451612903" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.06451612903225806" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.03225806451612903" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.12903225806451613" reward="-0.0005486374898823573"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Near.Other.Open.Marked" probability="0.03333333333333333" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.03333333333333333" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.3333333333333333" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.36666666666666664" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.13333333333333333" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.06666666666666667" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="context.Opponent.Attack" probability="0.03333333333333333" reward="0.0011658849197404503"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.23076923076923078" reward="0.0021243933675991916"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.23076923076923078" reward="0.0021243933675991916"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.07692307692307693" reward="0.0021243933675991916"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.46153846153846156" reward="0.0021243933675991916"/>
  <transition from="Mid.Other.Closed.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="1" reward="0.0006725839703217271"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.02857142857142857" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.08571428571428572" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.02857142857142857" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.34285714285714286" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3142857142857143" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.05714285714285714" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.02857142857142857" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.02857142857142857" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.02857142857142857" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.05714285714285714" reward="-0.002141356618765672"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.21428571428571427" reward="-0.00024943568686584567"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Free" probability="0.07142857142857142" reward="-0.00024943568686584567"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.07142857142857142" reward="-0.00024943568686584567"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.5714285714285714" reward="-0.00024943568686584567"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.07142857142857142" reward="-0.00024943568686584567"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.1111111111111111" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.26666666666666666" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4222222222222222" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.13333333333333333" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.011111111111111112" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.022222222222222223" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Defence" probability="0.022222222222222223" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.011111111111111112" reward="0.00665882788185674"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.009900990099009901" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.04950495049504951" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.009900990099009901" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.39603960396039606" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.06930693069306931" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.019801980198019802" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.009900990099009901" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.009900990099009901" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.009900990099009901" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.07920792079207921" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.06930693069306931" reward="0.022474526845340105"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.26732673267326734" reward="0.022474526845340105"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.014285714285714285" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.004761904761904762" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.023809523809523808" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.009523809523809525" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.014285714285714285" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.3238095238095238" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3619047619047619" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.004761904761904762" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.02857142857142857" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.01904761904761905" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.009523809523809525" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.02857142857142857" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.014285714285714285" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.023809523809523808" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.009523809523809525" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="MatchEnd" probability="0.10952380952380952" reward="-0.002414125397400923"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.07692307692307693" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.20512820512820512" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.41025641025641024" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.05128205128205128" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.02564102564102564" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.05128205128205128" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.02564102564102564" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.05128205128205128" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="MatchEnd" probability="0.10256410256410256" reward="-0.006061919777464174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.01694915254237288" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.01694915254237288" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.3559322033898305" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.01694915254237288" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.06779661016949153" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.01694915254237288" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.03389830508474576" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.1694915254237288" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03389830508474576" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.06779661016949153" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.01694915254237288" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.1864406779661017" reward="-0.0022314857871518394"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Mid.Pass.Open.Marked" probability="0.008" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Shot.Open.Marked" probability="0.024" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.52" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.048" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.024" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.168" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.008" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Defence" probability="0.016" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Midfield" probability="0.008" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.072" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.04" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="MatchEnd" probability="0.064" reward="0.0016210337271003444"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.17410714285714285" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.05580357142857143" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.34375" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.011160714285714286" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.002232142857142857" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.296875" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Attack" probability="0.002232142857142857" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.04241071428571429" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.024553571428571428" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Opponent.Midfield" probability="0.002232142857142857" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.011160714285714286" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.008928571428571428" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.024553571428571428" reward="0.00020723582256721647"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.09836065573770492" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.06557377049180328" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.08196721311475409" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.32786885245901637" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.01639344262295082" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.01639344262295082" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.01639344262295082" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.18032786885245902" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.18032786885245902" reward="0.0049091092065946815"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="MatchEnd" probability="0.01639344262295082" reward="0.0049091092065946815"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.012552301255230125" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.04184100418410042" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.2803347280334728" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.0041841004184100415" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.06276150627615062" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.12133891213389121" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.008368200836820083" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Marked" probability="0.0041841004184100415" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03347280334728033" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.08786610878661087" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.008368200836820083" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.0502092050209205" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.08368200836820083" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.04184100418410042" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.016736401673640166" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.14225941422594143" reward="0.003538611550051312"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.05" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.29" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.1" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.04" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.01" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.01" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.04" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.12" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.01" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Midfield" probability="0.01" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.06" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.09" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.07" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.07" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.03" reward="0.00048387053350112534"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.007142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.02142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.02142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.22142857142857142" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.007142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.2642857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.10714285714285714" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.16428571428571428" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Closed.Marked" probability="0.007142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.014285714285714285" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.02142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Teammate.Attack" probability="0.007142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.007142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Opponent.Midfield" probability="0.007142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.12142857142857143" reward="0.003787379723756096"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.10638297872340426" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.5390070921985816" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.09219858156028368" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.19858156028368795" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03546099290780142" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.014184397163120567" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.0070921985815602835" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Move" to="MatchEnd" probability="0.0070921985815602835" reward="0.0013213490800137164"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.11564625850340136" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.006802721088435374" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.5102040816326531" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Closed.Free" probability="0.006802721088435374" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Pressed" probability="0.006802721088435374" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.09523809523809523" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.1836734693877551" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.006802721088435374" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.027210884353741496" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.02040816326530612" reward="0.0016080070868260408"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="MatchEnd" probability="0.02040816326530612" reward="0.0016080070868260408"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.3" reward="-0.0071130880059486435"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.1" reward="-0.0071130880059486435"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.1" reward="-0.0071130880059486435"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Other.Open.Marked" probability="0.2" reward="-0.0071130880059486435"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.2" reward="-0.0071130880059486435"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="MatchEnd" probability="0.1" reward="-0.0071130880059486435"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.00625" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.0375" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.025" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.01875" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.08125" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.1" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.05625" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.03125" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.275" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.025" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.10625" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.175" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.0625" reward="-0.0033125022646956575"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Pass.Open.Marked" probability="0.010638297872340425" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.010638297872340425" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.02127659574468085" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Free" probability="0.010638297872340425" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.010638297872340425" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.18085106382978725" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0851063829787234" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.11702127659574468" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.19148936170212766" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.1276595744680851" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.02127659574468085" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.02127659574468085" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.11702127659574468" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.0425531914893617" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.010638297872340425" reward="-0.0008855836518497957"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.02127659574468085" reward="-0.0008855836518497957"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0038910505836575876" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.5875486381322957" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.0311284046692607" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.03501945525291829" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.13813229571984437" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0038910505836575876" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.20038910505836577" reward="0.005324044187049896"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0004725897920604915" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.000945179584120983" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.000945179584120983" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0004725897920604915" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.001890359168241966" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6257088846880907" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.03969754253308128" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.04725897920604915" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.003780718336483932" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.12476370510396975" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.007088846880907372" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.14697542533081284" reward="0.002515497397670917"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.0011389521640091116" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0011389521640091116" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.09567198177676538" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.04783599088838269" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.5466970387243736" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.007972665148063782" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.007972665148063782" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03986332574031891" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.018223234624145785" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.0056947608200455585" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.09453302961275627" reward="5.803761194333128e-05"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.13325740318906606" reward="5.803761194333128e-05"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.002207505518763797" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.011037527593818985" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.004415011037527594" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.04415011037527594" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.004415011037527594" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.05077262693156733" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.013245033112582781" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.4194260485651214" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.09271523178807947" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.2229580573951435" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.06181015452538632" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.0728476821192053" reward="-0.006800335549160815"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0004957858205255329" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0034705007436787306" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0004957858205255329" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.006941001487357461" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0004957858205255329" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Closed.Pressed" probability="0.0004957858205255329" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.004462072384729797" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.06346058502726822" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0019831432821021317" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.4090233019335647" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.02528507684680218" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.37977193852255825" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.01685671789786812" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.08676251859196826" reward="-0.008598713224321552"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0032336297493936943" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0008084074373484236" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0008084074373484236" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0016168148746968471" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0008084074373484236" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.015359741309620048" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0016168148746968471" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0008084074373484236" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.004042037186742118" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.004850444624090542" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.007275666936135812" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.03233629749393695" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.0274858528698464" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.07275666936135812" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.3718674211802749" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.016168148746968473" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.06143896523848019" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.31608730800323365" reward="-0.006290576536397574"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.060630557801131774" reward="-0.006290576536397574"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.002613240418118467" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.0017421602787456446" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0008710801393728223" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.006968641114982578" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0008710801393728223" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0008710801393728223" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.004355400696864111" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.01132404181184669" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.013937282229965157" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.004355400696864111" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.013066202090592335" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.002613240418118467" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.0008710801393728223" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0008710801393728223" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.002613240418118467" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0008710801393728223" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.07142857142857142" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.009581881533101045" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.11062717770034843" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.036585365853658534" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.44686411149825783" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.08013937282229965" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.1759581881533101" reward="-0.010199406714887976"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0004718464926077383" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.0004718464926077383" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0014155394778232148" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0014155394778232148" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.006134004403900598" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.006134004403900598" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0004718464926077383" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.0014155394778232148" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006920415224913495" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00031456432840515884" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.08776344762503932" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0050330292544825414" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.13400440390059767" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.005819440075495438" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5486001887385971" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.03129915067631331" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.16231519345706197" reward="0.0008628679837261224"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0006499837504062399" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0009749756256093598" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.010399740006499838" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0019499512512187196" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0019499512512187196" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.013324666883327917" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Closed.Pressed" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Closed.Free" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.013649658758531037" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.003249918752031199" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.0055248618784530384" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Free" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.00032499187520311994" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0022749431264218393" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0035749106272343193" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.013974650633734157" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.0653233669158271" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.013649658758531037" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.027299317517062074" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.1647708807279818" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.03737406564835879" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07214819629509263" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.4153396165095873" reward="-0.008028906717467789"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.13032174195645108" reward="-0.008028906717467789"/>
</coulomb-mdp>
