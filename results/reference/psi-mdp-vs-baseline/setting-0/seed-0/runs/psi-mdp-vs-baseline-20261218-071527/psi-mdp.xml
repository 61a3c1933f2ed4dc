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
  <state name="Mid.Other.Closed.Pressed" terminal="true"/>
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
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.125" reward="-0.0023901165653458924"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.20833333333333334" reward="-0.0023901165653458924"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.375" reward="-0.0023901165653458924"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.2916666666666667" reward="-0.0023901165653458924"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Pressed" probability="0.2631578947368421" reward="0.0033528660057832575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.10526315789473684" reward="0.0033528660057832575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Shot.Closed.Marked" probability="0.3157894736842105" reward="0.0033528660057832575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.21052631578947367" reward="0.0033528660057832575"/>
  <transition from="Near.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.10526315789473684" reward="0.0033528660057832575"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.8125" reward="0.010326087194067681"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.0625" reward="0.010326087194067681"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="Near.Pass.Open.Marked" probability="0.0625" reward="0.010326087194067681"/>
  <transition from="Near.Shot.Open.Free" action="Move" to="context.Teammate.Attack" probability="0.0625" reward="0.010326087194067681"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.5384615384615384" reward="0.0027120587743220265"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="MatchEnd" probability="0.46153846153846156" reward="0.0027120587743220265"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.3488372093023256" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.023255813953488372" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Marked" probability="0.023255813953488372" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.09302325581395349" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.046511627906976744" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.023255813953488372" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.023255813953488372" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.06976744186046512" reward="0.009143407562049767"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.3488372093023256" reward="0.009143407562049767"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2" reward="0.0021940063014332187"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Open.Marked" probability="0.1" reward="0.0021940063014332187"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.1" reward="0.0021940063014332187"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.5" reward="0.0021940063014332187"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.1" reward="0.0021940063014332187"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Marked" probability="0.2" reward="0.0012692143015638822"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Near.Shot.Open.Free" probability="0.1" reward="0.0012692143015638822"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Pass.Open.Pressed" probability="0.1" reward="0.0012692143015638822"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.1" reward="0.0012692143015638822"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.4" reward="0.0012692143015638822"/>
  <transition from="Mid.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.1" reward="0.0012692143015638822"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Marked" probability="0.0392156862745098" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Near.Shot.Open.Free" probability="0.23529411764705882" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Marked" probability="0.058823529411764705" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.0392156862745098" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.2549019607843137" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.058823529411764705" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.0196078431372549" reward="0.0035277696468789255"/>
  <transition from="Mid.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.29411764705882354" reward="0.0035277696468789255"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Shot.Closed.Pressed" probability="0.09090909090909091" reward="0.001002942402710276"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Marked" probability="0.09090909090909091" reward="0.001002942402710276"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.7272727272727273" reward="0.001002942402710276"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.09090909090909091" reward="0.001002942402710276"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.28" reward="0.0049124537876186645"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.1" reward="0.0049124537876186645"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.18" reward="0.0049124537876186645"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.34" reward="0.0049124537876186645"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.06" reward="0.0049124537876186645"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.02" reward="0.0049124537876186645"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.02" reward="0.0049124537876186645"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.13592233009708737" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.08737864077669903" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.04854368932038835" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.23300970873786409" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.08737864077669903" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.06796116504854369" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.009708737864077669" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.019417475728155338" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.02912621359223301" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.009708737864077669" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.019417475728155338" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.009708737864077669" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.0970873786407767" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.0970873786407767" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.04854368932038835" reward="0.004273870539001586"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.1111111111111111" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.16666666666666666" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.1111111111111111" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.05555555555555555" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.05555555555555555" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.4444444444444444" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.05555555555555555" reward="0.003388500114892628"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.16" reward="0.0006011169493500196"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.16" reward="0.0006011169493500196"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.48" reward="0.0006011169493500196"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.08" reward="0.0006011169493500196"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.04" reward="0.0006011169493500196"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.08" reward="0.0006011169493500196"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Near.Other.Open.Marked" probability="0.024390243902439025" reward="0.009358230698892975"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.2682926829268293" reward="0.009358230698892975"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.4146341463414634" reward="0.009358230698892975"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.14634146341463414" reward="0.009358230698892975"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.07317073170731707" reward="0.009358230698892975"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Closed.Free" probability="0.024390243902439025" reward="0.009358230698892975"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="MatchEnd" probability="0.04878048780487805" reward="0.009358230698892975"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.07142857142857142" reward="0.014865497873826435"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.32142857142857145" reward="0.014865497873826435"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.5" reward="0.014865497873826435"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="MatchEnd" probability="0.10714285714285714" reward="0.014865497873826435"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.2857142857142857" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.2857142857142857" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.07142857142857142" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.07142857142857142" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.07142857142857142" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.07142857142857142" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="MatchEnd" probability="0.14285714285714285" reward="-0.0010458781728430277"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.14736842105263157" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.24210526315789474" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3263157894736842" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.24210526315789474" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.010526315789473684" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Teammate.Defence" probability="0.010526315789473684" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.010526315789473684" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="MatchEnd" probability="0.010526315789473684" reward="0.0076833233481723336"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.041237113402061855" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05154639175257732" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.4329896907216495" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.1134020618556701" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.010309278350515464" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.020618556701030927" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.041237113402061855" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.030927835051546393" reward="0.01701086785200699"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.25773195876288657" reward="0.01701086785200699"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.008547008547008548" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.02564102564102564" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.042735042735042736" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.3076923076923077" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3247863247863248" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.008547008547008548" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.02564102564102564" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.017094017094017096" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.008547008547008548" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.02564102564102564" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.008547008547008548" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.017094017094017096" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.008547008547008548" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="MatchEnd" probability="0.17094017094017094" reward="-0.004517357433923812"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.1016949152542373" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.03389830508474576" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.13559322033898305" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.5423728813559322" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.01694915254237288" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.01694915254237288" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.03389830508474576" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.01694915254237288" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.01694915254237288" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.05084745762711865" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="MatchEnd" probability="0.03389830508474576" reward="-0.00022643481342105785"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.006896551724137931" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.05517241379310345" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.21379310344827587" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.041379310344827586" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.10344827586206896" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.006896551724137931" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.3103448275862069" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.10344827586206896" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.013793103448275862" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Teammate.Defence" probability="0.006896551724137931" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.006896551724137931" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.020689655172413793" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.006896551724137931" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="MatchEnd" probability="0.10344827586206896" reward="0.00016765047224086887"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.4" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.1" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.15" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.05" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Defence" probability="0.05" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Opponent.Midfield" probability="0.05" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.2" reward="-0.009015789496023212"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.0018018018018018018" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.15855855855855855" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.04864864864864865" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3207207207207207" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.0018018018018018018" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.0036036036036036037" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.34954954954954953" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.0036036036036036037" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03423423423423423" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.04504504504504504" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Opponent.Midfield" probability="0.0018018018018018018" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Defence" probability="0.016216216216216217" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.0036036036036036037" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="MatchEnd" probability="0.010810810810810811" reward="0.0006345975044946049"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.0958904109589041" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.0821917808219178" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.0958904109589041" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.3972602739726027" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.0136986301369863" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.0136986301369863" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.0273972602739726" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Midfield" probability="0.0136986301369863" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.0136986301369863" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.0821917808219178" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.136986301369863" reward="0.003922719345729975"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="MatchEnd" probability="0.0273972602739726" reward="0.003922719345729975"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.0035587188612099642" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.010676156583629894" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.0035587188612099642" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.03558718861209965" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.2526690391459075" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.0071174377224199285" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.11387900355871886" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.09252669039145907" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.0071174377224199285" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.03558718861209965" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.060498220640569395" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.010676156583629894" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.014234875444839857" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.0035587188612099642" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.07473309608540925" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.10676156583629894" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.0035587188612099642" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.02491103202846975" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.1387900355871886" reward="0.0020322305383685384"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.04477611940298507" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Shot.Closed.Pressed" probability="0.014925373134328358" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.19402985074626866" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.19402985074626866" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.014925373134328358" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Closed.Pressed" probability="0.04477611940298507" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.08955223880597014" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.1044776119402985" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Teammate.Defence" probability="0.014925373134328358" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.1044776119402985" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.029850746268656716" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.029850746268656716" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="MatchEnd" probability="0.11940298507462686" reward="0.0016910140679331402"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.030303030303030304" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.015151515151515152" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.015151515151515152" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.2878787878787879" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.007575757575757576" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Closed.Marked" probability="0.007575757575757576" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.30303030303030304" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.030303030303030304" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.06060606060606061" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.022727272727272728" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.015151515151515152" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.007575757575757576" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.015151515151515152" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="MatchEnd" probability="0.18181818181818182" reward="0.0026781238105824793"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.06666666666666667" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.3333333333333333" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.26666666666666666" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.06666666666666667" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.06666666666666667" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.13333333333333333" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.06666666666666667" reward="-7.305942245328216e-06"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.003105590062111801" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Marked" probability="0.003105590062111801" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.09627329192546584" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.003105590062111801" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.6428571428571429" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Closed.Free" probability="0.003105590062111801" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.07763975155279502" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.10559006211180125" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.006211180124223602" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.024844720496894408" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.009316770186335404" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.003105590062111801" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Move" to="MatchEnd" probability="0.021739130434782608" reward="0.002095671282432002"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.11764705882352941" reward="-0.00014356540021176172"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.058823529411764705" reward="-0.00014356540021176172"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.6176470588235294" reward="-0.00014356540021176172"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.08823529411764706" reward="-0.00014356540021176172"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.08823529411764706" reward="-0.00014356540021176172"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.029411764705882353" reward="-0.00014356540021176172"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.07692307692307693" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.38461538461538464" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.07692307692307693" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.07692307692307693" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.23076923076923078" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Teammate.Midfield" probability="0.07692307692307693" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.07692307692307693" reward="-0.0037918584641502984"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Marked" probability="0.006172839506172839" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.012345679012345678" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.030864197530864196" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.018518518518518517" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.07407407407407407" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.1111111111111111" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.043209876543209874" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Free" probability="0.030864197530864196" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.2716049382716049" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.030864197530864196" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.1111111111111111" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.16666666666666666" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.09259259259259259" reward="-0.009342461442720997"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.008547008547008548" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.008547008547008548" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.07692307692307693" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.08547008547008547" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.1794871794871795" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.1623931623931624" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.1282051282051282" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.05128205128205128" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.008547008547008548" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.017094017094017096" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.008547008547008548" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.1794871794871795" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.017094017094017096" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.042735042735042736" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.008547008547008548" reward="-0.0009429057719889512"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.017094017094017096" reward="-0.0009429057719889512"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.0013568521031207597" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.0027137042062415195" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.0027137042062415195" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.6445047489823609" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.032564450474898234" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.029850746268656716" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.005427408412483039" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.08955223880597014" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.0067842605156037995" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.18453188602442333" reward="0.004572296334398551"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.00044863167339614175" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.00044863167339614175" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0022431583669807087" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0008972633467922835" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.00044863167339614175" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Free" probability="0.00044863167339614175" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0008972633467922835" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.6428891879766712" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.029609690444145357" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.05293853746074473" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.005383580080753701" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.10363391655450875" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.004486316733961417" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.15522655899506504" reward="0.0005383698152846257"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.0011148272017837235" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.0011148272017837235" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0011148272017837235" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.10479375696767002" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.03678929765886288" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.5551839464882943" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.004459308807134894" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.006688963210702341" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03901895206243032" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.014492753623188406" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.008918617614269788" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.08138238573021182" reward="0.0017318228264555546"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.14492753623188406" reward="0.0017318228264555546"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.002551020408163265" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.007653061224489796" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.002551020408163265" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.02295918367346939" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.002551020408163265" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.002551020408163265" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.061224489795918366" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.015306122448979591" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.30612244897959184" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.10459183673469388" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.3137755102040816" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.08673469387755102" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.07142857142857142" reward="-0.011720178459728569"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.0005128205128205128" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.002564102564102564" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005128205128205128" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.011794871794871795" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0010256410256410256" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Closed.Pressed" probability="0.0005128205128205128" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0041025641025641026" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.0641025641025641" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.0035897435897435897" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.39692307692307693" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.029743589743589743" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.37948717948717947" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.02" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.08512820512820513" reward="-0.009701334032592763"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.003352891869237217" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0008382229673093043" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.028499580888516344" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0016764459346186086" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0008382229673093043" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0008382229673093043" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.003352891869237217" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.002514668901927913" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.006705783738474434" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.037720033528918694" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.030176026823134954" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.055322715842414084" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.35456831517183574" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.010896898575020955" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.07627829002514669" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.3193629505448449" reward="-0.008201882311315606"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.06705783738474434" reward="-0.008201882311315606"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0013413816230717639" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0006706908115358819" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.004024144869215292" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0013413816230717639" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.004024144869215292" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.0006706908115358819" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0006706908115358819" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.00335345405767941" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.007377598926894702" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.017437961099932932" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0006706908115358819" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.012072434607645875" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Shot.Open.Free" probability="0.0013413816230717639" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Free" probability="0.002012072434607646" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0013413816230717639" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Free" probability="0.0013413816230717639" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0013413816230717639" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.08316566063044936" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.01006036217303823" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.10663983903420524" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.028839704896042925" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4815560026827633" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.07243460764587525" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.15627095908786048" reward="-0.011454097237430266"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.00017137960582690659" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.001199657240788346" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0006855184233076263" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.006512425021422451" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.004970008568980291" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0005141388174807198" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.002399314481576692" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.006512425021422451" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.00034275921165381317" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.0961439588688946" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.005484147386461011" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.14207369323050556" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.007712082262210797" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.5239074550128535" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.0363324764353042" reward="0.00360847558046801"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.16503856041131104" reward="0.00360847558046801"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Pressed" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0009900990099009901" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0006600660066006601" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.009240924092409241" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0013201320132013201" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0029702970297029703" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.013201320132013201" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.010561056105610561" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.0019801980198019802" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.006930693069306931" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Closed.Pressed" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.00033003300330033004" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.005610561056105611" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.0042904290429042905" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.017161716171617162" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.06369636963696369" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.011881188118811881" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.033003300330033" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.16105610561056105" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.04422442244224423" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.06897689768976897" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.3910891089108911" reward="-0.0060811504587655295"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.14884488448844885" reward="-0.0060811504587655295"/>
</coulomb-mdp>
