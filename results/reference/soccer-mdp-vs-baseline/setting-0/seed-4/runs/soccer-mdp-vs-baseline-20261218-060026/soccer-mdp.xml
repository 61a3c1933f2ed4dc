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
  <state name="Teammate/Attack/Near/Side"/>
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
  <state name="Teammate/Midfield/At/Side" terminal="true"/>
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
  <state name="Opponent/Midfield/At/Ahead"/>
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
  <state name="Loose/Attack/Near/Behind"/>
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
  <state name="Loose/Defence/Far/Side" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6101694915254238" reward="0.0020204622602579595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.06779661016949153" reward="0.0020204622602579595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.059322033898305086" reward="0.0020204622602579595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.00847457627118644" reward="0.0020204622602579595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.2288135593220339" reward="0.0020204622602579595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.025423728813559324" reward="0.0020204622602579595"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8245614035087719" reward="0.0016051279567342882"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.017543859649122806" reward="0.0016051279567342882"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.15789473684210525" reward="0.0016051279567342882"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.7666666666666667" reward="0.005221684572606891"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.06666666666666667" reward="0.005221684572606891"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.1" reward="0.005221684572606891"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.03333333333333333" reward="0.005221684572606891"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="MatchEnd" probability="0.03333333333333333" reward="0.005221684572606891"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.72" reward="0.0076155257840414955"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.04" reward="0.0076155257840414955"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.08" reward="0.0076155257840414955"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.04" reward="0.0076155257840414955"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.12" reward="0.0076155257840414955"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6607142857142857" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.07142857142857142" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.01488095238095238" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.050595238095238096" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.005952380952380952" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.002976190476190476" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.19345238095238096" reward="-0.0005258059909300798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.6581196581196581" reward="0.0004632369670798691"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.008547008547008548" reward="0.0004632369670798691"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.08547008547008547" reward="0.0004632369670798691"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.008547008547008548" reward="0.0004632369670798691"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.05128205128205128" reward="0.0004632369670798691"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.18803418803418803" reward="0.0004632369670798691"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.62" reward="-0.0052777374897499145"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.06" reward="-0.0052777374897499145"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.08" reward="-0.0052777374897499145"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.16" reward="-0.0052777374897499145"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.06" reward="-0.0052777374897499145"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.02" reward="-0.0052777374897499145"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.6363636363636364" reward="-0.005317235863318609"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.0707070707070707" reward="-0.005317235863318609"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.050505050505050504" reward="-0.005317235863318609"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.21212121212121213" reward="-0.005317235863318609"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.020202020202020204" reward="-0.005317235863318609"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.010101010101010102" reward="-0.005317235863318609"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7254901960784313" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Side" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/Mid/Ahead" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.032679738562091505" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.1895424836601307" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.006535947712418301" reward="0.00010438673683877252"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.9214285714285714" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.007142857142857143" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.0035714285714285713" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.0035714285714285713" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.0035714285714285713" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.0035714285714285713" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.05357142857142857" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.0035714285714285713" reward="6.017220838760747e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.0005706878022077949"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.9130434782608695" reward="-0.0005706878022077949"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.043478260869565216" reward="-0.0005706878022077949"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.023391812865497075" reward="0.002390747409204129"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.023391812865497075" reward="0.002390747409204129"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7076023391812866" reward="0.002390747409204129"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.05847953216374269" reward="0.002390747409204129"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.13450292397660818" reward="0.002390747409204129"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.04093567251461988" reward="0.002390747409204129"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Side" probability="0.011695906432748537" reward="0.002390747409204129"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.3157894736842105" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.21052631578947367" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.05263157894736842" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.15789473684210525" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.05263157894736842" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05263157894736842" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.10526315789473684" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.05263157894736842" reward="0.004760098829206187"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3695652173913043" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.06521739130434782" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.13043478260869565" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08695652173913043" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.021739130434782608" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.17391304347826086" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.10869565217391304" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.021739130434782608" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.021739130434782608" reward="0.0038097616187615256"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/At/Ahead" probability="0.06666666666666667" reward="0.006783858686117001"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.26666666666666666" reward="0.006783858686117001"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.13333333333333333" reward="0.006783858686117001"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.26666666666666666" reward="0.006783858686117001"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.13333333333333333" reward="0.006783858686117001"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.13333333333333333" reward="0.006783858686117001"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.046511627906976744" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6356589147286822" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.015503875968992248" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.046511627906976744" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.031007751937984496" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.007751937984496124" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.18604651162790697" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.007751937984496124" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.007751937984496124" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.007751937984496124" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.007751937984496124" reward="-0.0018538167842141555"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.10526315789473684" reward="-0.000630883641906591"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.7368421052631579" reward="-0.000630883641906591"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05263157894736842" reward="-0.000630883641906591"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.10526315789473684" reward="-0.000630883641906591"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.352112676056338" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.09859154929577464" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.04225352112676056" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2676056338028169" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.15492957746478872" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.014084507042253521" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.028169014084507043" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Side" probability="0.014084507042253521" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.028169014084507043" reward="-0.0017549925496694947"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.2" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.2" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.2" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.08571428571428572" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.05714285714285714" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.02857142857142857" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.02857142857142857" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.02857142857142857" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.08571428571428572" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/At/Side" probability="0.08571428571428572" reward="-0.0031178465010930074"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.09523809523809523" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.09523809523809523" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.23809523809523808" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.09523809523809523" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.23809523809523808" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.047619047619047616" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.047619047619047616" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.09523809523809523" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.047619047619047616" reward="0.001042754562207493"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.036585365853658534" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.08536585365853659" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.036585365853658534" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.10975609756097561" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.036585365853658534" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.07317073170731707" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.024390243902439025" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.024390243902439025" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.06097560975609756" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.012195121951219513" reward="1.0567079226045001e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.021834061135371178" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.38427947598253276" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.08733624454148471" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3406113537117904" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.008733624454148471" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.017467248908296942" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.07423580786026202" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.013100436681222707" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.013100436681222707" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.004366812227074236" reward="-0.000903796145083122"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.5185185185185185" reward="0.005427934912099487"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.07407407407407407" reward="0.005427934912099487"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Behind" probability="0.037037037037037035" reward="0.005427934912099487"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2962962962962963" reward="0.005427934912099487"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.037037037037037035" reward="0.005427934912099487"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.037037037037037035" reward="0.005427934912099487"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.024390243902439025" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.012195121951219513" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.1951219512195122" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.2073170731707317" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.24390243902439024" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.14634146341463414" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.012195121951219513" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.012195121951219513" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.024390243902439025" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04878048780487805" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.012195121951219513" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.06097560975609756" reward="0.00130916858506309"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.15723270440251572" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.012578616352201259" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6666666666666666" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.006289308176100629" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Behind" probability="0.006289308176100629" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.012578616352201259" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.06289308176100629" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.050314465408805034" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.006289308176100629" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.018867924528301886" reward="-0.0004836238268349216"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.0027472527472527475" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.0027472527472527475" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.21428571428571427" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.005494505494505495" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.5879120879120879" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.02197802197802198" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.02197802197802198" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.0027472527472527475" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.02197802197802198" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.005494505494505495" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.027472527472527472" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.005494505494505495" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.0027472527472527475" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.06318681318681318" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.0027472527472527475" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.008241758241758242" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0027472527472527475" reward="0.0007524761784204159"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.007246376811594203" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.036231884057971016" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7608695652173914" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.014492753623188406" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.050724637681159424" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.007246376811594203" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.028985507246376812" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.007246376811594203" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.007246376811594203" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.06521739130434782" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.014492753623188406" reward="-0.001633113959320163"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.13793103448275862" reward="-0.004581032891188079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7931034482758621" reward="-0.004581032891188079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.034482758620689655" reward="-0.004581032891188079"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.034482758620689655" reward="-0.004581032891188079"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.06666666666666667" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.6" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.17777777777777778" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.022222222222222223" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08888888888888889" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.022222222222222223" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.022222222222222223" reward="0.007714610170874778"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06077348066298342" reward="0.0023108335065802096"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.7071823204419889" reward="0.0023108335065802096"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.022099447513812154" reward="0.0023108335065802096"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0055248618784530384" reward="0.0023108335065802096"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.143646408839779" reward="0.0023108335065802096"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.06077348066298342" reward="0.0023108335065802096"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.07407407407407407" reward="0.011270329571741749"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7037037037037037" reward="0.011270329571741749"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.14814814814814814" reward="0.011270329571741749"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.07407407407407407" reward="0.011270329571741749"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0547945205479452" reward="0.006056993594831247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6575342465753424" reward="0.006056993594831247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.0136986301369863" reward="0.006056993594831247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1643835616438356" reward="0.006056993594831247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0958904109589041" reward="0.006056993594831247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0136986301369863" reward="0.006056993594831247"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.027777777777777776" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.1388888888888889" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.027777777777777776" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.16666666666666666" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3333333333333333" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.19444444444444445" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.027777777777777776" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.08333333333333333" reward="0.00032978855443539307"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05263157894736842" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.05263157894736842" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.42105263157894735" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.21052631578947367" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.15789473684210525" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05263157894736842" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.05263157894736842" reward="1.7321944089064476e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.03896103896103896" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.025974025974025976" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.03896103896103896" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.5194805194805194" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.06493506493506493" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Behind" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.12987012987012986" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.012987012987012988" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.05194805194805195" reward="0.004498490534436506"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.003952569169960474" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.05928853754940711" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.011857707509881422" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.039525691699604744" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.03162055335968379" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.003952569169960474" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4624505928853755" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.07509881422924901" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.25296442687747034" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.015810276679841896" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.019762845849802372" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.015810276679841896" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.007905138339920948" reward="0.0006712912661872609"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01639344262295082" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.19672131147540983" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.2786885245901639" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.29508196721311475" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16393442622950818" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.03278688524590164" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="MatchEnd" probability="0.01639344262295082" reward="0.0015382278043841178"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.13043478260869565" reward="-0.0019130900192034436"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.043478260869565216" reward="-0.0019130900192034436"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.17391304347826086" reward="-0.0019130900192034436"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.5652173913043478" reward="-0.0019130900192034436"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.043478260869565216" reward="-0.0019130900192034436"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.043478260869565216" reward="-0.0019130900192034436"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.005154639175257732" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.020618556701030927" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.03865979381443299" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.002577319587628866" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.20103092783505155" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.007731958762886598" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6211340206185567" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.023195876288659795" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.015463917525773196" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.002577319587628866" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.04896907216494845" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.005154639175257732" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.007731958762886598" reward="0.00031481256021577945"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0045871559633027525" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.009174311926605505" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.03669724770642202" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.009174311926605505" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7798165137614679" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0045871559633027525" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03211009174311927" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0045871559633027525" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.11009174311926606" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.009174311926605505" reward="0.00021324524235438212"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.03333333333333333" reward="-0.0003560058982345366"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.9" reward="-0.0003560058982345366"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.0003560058982345366"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.029411764705882353" reward="0.0026177110085242247"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7352941176470589" reward="0.0026177110085242247"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.11764705882352941" reward="0.0026177110085242247"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.058823529411764705" reward="0.0026177110085242247"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.029411764705882353" reward="0.0026177110085242247"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.029411764705882353" reward="0.0026177110085242247"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.019230769230769232" reward="0.0017060983010498364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.057692307692307696" reward="0.0017060983010498364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.057692307692307696" reward="0.0017060983010498364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.7307692307692307" reward="0.0017060983010498364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.038461538461538464" reward="0.0017060983010498364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.07692307692307693" reward="0.0017060983010498364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.019230769230769232" reward="0.0017060983010498364"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.25" reward="0.00016918723480551155"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.08333333333333333" reward="0.00016918723480551155"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.08333333333333333" reward="0.00016918723480551155"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.4166666666666667" reward="0.00016918723480551155"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.16666666666666666" reward="0.00016918723480551155"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.37142857142857144" reward="-0.0029662612178679203"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.17142857142857143" reward="-0.0029662612178679203"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.02857142857142857" reward="-0.0029662612178679203"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.2" reward="-0.0029662612178679203"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.05714285714285714" reward="-0.0029662612178679203"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.17142857142857143" reward="-0.0029662612178679203"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.008149606313697115"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4166666666666667" reward="-0.008149606313697115"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.25" reward="-0.008149606313697115"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.08333333333333333" reward="-0.008149606313697115"/>
  <transition from="Opponent/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.16666666666666666" reward="-0.008149606313697115"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.2" reward="-0.010703803963607213"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.26666666666666666" reward="-0.010703803963607213"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5333333333333333" reward="-0.010703803963607213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.2711864406779661" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Side" probability="0.01694915254237288" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03389830508474576" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.03389830508474576" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.01694915254237288" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.05084745762711865" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.01694915254237288" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.22033898305084745" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05084745762711865" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.2033898305084746" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05084745762711865" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03389830508474576" reward="-0.001822990561969498"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.16666666666666666" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.05555555555555555" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.1111111111111111" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.3888888888888889" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.1111111111111111" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05555555555555555" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.05555555555555555" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.05555555555555555" reward="-0.0015348996099004207"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.06557377049180328" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.04918032786885246" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.01639344262295082" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.06557377049180328" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.01639344262295082" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.01639344262295082" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.5245901639344263" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.01639344262295082" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.03278688524590164" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08196721311475409" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.01639344262295082" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.04918032786885246" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03278688524590164" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.01639344262295082" reward="-0.0051094520384107585"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.07142857142857142" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.04285714285714286" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.07142857142857142" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.014285714285714285" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.014285714285714285" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.08571428571428572" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.04285714285714286" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.42857142857142855" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.02857142857142857" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.02857142857142857" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.04285714285714286" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.02857142857142857" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.014285714285714285" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.02857142857142857" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.014285714285714285" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.02857142857142857" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.014285714285714285" reward="0.0003733842692387454"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.25" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.14285714285714285" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.07142857142857142" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.10714285714285714" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.14285714285714285" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.03571428571428571" reward="-0.008407308857916285"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.125" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.041666666666666664" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.041666666666666664" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.08333333333333333" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.20833333333333334" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.125" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3333333333333333" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.041666666666666664" reward="-0.022386327836011802"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.029411764705882353" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.058823529411764705" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.029411764705882353" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.20588235294117646" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.058823529411764705" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.058823529411764705" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.2647058823529412" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.08823529411764706" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.17647058823529413" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.029411764705882353" reward="-0.004208149582108231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.007751937984496124" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.015503875968992248" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.015503875968992248" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12403100775193798" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.007751937984496124" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.007751937984496124" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.007751937984496124" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.15503875968992248" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.015503875968992248" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.023255813953488372" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.43410852713178294" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.08527131782945736" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.06976744186046512" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.007751937984496124" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="-0.004779581389143229"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.6333333333333333" reward="-0.021268553107594058"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.3" reward="-0.021268553107594058"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.03333333333333333" reward="-0.021268553107594058"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03333333333333333" reward="-0.021268553107594058"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.08695652173913043" reward="-0.0013453063635013177"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.08695652173913043" reward="-0.0013453063635013177"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.8260869565217391" reward="-0.0013453063635013177"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5483870967741935" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.04838709677419355" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.03225806451612903" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.16129032258064516" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.016129032258064516" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.1774193548387097" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.016129032258064516" reward="-0.0017825321010356318"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0196078431372549" reward="0.0017877333633901944"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.19607843137254902" reward="0.0017877333633901944"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.5490196078431373" reward="0.0017877333633901944"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.21568627450980393" reward="0.0017877333633901944"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0196078431372549" reward="0.0017877333633901944"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.19672131147540983" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.4262295081967213" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.29508196721311475" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.01639344262295082" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.01639344262295082" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.01639344262295082" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.03278688524590164" reward="0.003024068505552019"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.36363636363636365" reward="0.007593088604377685"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.045454545454545456" reward="0.007593088604377685"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.2727272727272727" reward="0.007593088604377685"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.2727272727272727" reward="0.007593088604377685"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="0.007593088604377685"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.011111111111111112" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.08888888888888889" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.016666666666666666" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.06666666666666667" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7527777777777778" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.002777777777777778" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.044444444444444446" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.011111111111111112" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.005555555555555556" reward="0.0032961985414367975"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.02564102564102564" reward="-0.0020045754748855846"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.10256410256410256" reward="-0.0020045754748855846"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.8205128205128205" reward="-0.0020045754748855846"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.05128205128205128" reward="-0.0020045754748855846"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.022900763358778626" reward="-0.00542640572032589"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.07633587786259542" reward="-0.00542640572032589"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0916030534351145" reward="-0.00542640572032589"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7862595419847328" reward="-0.00542640572032589"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.015267175572519083" reward="-0.00542640572032589"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.007633587786259542" reward="-0.00542640572032589"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.022727272727272728" reward="-0.005042293789389407"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.11363636363636363" reward="-0.005042293789389407"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.09090909090909091" reward="-0.005042293789389407"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.75" reward="-0.005042293789389407"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.022727272727272728" reward="-0.005042293789389407"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.007142857142857143" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.014285714285714285" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Opponent/Defence/Far/Behind" probability="0.007142857142857143" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.014285714285714285" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.014285714285714285" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.014285714285714285" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.9214285714285714" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.007142857142857143" reward="-0.0019897467340793287"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.09090909090909091" reward="-0.006146535901113037"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.9090909090909091" reward="-0.006146535901113037"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.0625" reward="-0.0021275239074861436"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.125" reward="-0.0021275239074861436"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.1875" reward="-0.0021275239074861436"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.625" reward="-0.0021275239074861436"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.07692307692307693" reward="-0.00868900610267606"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.8461538461538461" reward="-0.00868900610267606"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.07692307692307693" reward="-0.00868900610267606"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4727272727272727" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.09090909090909091" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.14545454545454545" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.01818181818181818" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.01818181818181818" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.12727272727272726" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.07272727272727272" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03636363636363636" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.01818181818181818" reward="0.006273554531424449"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.08695652173913043" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.13043478260869565" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.043478260869565216" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.08695652173913043" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.21739130434782608" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.17391304347826086" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.043478260869565216" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08695652173913043" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.13043478260869565" reward="-0.005903137409989178"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.08064516129032258" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.03225806451612903" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06451612903225806" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.03225806451612903" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.03225806451612903" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3548387096774194" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.016129032258064516" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.03225806451612903" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.25806451612903225" reward="0.008545416052131447"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.09433962264150944" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Side" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.09433962264150944" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Behind" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.07547169811320754" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.05660377358490566" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.018867924528301886" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.33962264150943394" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.03773584905660377" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.16981132075471697" reward="0.010710073270355471"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.047619047619047616" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.09523809523809523" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/At/Behind" probability="0.047619047619047616" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.09523809523809523" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.047619047619047616" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.38095238095238093" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.09523809523809523" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.047619047619047616" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.047619047619047616" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.09523809523809523" reward="-0.0012951604230060513"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.010638297872340425" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.14893617021276595" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.010638297872340425" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.010638297872340425" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.010638297872340425" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.010638297872340425" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.02127659574468085" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.010638297872340425" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05319148936170213" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02127659574468085" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.46808510638297873" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.031914893617021274" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.19148936170212766" reward="-0.0036382089325515867"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.011363636363636364" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.022727272727272728" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.011363636363636364" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.022727272727272728" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.022727272727272728" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.03409090909090909" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.011363636363636364" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.011363636363636364" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.14772727272727273" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.011363636363636364" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.4772727272727273" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.125" reward="0.001959674347365255"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.01675977653631285" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.00558659217877095" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.11173184357541899" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.01675977653631285" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.0111731843575419" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.00558659217877095" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.00558659217877095" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.00558659217877095" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.01675977653631285" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.10614525139664804" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.01675977653631285" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5027932960893855" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1787709497206704" reward="-0.0008397847516777416"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Me/Attack/At/Ahead" probability="0.007352941176470588" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.007352941176470588" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.125" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.014705882352941176" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.007352941176470588" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.014705882352941176" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Behind" probability="0.007352941176470588" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.08088235294117647" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5808823529411765" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.1323529411764706" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.007352941176470588" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.014705882352941176" reward="0.0044109277659982885"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.058823529411764705" reward="0.012620210422235604"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="0.012620210422235604"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.058823529411764705" reward="0.012620210422235604"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.058823529411764705" reward="0.012620210422235604"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.6470588235294118" reward="0.012620210422235604"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.11764705882352941" reward="0.012620210422235604"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.001194679588856558"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.001194679588856558"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.1" reward="-0.001194679588856558"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="-0.001194679588856558"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.7" reward="-0.001194679588856558"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.03333333333333333" reward="-0.001194679588856558"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.019230769230769232" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.009615384615384616" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.09615384615384616" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.009615384615384616" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.009615384615384616" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0673076923076923" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.009615384615384616" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.7211538461538461" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.009615384615384616" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.028846153846153848" reward="-0.010665376794163546"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.019230769230769232" reward="-0.010665376794163546"/>
</coulomb-mdp>
