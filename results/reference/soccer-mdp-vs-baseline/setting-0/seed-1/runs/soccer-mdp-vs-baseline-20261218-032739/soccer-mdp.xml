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
  <state name="Teammate/Defence/At/Side" terminal="true"/>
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
  <state name="Loose/Attack/Far/Ahead" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.7541899441340782" reward="-0.0006686111796618137"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.0223463687150838" reward="-0.0006686111796618137"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.055865921787709494" reward="-0.0006686111796618137"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.0335195530726257" reward="-0.0006686111796618137"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.1340782122905028" reward="-0.0006686111796618137"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.7407407407407407" reward="-7.555403322826148e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.07407407407407407" reward="-7.555403322826148e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.037037037037037035" reward="-7.555403322826148e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Side" probability="0.037037037037037035" reward="-7.555403322826148e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.1111111111111111" reward="-7.555403322826148e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.5" reward="-0.009416231536158028"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.16666666666666666" reward="-0.009416231536158028"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.16666666666666666" reward="-0.009416231536158028"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.08333333333333333" reward="-0.009416231536158028"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.08333333333333333" reward="-0.009416231536158028"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.7446808510638298" reward="0.004912148754463816"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.05319148936170213" reward="0.004912148754463816"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.02127659574468085" reward="0.004912148754463816"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.0851063829787234" reward="0.004912148754463816"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Side" probability="0.010638297872340425" reward="0.004912148754463816"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.06382978723404255" reward="0.004912148754463816"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Side" probability="0.02127659574468085" reward="0.004912148754463816"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7054545454545454" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.0036363636363636364" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.02181818181818182" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.0036363636363636364" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.06545454545454546" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.0036363636363636364" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.1890909090909091" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.0036363636363636364" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.0036363636363636364" reward="-0.002509690393410511"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.833810888252149" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.0057306590257879654" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.008595988538681949" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0057306590257879654" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.025787965616045846" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0028653295128939827" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.11461318051575932" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.0028653295128939827" reward="-0.0008741702536926256"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7857142857142857" reward="-0.0036963312461739044"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.023809523809523808" reward="-0.0036963312461739044"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.023809523809523808" reward="-0.0036963312461739044"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.07142857142857142" reward="-0.0036963312461739044"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.09523809523809523" reward="-0.0036963312461739044"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.8" reward="-0.001796164016279628"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.02857142857142857" reward="-0.001796164016279628"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.17142857142857143" reward="-0.001796164016279628"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.01078167115902965" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.005390835579514825" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7628032345013477" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.04043126684636118" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.0215633423180593" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.0026954177897574125" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.15633423180592992" reward="-0.0005497738812029991"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.8055555555555556" reward="-4.806865439999734e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.19444444444444445" reward="-4.806865439999734e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.03225806451612903" reward="-0.0030677748112393276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.04838709677419355" reward="-0.0030677748112393276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7903225806451613" reward="-0.0030677748112393276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.03225806451612903" reward="-0.0030677748112393276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.06451612903225806" reward="-0.0030677748112393276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.03225806451612903" reward="-0.0030677748112393276"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.025" reward="9.713809406398027e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.725" reward="9.713809406398027e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="9.713809406398027e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.15" reward="9.713809406398027e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.025" reward="9.713809406398027e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Side" probability="0.025" reward="9.713809406398027e-06"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.29411764705882354" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.14705882352941177" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.08823529411764706" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.14705882352941177" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.029411764705882353" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.029411764705882353" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.029411764705882353" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.14705882352941177" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.029411764705882353" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.058823529411764705" reward="-0.000777729768794321"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.021739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2391304347826087" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.10869565217391304" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2391304347826087" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.021739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.021739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06521739130434782" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.021739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.21739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.021739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.021739130434782608" reward="0.0005100848347366687"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.23809523809523808" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.14285714285714285" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.14285714285714285" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.09523809523809523" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.047619047619047616" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.09523809523809523" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.14285714285714285" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Behind" probability="0.047619047619047616" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.047619047619047616" reward="2.361714954941557e-05"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.03937007874015748" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6299212598425197" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.06299212598425197" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.007874015748031496" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08661417322834646" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.16535433070866143" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.007874015748031496" reward="0.0005080968990183326"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.08" reward="-0.00019025107370077905"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.08" reward="-0.00019025107370077905"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.72" reward="-0.00019025107370077905"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.04" reward="-0.00019025107370077905"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.08" reward="-0.00019025107370077905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.15" reward="-0.0008449261332416529"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.2" reward="-0.0008449261332416529"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.25" reward="-0.0008449261332416529"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.3" reward="-0.0008449261332416529"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="-0.0008449261332416529"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05" reward="-0.0008449261332416529"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07692307692307693" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.07692307692307693" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.5384615384615384" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.07692307692307693" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.07692307692307693" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.07692307692307693" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.07692307692307693" reward="-0.002717330215138476"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.030303030303030304" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.06060606060606061" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.06060606060606061" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5757575757575758" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.15151515151515152" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.06060606060606061" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.030303030303030304" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.030303030303030304" reward="-0.0008045848185403087"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.012903225806451613" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.012903225806451613" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4129032258064516" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.07741935483870968" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3161290322580645" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.012903225806451613" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.04516129032258064" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.012903225806451613" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06451612903225806" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.0064516129032258064" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Side" probability="0.0064516129032258064" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.01935483870967742" reward="-0.00034589365494068985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.02564102564102564" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.02564102564102564" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.48717948717948717" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.02564102564102564" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.3076923076923077" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.02564102564102564" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.02564102564102564" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05128205128205128" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.02564102564102564" reward="-0.002975507707507129"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.017241379310344827" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.017241379310344827" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Behind" probability="0.017241379310344827" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3103448275862069" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.13793103448275862" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.25862068965517243" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.06896551724137931" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05172413793103448" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.017241379310344827" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06896551724137931" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Opponent/Defence/Near/Side" probability="0.017241379310344827" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.017241379310344827" reward="0.000794895009700499"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.04081632653061224" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.02040816326530612" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.7755102040816326" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.02040816326530612" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.02040816326530612" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.10204081632653061" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.02040816326530612" reward="-0.0013654184516817963"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.10526315789473684" reward="-0.0007374408344387035"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.8157894736842105" reward="-0.0007374408344387035"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.02631578947368421" reward="-0.0007374408344387035"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.02631578947368421" reward="-0.0007374408344387035"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.02631578947368421" reward="-0.0007374408344387035"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.003436426116838488" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02577319587628866" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.010309278350515464" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7869415807560137" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.00859106529209622" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.048109965635738834" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06357388316151202" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.006872852233676976" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03264604810996564" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.001718213058419244" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.005154639175257732" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.005154639175257732" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.001718213058419244" reward="-0.0001742590479208042"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.018604651162790697" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.002325581395348837" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8488372093023255" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.0069767441860465115" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Behind" probability="0.002325581395348837" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.037209302325581395" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.002325581395348837" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05813953488372093" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.020930232558139535" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.002325581395348837" reward="8.802554971346523e-05"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.041666666666666664" reward="0.003078470352789814"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.041666666666666664" reward="0.003078470352789814"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.625" reward="0.003078470352789814"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.08333333333333333" reward="0.003078470352789814"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.041666666666666664" reward="0.003078470352789814"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.16666666666666666" reward="0.003078470352789814"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.13043478260869565" reward="0.0006016293085638589"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6956521739130435" reward="0.0006016293085638589"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.010869565217391304" reward="0.0006016293085638589"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.14130434782608695" reward="0.0006016293085638589"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.021739130434782608" reward="0.0006016293085638589"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.034482758620689655" reward="-2.9656671650962473e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.6896551724137931" reward="-2.9656671650962473e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.1724137931034483" reward="-2.9656671650962473e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.10344827586206896" reward="-2.9656671650962473e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.038461538461538464" reward="0.001318525779979057"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.8525641025641025" reward="0.001318525779979057"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.01282051282051282" reward="0.001318525779979057"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0641025641025641" reward="0.001318525779979057"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03205128205128205" reward="0.001318525779979057"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.051118210862619806" reward="0.0009053739240227739"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.744408945686901" reward="0.0009053739240227739"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.012779552715654952" reward="0.0009053739240227739"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.003194888178913738" reward="0.0009053739240227739"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.16293929712460065" reward="0.0009053739240227739"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.025559105431309903" reward="0.0009053739240227739"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.2" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.02857142857142857" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.14285714285714285" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.11428571428571428" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3142857142857143" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.05714285714285714" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.02857142857142857" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.05714285714285714" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.02857142857142857" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.02857142857142857" reward="-0.0005382479504605983"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.3" reward="-0.001983956640781847"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.5" reward="-0.001983956640781847"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.1" reward="-0.001983956640781847"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="-0.001983956640781847"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.014492753623188406" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.028985507246376812" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.033816425120772944" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.01932367149758454" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.42995169082125606" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06280193236714976" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2995169082125604" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Side" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.05314009661835749" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01932367149758454" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.004830917874396135" reward="-0.00047389525933147345"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.029411764705882353" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.058823529411764705" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.4411764705882353" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.058823529411764705" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.3235294117647059" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.029411764705882353" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.029411764705882353" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.029411764705882353" reward="-0.005103588353808381"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Near/Behind" probability="0.0196078431372549" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0196078431372549" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.0196078431372549" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.21568627450980393" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.1568627450980392" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.4117647058823529" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.058823529411764705" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0196078431372549" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.058823529411764705" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0196078431372549" reward="0.0008167860899040261"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.011363636363636364" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.005681818181818182" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.045454545454545456" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.03977272727272727" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.125" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.005681818181818182" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6420454545454546" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.022727272727272728" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.011363636363636364" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.011363636363636364" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.06818181818181818" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.011363636363636364" reward="8.31391593454291e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.007722007722007722" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.007722007722007722" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.03088803088803089" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.16216216216216217" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.003861003861003861" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.11583011583011583" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.003861003861003861" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.5212355212355212" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.015444015444015444" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.019305019305019305" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.015444015444015444" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.05405405405405406" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.03861003861003861" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.003861003861003861" reward="0.0010314916525751968"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.004524886877828055" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01809954751131222" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.01809954751131222" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.004524886877828055" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8099547511312217" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.004524886877828055" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.04072398190045249" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.004524886877828055" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.09049773755656108" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.004524886877828055" reward="0.000574494627626409"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.05263157894736842" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.013157894736842105" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.75" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.02631578947368421" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.013157894736842105" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.13157894736842105" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.013157894736842105" reward="-0.0017165675713896392"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.03225806451612903" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/At/Behind" probability="0.03225806451612903" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06451612903225806" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.6774193548387096" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.12903225806451613" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.03225806451612903" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.03225806451612903" reward="0.00024937881589893356"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.9" reward="-0.0007502477003224753"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.1" reward="-0.0007502477003224753"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.005494505494505495" reward="0.00048254463637265797"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.054945054945054944" reward="0.00048254463637265797"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8461538461538461" reward="0.00048254463637265797"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.005494505494505495" reward="0.00048254463637265797"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.06043956043956044" reward="0.00048254463637265797"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.016483516483516484" reward="0.00048254463637265797"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.01098901098901099" reward="0.00048254463637265797"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.2" reward="-0.019153134201391378"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.06666666666666667" reward="-0.019153134201391378"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.2" reward="-0.019153134201391378"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.26666666666666666" reward="-0.019153134201391378"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.2" reward="-0.019153134201391378"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.06666666666666667" reward="-0.019153134201391378"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.04" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.04" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.04" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.12" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.28" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.04" reward="0.004218720183982499"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.04" reward="0.004218720183982499"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.23076923076923078" reward="-4.451153524038662e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.3076923076923077" reward="-4.451153524038662e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Side" probability="0.07692307692307693" reward="-4.451153524038662e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.15384615384615385" reward="-4.451153524038662e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.07692307692307693" reward="-4.451153524038662e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.15384615384615385" reward="-4.451153524038662e-05"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.0625" reward="-0.005404755566765741"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.125" reward="-0.005404755566765741"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.4375" reward="-0.005404755566765741"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.375" reward="-0.005404755566765741"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3333333333333333" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.06060606060606061" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.030303030303030304" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.045454545454545456" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.30303030303030304" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.07575757575757576" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.030303030303030304" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.015151515151515152" reward="0.004666384607890615"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.1" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Side" probability="0.05" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.05" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.1" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.2" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.15" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.15" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.05" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.05" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.05" reward="0.0013550455986668754"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.038461538461538464" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.08653846153846154" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.09615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0673076923076923" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.3269230769230769" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04807692307692308" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.028846153846153848" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.125" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.019230769230769232" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.009615384615384616" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.019230769230769232" reward="0.0009795395409157933"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.13333333333333333" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.13333333333333333" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.13333333333333333" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Behind" probability="0.2" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.13333333333333333" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.2" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.06666666666666667" reward="-0.002864573592287062"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.15384615384615385" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.07692307692307693" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.07692307692307693" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.15384615384615385" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3076923076923077" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.07692307692307693" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.15384615384615385" reward="-0.010974947417813057"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.15384615384615385" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.15384615384615385" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.07692307692307693" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.3076923076923077" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.15384615384615385" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.07692307692307693" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.07692307692307693" reward="-0.0033109233058204847"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.09278350515463918" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.010309278350515464" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.020618556701030927" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.010309278350515464" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.20618556701030927" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.010309278350515464" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.030927835051546393" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.4948453608247423" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.020618556701030927" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.030927835051546393" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.030927835051546393" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.020618556701030927" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.020618556701030927" reward="-0.004426186105458542"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.14814814814814814" reward="-0.0061922916867632296"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.037037037037037035" reward="-0.0061922916867632296"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.07407407407407407" reward="-0.0061922916867632296"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.6296296296296297" reward="-0.0061922916867632296"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.037037037037037035" reward="-0.0061922916867632296"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.07407407407407407" reward="-0.0061922916867632296"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Me/Attack/At/Ahead" probability="0.022222222222222223" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Side" probability="0.011111111111111112" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.12222222222222222" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.011111111111111112" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.5777777777777777" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.044444444444444446" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Behind" probability="0.011111111111111112" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.07777777777777778" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Side" probability="0.011111111111111112" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.022222222222222223" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.011111111111111112" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.011111111111111112" reward="-0.0059853855063612205"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.029411764705882353" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.14705882352941177" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.058823529411764705" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Near/Behind" probability="0.029411764705882353" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.3235294117647059" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.3235294117647059" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.029411764705882353" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.029411764705882353" reward="-0.009673776649825064"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.029411764705882353" reward="-0.009673776649825064"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5555555555555556" reward="-0.00022443101455327358"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.037037037037037035" reward="-0.00022443101455327358"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05555555555555555" reward="-0.00022443101455327358"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.14814814814814814" reward="-0.00022443101455327358"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.07407407407407407" reward="-0.00022443101455327358"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.12962962962962962" reward="-0.00022443101455327358"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.2" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.011764705882352941" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.023529411764705882" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.3176470588235294" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.35294117647058826" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.03529411764705882" reward="0.006603959810920494"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.008130081300813009" reward="0.0006022622338250293"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.15447154471544716" reward="0.0006022622338250293"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.04878048780487805" reward="0.0006022622338250293"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7479674796747967" reward="0.0006022622338250293"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.008130081300813009" reward="0.0006022622338250293"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.032520325203252036" reward="0.0006022622338250293"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.12280701754385964" reward="-0.0003701816156843451"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.05263157894736842" reward="-0.0003701816156843451"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.7368421052631579" reward="-0.0003701816156843451"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.07017543859649122" reward="-0.0003701816156843451"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.017543859649122806" reward="-0.0003701816156843451"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0026666666666666666" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.088" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.08266666666666667" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.768" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.0026666666666666666" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.04533333333333334" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.005333333333333333" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.005333333333333333" reward="0.006684794854424524"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02127659574468085" reward="-0.004745480305336329"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.02127659574468085" reward="-0.004745480305336329"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.10638297872340426" reward="-0.004745480305336329"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.7872340425531915" reward="-0.004745480305336329"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.02127659574468085" reward="-0.004745480305336329"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.0425531914893617" reward="-0.004745480305336329"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02857142857142857" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.02857142857142857" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.11428571428571428" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6571428571428571" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.08571428571428572" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.02857142857142857" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.05714285714285714" reward="0.01712141802173772"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.003937007874015748" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.007874015748031496" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.04330708661417323" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.007874015748031496" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.047244094488188976" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.03937007874015748" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.84251968503937" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.003937007874015748" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.003937007874015748" reward="-0.006013830031447981"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.1111111111111111" reward="-0.0037923298459813398"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.8888888888888888" reward="-0.0037923298459813398"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.014705882352941176" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.007352941176470588" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.007352941176470588" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.007352941176470588" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.03676470588235294" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.8823529411764706" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.007352941176470588" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.007352941176470588" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.022058823529411766" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="MatchEnd" probability="0.007352941176470588" reward="-0.004128853513576461"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="1" reward="-0.002417432431823937"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.3559322033898305" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.01694915254237288" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.03389830508474576" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.06779661016949153" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.1694915254237288" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.05084745762711865" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.22033898305084745" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.03389830508474576" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05084745762711865" reward="0.001644939784704421"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.08333333333333333" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.08333333333333333" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.08333333333333333" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.08333333333333333" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.16666666666666666" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.16666666666666666" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08333333333333333" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.16666666666666666" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.08333333333333333" reward="0.003605070372267496"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.05" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.12857142857142856" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.014285714285714285" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.02142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.02142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.07142857142857142" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.04285714285714286" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.06428571428571428" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.014285714285714285" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.32142857142857145" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.05" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.007142857142857143" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.11428571428571428" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.014285714285714285" reward="0.006154000460017062"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.07692307692307693" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.07692307692307693" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07692307692307693" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3076923076923077" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.23076923076923078" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.07692307692307693" reward="0.0025900654469829002"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.06976744186046512" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.023255813953488372" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.023255813953488372" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.023255813953488372" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.13953488372093023" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.023255813953488372" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.46511627906976744" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.23255813953488372" reward="-0.003007964050045788"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.00909090909090909" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.004545454545454545" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.05909090909090909" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.00909090909090909" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.00909090909090909" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.004545454545454545" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.004545454545454545" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.03636363636363636" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.013636363636363636" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.004545454545454545" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.14545454545454545" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.022727272727272728" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.4954545454545455" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.013636363636363636" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.16818181818181818" reward="0.0032561198122353064"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.011494252873563218" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09195402298850575" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.011494252873563218" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.011494252873563218" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.09195402298850575" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5344827586206896" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.005747126436781609" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.20114942528735633" reward="-0.0010850063734010138"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.08333333333333333" reward="-0.010480233955715236"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.6666666666666666" reward="-0.010480233955715236"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.25" reward="-0.010480233955715236"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.1" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.05" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.05" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.05" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.05" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.25" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.1" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.3" reward="0.01809960087048663"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.0013633846685443467"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5" reward="-0.0013633846685443467"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.4" reward="-0.0013633846685443467"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.006211180124223602" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.006211180124223602" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.049689440993788817" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.08074534161490683" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08074534161490683" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.7329192546583851" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.037267080745341616" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.006211180124223602" reward="-0.005435325387171715"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="-0.006747912995467714"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.058823529411764705" reward="-0.006747912995467714"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.058823529411764705" reward="-0.006747912995467714"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.058823529411764705" reward="-0.006747912995467714"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.7647058823529411" reward="-0.006747912995467714"/>
</coulomb-mdp>
