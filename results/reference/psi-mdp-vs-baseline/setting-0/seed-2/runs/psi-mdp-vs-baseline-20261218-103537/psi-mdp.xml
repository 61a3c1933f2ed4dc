<?xml version="1.0"?>
<coulomb-mdp format="1" name="psi" gamma="0.9">
  <state name="Near.Shot.Open.Pressed"/>
  <state name="Near.Shot.Open.Marked" terminal="true"/>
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
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.02564102564102564" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.23076923076923078" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.4358974358974359" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.07692307692307693" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.02564102564102564" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.07692307692307693" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.05128205128205128" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.02564102564102564" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.05128205128205128" reward="0.04355839632848447"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.14285714285714285" reward="0.004952852736998706"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Near.Pass.Open.Free" probability="0.14285714285714285" reward="0.004952852736998706"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.6428571428571429" reward="0.004952852736998706"/>
  <transition from="Near.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.07142857142857142" reward="0.004952852736998706"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.45" reward="0.007616787856374899"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Pressed" probability="0.15" reward="0.007616787856374899"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Shot.Closed.Marked" probability="0.05" reward="0.007616787856374899"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.05" reward="0.007616787856374899"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.KickOff.Theirs" probability="0.05" reward="0.007616787856374899"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.1" reward="0.007616787856374899"/>
  <transition from="Near.Shot.Closed.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.15" reward="0.007616787856374899"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.2777777777777778" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Shot.Open.Marked" probability="0.05555555555555555" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.05555555555555555" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Near.Other.Closed.Pressed" probability="0.16666666666666666" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.05555555555555555" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.05555555555555555" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.1111111111111111" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.2222222222222222" reward="0.001062851291694493"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Shot.Open.Pressed" probability="0.23728813559322035" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Shot.Closed.Pressed" probability="0.01694915254237288" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Pressed" probability="0.11864406779661017" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Open.Marked" probability="0.01694915254237288" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Near.Other.Closed.Pressed" probability="0.0847457627118644" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.03389830508474576" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Attack" probability="0.03389830508474576" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.03389830508474576" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.2033898305084746" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.01694915254237288" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.01694915254237288" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.1694915254237288" reward="0.024936282934239787"/>
  <transition from="Near.Other.Open.Pressed" action="Kick" to="Stoppage.Corner.Ours" probability="0.01694915254237288" reward="0.024936282934239787"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Shot.Open.Pressed" probability="0.15789473684210525" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.05263157894736842" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.05263157894736842" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.42105263157894735" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.05263157894736842" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.10526315789473684" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.05263157894736842" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.05263157894736842" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Pressed" action="Move" to="Stoppage.KickOff.Ours" probability="0.05263157894736842" reward="0.0035925443113437754"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Marked" probability="0.02702702702702703" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Near.Shot.Open.Free" probability="0.08108108108108109" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Marked" probability="0.05405405405405406" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.05405405405405406" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.05405405405405406" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.02702702702702703" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.13513513513513514" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.02702702702702703" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Teammate.Attack" probability="0.02702702702702703" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.08108108108108109" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.2702702702702703" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.02702702702702703" reward="0.01090728174232145"/>
  <transition from="Mid.Shot.Open.Free" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.13513513513513514" reward="0.01090728174232145"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.16666666666666666" reward="0.004157826975765797"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.3333333333333333" reward="0.004157826975765797"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.16666666666666666" reward="0.004157826975765797"/>
  <transition from="Mid.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.3333333333333333" reward="0.004157826975765797"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.18333333333333332" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Marked" probability="0.016666666666666666" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.2833333333333333" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Pass.Closed.Free" probability="0.016666666666666666" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.4166666666666667" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.05" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="context.Loose.Attack" probability="0.016666666666666666" reward="0.00045327067404448085"/>
  <transition from="Mid.Pass.Open.Free" action="Move" to="Stoppage.KickOff.Theirs" probability="0.016666666666666666" reward="0.00045327067404448085"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Near.Other.Open.Pressed" probability="0.125" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Shot.Open.Pressed" probability="0.1111111111111111" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.05555555555555555" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.1736111111111111" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Marked" probability="0.041666666666666664" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Mid.Other.Closed.Pressed" probability="0.034722222222222224" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.020833333333333332" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.08333333333333333" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.013888888888888888" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Teammate.Attack" probability="0.034722222222222224" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.11805555555555555" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.09722222222222222" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.006944444444444444" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.KickOff.Ours" probability="0.006944444444444444" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Ours" probability="0.013888888888888888" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.041666666666666664" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.013888888888888888" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Move" to="MatchEnd" probability="0.006944444444444444" reward="0.0024142741875416373"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Pass.Open.Pressed" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Open.Pressed" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Mid.Other.Closed.Pressed" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Teammate.Attack" probability="0.13333333333333333" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Opponent.Attack" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.4" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.KickOff.Theirs" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Pressed" action="Kick" to="Stoppage.GoalKick.Theirs" probability="0.06666666666666667" reward="-0.005182174055859299"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Pressed" probability="0.0392156862745098" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Near.Other.Open.Marked" probability="0.0392156862745098" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Marked" probability="0.09803921568627451" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Shot.Open.Free" probability="0.0196078431372549" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.0784313725490196" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.43137254901960786" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.0196078431372549" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Mid.Other.Open.Free" probability="0.0784313725490196" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.0392156862745098" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.0196078431372549" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="context.Loose.Attack" probability="0.0392156862745098" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.KickOff.Theirs" probability="0.0196078431372549" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.058823529411764705" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Marked" action="Move" to="Stoppage.ThrowIn.Ours" probability="0.0196078431372549" reward="0.023706616669634622"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Near.Other.Open.Free" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.18867924528301888" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Pass.Open.Free" probability="0.39622641509433965" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Marked" probability="0.2830188679245283" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Mid.Other.Closed.Free" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Stoppage.FreeKick.Ours" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Move" to="MatchEnd" probability="0.018867924528301886" reward="0.0069105152174618965"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.3" reward="-0.005481373095864743"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Pressed" probability="0.1" reward="-0.005481373095864743"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Marked" probability="0.1" reward="-0.005481373095864743"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.1" reward="-0.005481373095864743"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Opponent.Attack" probability="0.1" reward="-0.005481373095864743"/>
  <transition from="Mid.Other.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.3" reward="-0.005481373095864743"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Shot.Open.Marked" probability="0.08823529411764706" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.29411764705882354" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.38235294117647056" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.029411764705882353" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.029411764705882353" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.058823529411764705" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.029411764705882353" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.058823529411764705" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.029411764705882353" reward="0.009421807917142781"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Pressed" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Shot.Open.Free" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.2" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Marked" action="Move" to="Stoppage.KickOff.Ours" probability="0.1" reward="0.0019847866892190352"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Mid.Shot.Open.Free" probability="0.15384615384615385" reward="0.007814718727206491"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.23076923076923078" reward="0.007814718727206491"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.3076923076923077" reward="0.007814718727206491"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.07692307692307693" reward="0.007814718727206491"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.15384615384615385" reward="0.007814718727206491"/>
  <transition from="Far.Shot.Open.Free" action="Move" to="context.Loose.Attack" probability="0.07692307692307693" reward="0.007814718727206491"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Mid.Shot.Open.Free" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Marked" probability="0.021052631578947368" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.05263157894736842" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.24210526315789474" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Pressed" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.1368421052631579" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Opponent.Midfield" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.07368421052631578" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.031578947368421054" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.3684210526315789" reward="0.023887368704881482"/>
  <transition from="Far.Shot.Open.Free" action="Kick" to="Stoppage.KickOff.Ours" probability="0.010526315789473684" reward="0.023887368704881482"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Mid.Pass.Open.Pressed" probability="0.009259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.10185185185185185" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.027777777777777776" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.25" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.3055555555555556" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.009259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.06481481481481481" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.09259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.009259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.009259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Attack" probability="0.009259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.027777777777777776" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.037037037037037035" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.009259259259259259" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.037037037037037035" reward="-0.002369795648834711"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Shot.Open.Pressed" probability="0.11864406779661017" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.03389830508474576" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Open.Marked" probability="0.06779661016949153" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Pass.Closed.Pressed" probability="0.01694915254237288" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.5084745762711864" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="Far.Other.Open.Marked" probability="0.01694915254237288" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.06779661016949153" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.01694915254237288" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.05084745762711865" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.03389830508474576" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.03389830508474576" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.03389830508474576" reward="-0.0018512908307395928"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.01818181818181818" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.2727272727272727" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.06363636363636363" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Pass.Open.Free" probability="0.09090909090909091" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.02727272727272727" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.23636363636363636" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Far.Other.Closed.Marked" probability="0.00909090909090909" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.09090909090909091" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.10909090909090909" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Opponent.Defence" probability="0.00909090909090909" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Defence" probability="0.01818181818181818" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.045454545454545456" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.00909090909090909" reward="0.0019084432880568174"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.2777777777777778" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Pass.Open.Free" probability="0.05555555555555555" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.1111111111111111" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.1111111111111111" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.05555555555555555" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Defence" probability="0.16666666666666666" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Marked" action="Kick" to="context.Loose.Midfield" probability="0.2222222222222222" reward="0.003506956546003582"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.09782608695652174" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Marked" probability="0.09782608695652174" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.32608695652173914" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.42391304347826086" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.010869565217391304" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.03260869565217391" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Move" to="Stoppage.DroppedBall" probability="0.010869565217391304" reward="0.0021889051398279063"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Mid.Pass.Open.Free" probability="0.013761467889908258" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.0871559633027523" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Marked" probability="0.07339449541284404" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.11009174311926606" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Pass.Closed.Free" probability="0.01834862385321101" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.01834862385321101" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.3256880733944954" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.013761467889908258" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.009174311926605505" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Teammate.Defence" probability="0.027522935779816515" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Opponent.Defence" probability="0.0045871559633027525" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Attack" probability="0.013761467889908258" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.12844036697247707" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.13761467889908258" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.013761467889908258" reward="0.009259686250842274"/>
  <transition from="Far.Pass.Open.Free" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.0045871559633027525" reward="0.009259686250842274"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Mid.Other.Open.Pressed" probability="0.0036900369003690036" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Open.Pressed" probability="0.055350553505535055" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Shot.Closed.Pressed" probability="0.0036900369003690036" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Pressed" probability="0.1918819188191882" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Pass.Open.Marked" probability="0.014760147601476014" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Pressed" probability="0.04428044280442804" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Open.Marked" probability="0.055350553505535055" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Far.Other.Closed.Pressed" probability="0.014760147601476014" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Attack" probability="0.007380073800738007" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Defence" probability="0.07749077490774908" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.14022140221402213" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Defence" probability="0.0036900369003690036" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Teammate.Midfield" probability="0.007380073800738007" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Defence" probability="0.12177121771217712" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Opponent.Midfield" probability="0.11808118081180811" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Attack" probability="0.007380073800738007" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Defence" probability="0.014760147601476014" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="context.Loose.Midfield" probability="0.08118081180811808" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.01845018450184502" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.GoalKick.Theirs" probability="0.0036900369003690036" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.01107011070110701" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Move" to="Stoppage.Corner.Theirs" probability="0.0036900369003690036" reward="0.004404144557266417"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Pass.Open.Pressed" probability="0.21428571428571427" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Far.Other.Open.Pressed" probability="0.07142857142857142" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.03571428571428571" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.10714285714285714" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Defence" probability="0.21428571428571427" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Opponent.Midfield" probability="0.10714285714285714" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Attack" probability="0.03571428571428571" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Defence" probability="0.03571428571428571" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="context.Loose.Midfield" probability="0.14285714285714285" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Pressed" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.03571428571428571" reward="-0.017337570908467475"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Pass.Open.Marked" probability="0.012658227848101266" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Pressed" probability="0.012658227848101266" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Mid.Other.Open.Marked" probability="0.05063291139240506" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Shot.Open.Marked" probability="0.06329113924050633" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Pressed" probability="0.05063291139240506" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Pass.Open.Marked" probability="0.3670886075949367" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Pressed" probability="0.17721518987341772" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Marked" probability="0.0379746835443038" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Far.Other.Open.Free" probability="0.06329113924050633" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Attack" probability="0.012658227848101266" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Defence" probability="0.05063291139240506" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.0759493670886076" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="context.Loose.Midfield" probability="0.012658227848101266" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Move" to="Stoppage.FreeKick.Theirs" probability="0.012658227848101266" reward="0.002620177741745549"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Pressed" probability="0.05" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Pass.Open.Marked" probability="0.2" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Pressed" probability="0.3" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Marked" probability="0.05" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Far.Other.Open.Free" probability="0.25" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.05" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.05" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Marked" action="Kick" to="Stoppage.ThrowIn.Theirs" probability="0.05" reward="0.0004551822234070719"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Mid.Other.Open.Free" probability="0.03409090909090909" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Shot.Open.Free" probability="0.14772727272727273" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Pass.Open.Free" probability="0.4090909090909091" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Marked" probability="0.14772727272727273" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Open.Free" probability="0.17045454545454544" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Far.Other.Closed.Free" probability="0.011363636363636364" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Defence" probability="0.022727272727272728" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.MeWithoutChoice.Midfield" probability="0.022727272727272728" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Defence" probability="0.011363636363636364" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="context.Loose.Midfield" probability="0.011363636363636364" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Move" to="Stoppage.ThrowIn.Theirs" probability="0.011363636363636364" reward="0.004031010759925318"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Mid.Other.Open.Free" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Shot.Open.Free" probability="0.12030075187969924" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Pass.Open.Free" probability="0.5714285714285714" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Marked" probability="0.05263157894736842" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Open.Free" probability="0.14285714285714285" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Far.Other.Closed.Free" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Defence" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.MeWithoutChoice.Midfield" probability="0.03759398496240601" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Defence" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="context.Loose.Midfield" probability="0.022556390977443608" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Ours" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="Stoppage.FreeKick.Theirs" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="Far.Other.Open.Free" action="Kick" to="MatchEnd" probability="0.007518796992481203" reward="0.004855606977142576"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.12903225806451613" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.1935483870967742" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.03225806451612903" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.3225806451612903" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.04838709677419355" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Teammate.Attack" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Teammate.Midfield" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Opponent.Attack" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="context.Loose.Attack" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.06451612903225806" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.016129032258064516" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.03225806451612903" reward="0.0005896403874284641"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.012987012987012988" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.03896103896103896" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.01948051948051948" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.01948051948051948" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.1038961038961039" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.025974025974025976" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.3246753246753247" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Teammate.Defence" probability="0.025974025974025976" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Defence" probability="0.1038961038961039" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Opponent.Midfield" probability="0.006493506493506494" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Defence" probability="0.2012987012987013" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="context.Loose.Midfield" probability="0.006493506493506494" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.006493506493506494" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.006493506493506494" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.006493506493506494" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.01948051948051948" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.012987012987012988" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.012987012987012988" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.032467532467532464" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Defence" action="Play" to="MatchEnd" probability="0.012987012987012988" reward="-0.011924234962734098"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.004310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.008620689655172414" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.004310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.017241379310344827" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Marked" probability="0.008620689655172414" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.004310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.05603448275862069" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.05603448275862069" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.017241379310344827" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.125" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.04310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.008620689655172414" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.008620689655172414" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.008620689655172414" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.4482758620689655" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.004310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.03879310344827586" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Attack" probability="0.004310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Defence" probability="0.004310344827586207" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="context.Loose.Midfield" probability="0.0603448275862069" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01293103448275862" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.021551724137931036" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.02586206896551724" reward="-0.0029747088301877635"/>
  <transition from="context.MeWithoutChoice.Midfield" action="Play" to="MatchEnd" probability="0.008620689655172414" reward="-0.0029747088301877635"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.004901960784313725" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.0012254901960784314" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Attack" probability="0.5955882352941176" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Teammate.Midfield" probability="0.01838235294117647" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Attack" probability="0.06372549019607843" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Opponent.Midfield" probability="0.006127450980392157" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Attack" probability="0.19117647058823528" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="context.Loose.Midfield" probability="0.006127450980392157" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.003676470588235294" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.007352941176470588" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.014705882352941176" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.0196078431372549" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0012254901960784314" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.03799019607843137" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.01715686274509804" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.0024509803921568627" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.003676470588235294" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="Stoppage.DroppedBall" probability="0.0024509803921568627" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Attack" action="Play" to="MatchEnd" probability="0.0024509803921568627" reward="0.00244327151762271"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005012531328320802" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.0015037593984962407" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.0010025062656641604" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Defence" probability="0.5969924812030075" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Teammate.Midfield" probability="0.03258145363408521" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Defence" probability="0.060651629072681706" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Opponent.Midfield" probability="0.0040100250626566416" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Defence" probability="0.20551378446115287" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="context.Loose.Midfield" probability="0.007518796992481203" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.0035087719298245615" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0040100250626566416" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.012531328320802004" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02055137844611529" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.002506265664160401" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.019548872180451128" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.014035087719298246" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0020050125313283208" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.006015037593984963" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="Stoppage.DroppedBall" probability="0.0005012531328320802" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Defence" action="Play" to="MatchEnd" probability="0.004511278195488722" reward="0.0015587238300685746"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.0014204545454545455" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0014204545454545455" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Attack" probability="0.1434659090909091" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Defence" probability="0.052556818181818184" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.4346590909090909" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Attack" probability="0.011363636363636364" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Defence" probability="0.005681818181818182" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.06676136363636363" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Attack" probability="0.03409090909090909" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Defence" probability="0.005681818181818182" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="context.Loose.Midfield" probability="0.18323863636363635" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0014204545454545455" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.014204545454545454" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.017045454545454544" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.0014204545454545455" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008522727272727272" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.009943181818181818" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.004261363636363636" reward="0.00040463910233746943"/>
  <transition from="context.Teammate.Midfield" action="Play" to="MatchEnd" probability="0.002840909090909091" reward="0.00040463910233746943"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.014198782961460446" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Shot.Open.Pressed" probability="0.004056795131845842" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Pass.Open.Pressed" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.05070993914807302" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Attack" probability="0.08113590263691683" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Teammate.Midfield" probability="0.008113590263691683" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Attack" probability="0.3184584178498986" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Opponent.Midfield" probability="0.08924949290060852" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Attack" probability="0.2616632860040568" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="context.Loose.Midfield" probability="0.05273833671399594" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.002028397565922921" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.02231237322515213" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.030425963488843813" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.006085192697768763" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008113590263691683" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.02434077079107505" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.010141987829614604" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Attack" action="Play" to="MatchEnd" probability="0.004056795131845842" reward="-0.005586310088590725"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.0011827321111768185" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.017740981667652277" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.010644589000591367" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Defence" probability="0.07983441750443525" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Teammate.Midfield" probability="0.002365464222353637" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Defence" probability="0.38083973979893554" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Opponent.Midfield" probability="0.028385570668243643" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Defence" probability="0.3654642223536369" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="context.Loose.Midfield" probability="0.018923713778829097" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.013010053222945003" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0059136605558840925" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01537551744529864" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.013601419278533412" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.02897693672383205" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.002365464222353637" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.011235955056179775" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.0017740981667652277" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Defence" action="Play" to="MatchEnd" probability="0.002365464222353637" reward="-0.008902842496183729"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0008382229673093043" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Shot.Open.Pressed" probability="0.0008382229673093043" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.004191114836546521" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.025146689019279127" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Defence" probability="0.0008382229673093043" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0016764459346186086" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Attack" probability="0.008382229673093043" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Defence" probability="0.00586756077116513" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.02933780385582565" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Attack" probability="0.024308466051969825" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Defence" probability="0.08130762782900251" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.34450963956412406" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Attack" probability="0.027661357921207042" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Defence" probability="0.039396479463537304" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="context.Loose.Midfield" probability="0.3319362950544845" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.00586756077116513" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.003352891869237217" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.014249790444258172" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.015088013411567477" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.00586756077116513" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0016764459346186086" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.02179379715004191" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.0008382229673093043" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.002514668901927913" reward="-0.00636323244500006"/>
  <transition from="context.Opponent.Midfield" action="Play" to="MatchEnd" probability="0.002514668901927913" reward="-0.00636323244500006"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Pressed" probability="0.0015641293013555788" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Marked" probability="0.0005213764337851929" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Open.Free" probability="0.005213764337851929" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Shot.Closed.Pressed" probability="0.0020855057351407717" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Pressed" probability="0.004171011470281543" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Near.Other.Open.Marked" probability="0.0005213764337851929" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Marked" probability="0.0015641293013555788" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Shot.Open.Free" probability="0.0046923879040667365" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Pass.Open.Free" probability="0.008342022940563087" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Pressed" probability="0.018769551616266946" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Marked" probability="0.006256517205422315" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Open.Free" probability="0.009384775808133473" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Mid.Other.Closed.Pressed" probability="0.0010427528675703858" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Pass.Open.Pressed" probability="0.0010427528675703858" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Far.Other.Open.Pressed" probability="0.0005213764337851929" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Attack" probability="0.0020855057351407717" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0010427528675703858" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Attack" probability="0.08289885297184567" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Teammate.Midfield" probability="0.005735140771637122" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Attack" probability="0.08915537017726799" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Opponent.Midfield" probability="0.015119916579770595" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Attack" probability="0.4812304483837331" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="context.Loose.Midfield" probability="0.06465067778936393" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Ours" probability="0.0026068821689259644" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.KickOff.Theirs" probability="0.005213764337851929" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Ours" probability="0.01824817518248175" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02346193952033368" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Ours" probability="0.013034410844629822" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.01824817518248175" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.05995828988529719" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.029197080291970802" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Ours" probability="0.01564129301355579" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="Stoppage.Corner.Theirs" probability="0.0031282586027111575" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Attack" action="Play" to="MatchEnd" probability="0.0036496350364963502" reward="-0.004637128975056338"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Pressed" probability="0.00016826518593303046" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Shot.Open.Free" probability="0.0005047955577990914" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Pressed" probability="0.001177856301531213" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Marked" probability="0.0005047955577990914" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Pass.Open.Free" probability="0.006898872623254249" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Pressed" probability="0.004711425206124852" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Marked" probability="0.0010095911155981827" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Far.Other.Open.Free" probability="0.002355712603062426" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Defence" probability="0.004374894834258792" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.0003365303718660609" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Defence" probability="0.09708901228335858" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Teammate.Midfield" probability="0.004374894834258792" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Defence" probability="0.11408379606259465" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Opponent.Midfield" probability="0.007740198552919401" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Defence" probability="0.552246340232206" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="context.Loose.Midfield" probability="0.02978293791014639" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Ours" probability="0.001850917045263335" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.KickOff.Theirs" probability="0.0006730607437321219" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Ours" probability="0.016489988221436984" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.02170620898536093" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Ours" probability="0.02204273935722699" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.008244994110718492" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.03028773346794548" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.05283526838297156" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Ours" probability="0.006562342251388188" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="Stoppage.Corner.Theirs" probability="0.007235402995120309" reward="0.002787927462551624"/>
  <transition from="context.Loose.Defence" action="Play" to="MatchEnd" probability="0.004711425206124852" reward="0.002787927462551624"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Shot.Open.Free" probability="0.0006131207847946045" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Pass.Open.Free" probability="0.0006131207847946045" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Pressed" probability="0.0006131207847946045" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Mid.Other.Open.Marked" probability="0.0006131207847946045" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Shot.Open.Free" probability="0.010116492949110975" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Pressed" probability="0.003678724708767627" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Marked" probability="0.0018393623543838135" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Open.Free" probability="0.014714898835070508" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Pass.Closed.Free" probability="0.00030656039239730225" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Pressed" probability="0.011342734518700184" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Marked" probability="0.001226241569589209" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Far.Other.Open.Free" probability="0.010423053341508276" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Attack" probability="0.00030656039239730225" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.MeWithoutChoice.Midfield" probability="0.006437768240343348" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Attack" probability="0.003372164316370325" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Defence" probability="0.01072961373390558" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Teammate.Midfield" probability="0.07112201103617413" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Attack" probability="0.012875536480686695" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Defence" probability="0.024524831391784182" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Opponent.Midfield" probability="0.15113427345187003" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Attack" probability="0.04291845493562232" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Defence" probability="0.07081545064377683" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="context.Loose.Midfield" probability="0.41569589209074187" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Ours" probability="0.0030656039239730227" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.KickOff.Theirs" probability="0.001226241569589209" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Ours" probability="0.022685469037400367" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.FreeKick.Theirs" probability="0.023298589822194973" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Ours" probability="0.012262415695892091" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.GoalKick.Theirs" probability="0.0061312078479460455" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Ours" probability="0.030349478847332925" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.ThrowIn.Theirs" probability="0.023911710606989576" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Ours" probability="0.005211526670754138" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="Stoppage.Corner.Theirs" probability="0.003372164316370325" reward="-0.003965852342438465"/>
  <transition from="context.Loose.Midfield" action="Play" to="MatchEnd" probability="0.002452483139178418" reward="-0.003965852342438465"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Defence" probability="0.49107142857142855" reward="0"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="context.Loose.Midfield" probability="0.5089285714285714" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.020833333333333332" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.020833333333333332" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Defence" probability="0.4583333333333333" reward="0"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.5" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.2191358024691358" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.4722222222222222" reward="0"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.30864197530864196" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.12376237623762376" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.38366336633663367" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.48267326732673266" reward="0"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.009900990099009901" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Attack" probability="0.007575757575757576" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Defence" probability="0.8636363636363636" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="context.Loose.Midfield" probability="0.11363636363636363" reward="0"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.015151515151515152" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Attack" probability="0.008928571428571428" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.008928571428571428" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Attack" probability="0.5714285714285714" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Defence" probability="0.15178571428571427" reward="0"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.25892857142857145" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Attack" probability="0.1747787610619469" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Defence" probability="0.46238938053097345" reward="0"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="context.Loose.Midfield" probability="0.36283185840707965" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Defence" probability="0.005813953488372093" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Opponent.Midfield" probability="0.001937984496124031" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Attack" probability="0.07751937984496124" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Defence" probability="0.563953488372093" reward="0"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.3507751937984496" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Attack" probability="0.4423076923076923" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Defence" probability="0.36538461538461536" reward="0"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="context.Loose.Midfield" probability="0.19230769230769232" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Attack" probability="0.011904761904761904" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Defence" probability="0.7619047619047619" reward="0"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="context.Loose.Midfield" probability="0.2261904761904762" reward="0"/>
</coulomb-mdp>
