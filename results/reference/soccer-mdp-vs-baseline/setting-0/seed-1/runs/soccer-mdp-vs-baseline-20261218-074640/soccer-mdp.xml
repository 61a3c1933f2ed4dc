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
  <state name="Teammate/Attack/At/Side"/>
  <state name="Teammate/Attack/At/Behind" terminal="true"/>
  <state name="Teammate/Attack/Near/Ahead"/>
  <state name="Teammate/Attack/Near/Side"/>
  <state name="Teammate/Attack/Near/Behind" terminal="true"/>
  <state name="Teammate/Attack/Mid/Ahead"/>
  <state name="Teammate/Attack/Mid/Side"/>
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
  <state name="Loose/Attack/At/Behind"/>
  <state name="Loose/Attack/Near/Ahead"/>
  <state name="Loose/Attack/Near/Side"/>
  <state name="Loose/Attack/Near/Behind"/>
  <state name="Loose/Attack/Mid/Ahead"/>
  <state name="Loose/Attack/Mid/Side"/>
  <state name="Loose/Attack/Mid/Behind"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.792" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.008" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.072" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.016" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.008" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.088" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.008" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.008" reward="-0.00011328807426605493"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.7401129943502824" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.005649717514124294" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.0423728813559322" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.02824858757062147" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Side" probability="0.005649717514124294" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.14689265536723164" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Side" probability="0.005649717514124294" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="MatchEnd" probability="0.025423728813559324" reward="0.0015238742870467166"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.6388888888888888" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.041666666666666664" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.05555555555555555" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.09722222222222222" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Side" probability="0.013888888888888888" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.027777777777777776" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.013888888888888888" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Behind" probability="0.013888888888888888" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="MatchEnd" probability="0.09722222222222222" reward="7.141555588864134e-05"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.7294117647058823" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.011764705882352941" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.023529411764705882" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Side" probability="0.011764705882352941" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.047058823529411764" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Side" probability="0.023529411764705882" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.058823529411764705" reward="0.0031820181844345345"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.09411764705882353" reward="0.0031820181844345345"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6097560975609756" reward="-0.0025319818772818587"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.04065040650406504" reward="-0.0025319818772818587"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.07317073170731707" reward="-0.0025319818772818587"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.24390243902439024" reward="-0.0025319818772818587"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.032520325203252036" reward="-0.0025319818772818587"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8403361344537815" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.004201680672268907" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.012605042016806723" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.037815126050420166" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.008403361344537815" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.08403361344537816" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.012605042016806723" reward="-0.0009629726229158224"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7197452229299363" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.012738853503184714" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.025477707006369428" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.05732484076433121" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.012738853503184714" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Side" probability="0.006369426751592357" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.16560509554140126" reward="-0.0015871790757782834"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.75" reward="-0.0013792559300987019"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.09375" reward="-0.0013792559300987019"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.125" reward="-0.0013792559300987019"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.03125" reward="-0.0013792559300987019"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.0069605568445475635" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.002320185614849188" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7378190255220418" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.03480278422273782" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.004640371229698376" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.030162412993039442" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.002320185614849188" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.15777262180974477" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Side" probability="0.0069605568445475635" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.016241299303944315" reward="0.00039929934942890404"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.8636363636363636" reward="-0.004483438232660489"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.045454545454545456" reward="-0.004483438232660489"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.045454545454545456" reward="-0.004483438232660489"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.045454545454545456" reward="-0.004483438232660489"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.03409090909090909" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.022727272727272728" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6590909090909091" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.06818181818181818" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.056818181818181816" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.03409090909090909" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.011363636363636364" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.11363636363636363" reward="1.2657419745282172e-06"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.022222222222222223" reward="-0.0022359436689493336"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6666666666666666" reward="-0.0022359436689493336"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.0022359436689493336"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.1111111111111111" reward="-0.0022359436689493336"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.022222222222222223" reward="-0.0022359436689493336"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.1111111111111111" reward="-0.0022359436689493336"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.32727272727272727" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.2" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.14545454545454545" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.18181818181818182" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.10909090909090909" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.01818181818181818" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.01818181818181818" reward="-0.0021925240449907953"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Me/Attack/At/Ahead" probability="0.05" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Side" probability="0.1" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.15" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.1" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Opponent/Attack/At/Side" probability="0.05" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Ahead" probability="0.05" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Side" probability="0.15" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Behind" probability="0.05" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.05" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="MatchEnd" probability="0.05" reward="-0.009647499841967574"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.009708737864077669" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.009708737864077669" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.019417475728155338" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3592233009708738" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.05825242718446602" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.21359223300970873" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.009708737864077669" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02912621359223301" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06796116504854369" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.009708737864077669" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.14563106796116504" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.009708737864077669" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.02912621359223301" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.009708737864077669" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.019417475728155338" reward="0.0015219772354838623"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2857142857142857" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.03571428571428571" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.10714285714285714" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.10714285714285714" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.03571428571428571" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.32142857142857145" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.03571428571428571" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.03571428571428571" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="MatchEnd" probability="0.03571428571428571" reward="0.007540963407168"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.02304147465437788" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.009216589861751152" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6036866359447005" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.009216589861751152" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.013824884792626729" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.055299539170506916" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.009216589861751152" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1889400921658986" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.009216589861751152" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.018433179723502304" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.009216589861751152" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.05069124423963134" reward="0.0033807727047634527"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.5" reward="0.00818976950147476"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="0.00818976950147476"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="0.00818976950147476"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.1" reward="0.00818976950147476"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.058823529411764705" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.4117647058823529" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.058823529411764705" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.058823529411764705" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.058823529411764705" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.17647058823529413" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.11764705882352941" reward="0.00047369660440683276"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.05" reward="-0.0005617199050728356"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.65" reward="-0.0005617199050728356"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05" reward="-0.0005617199050728356"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.0005617199050728356"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.15" reward="-0.0005617199050728356"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.14285714285714285" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2857142857142857" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.19047619047619047" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.047619047619047616" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Side" probability="0.09523809523809523" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.09523809523809523" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Side" probability="0.047619047619047616" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/Near/Behind" probability="0.047619047619047616" reward="-0.005266209566433012"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.1" reward="0.00028208852752755967"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.1" reward="0.00028208852752755967"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.6" reward="0.00028208852752755967"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.1" reward="0.00028208852752755967"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.1" reward="0.00028208852752755967"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.006578947368421052" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.019736842105263157" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.006578947368421052" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.40131578947368424" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.039473684210526314" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3223684210526316" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.006578947368421052" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02631578947368421" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06578947368421052" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.006578947368421052" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.019736842105263157" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.006578947368421052" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.07236842105263158" reward="-0.000796852420174297"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.02702702702702703" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.32432432432432434" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.05405405405405406" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.35135135135135137" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.05405405405405406" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.02702702702702703" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.08108108108108109" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.02702702702702703" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.05405405405405406" reward="-0.0010560109140120505"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2619047619047619" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.16666666666666666" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3333333333333333" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.07142857142857142" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.023809523809523808" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.07142857142857142" reward="0.0024746158919571417"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.8648648648648649" reward="0.00129910848171452"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.02702702702702703" reward="0.00129910848171452"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.10810810810810811" reward="0.00129910848171452"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.1282051282051282" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6538461538461539" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.038461538461538464" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.02564102564102564" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.02564102564102564" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.01282051282051282" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.11538461538461539" reward="8.454221141534625e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.014534883720930232" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0029069767441860465" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.752906976744186" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.00436046511627907" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.08575581395348837" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.020348837209302327" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0014534883720930232" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0029069767441860465" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03197674418604651" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.007267441860465116" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.005813953488372093" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.06976744186046512" reward="0.0003042915855574354"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.02608695652173913" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7130434782608696" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.017391304347826087" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.06086956521739131" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06086956521739131" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.043478260869565216" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.013043478260869565" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.06521739130434782" reward="0.00027002259352279517"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03125" reward="-0.0018015024637921236"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.5" reward="-0.0018015024637921236"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.09375" reward="-0.0018015024637921236"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09375" reward="-0.0018015024637921236"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.09375" reward="-0.0018015024637921236"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.1875" reward="-0.0018015024637921236"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06302521008403361" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6386554621848739" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.008403361344537815" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.012605042016806723" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.004201680672268907" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.008403361344537815" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.09663865546218488" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.025210084033613446" reward="0.0011843652622721178"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.08857808857808858" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.002331002331002331" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.668997668997669" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.004662004662004662" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.004662004662004662" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.1048951048951049" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.07459207459207459" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.002331002331002331" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.04895104895104895" reward="0.002079374129867701"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.04390243902439024" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7609756097560976" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.014634146341463415" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.004878048780487805" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0975609756097561" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.04390243902439024" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.03414634146341464" reward="0.00048799949292644535"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.04411764705882353" reward="-0.00014994215051967528"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.7794117647058824" reward="-0.00014994215051967528"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.014705882352941176" reward="-0.00014994215051967528"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.04411764705882353" reward="-0.00014994215051967528"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.07352941176470588" reward="-0.00014994215051967528"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.04411764705882353" reward="-0.00014994215051967528"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.020833333333333332" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.22916666666666666" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.020833333333333332" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.1875" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.08333333333333333" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.22916666666666666" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0625" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.020833333333333332" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.0625" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.020833333333333332" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="MatchEnd" probability="0.0625" reward="-0.0011890620448861682"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.23076923076923078" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07692307692307693" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.15384615384615385" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.15384615384615385" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.07692307692307693" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.07692307692307693" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.15384615384615385" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.07692307692307693" reward="-0.0018714869173647466"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.10526315789473684" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.05263157894736842" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.05263157894736842" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.05263157894736842" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.15789473684210525" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3157894736842105" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.10526315789473684" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.15789473684210525" reward="0.009721553751504332"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.030303030303030304" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.006060606060606061" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.012121212121212121" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.01818181818181818" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01818181818181818" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.006060606060606061" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.01818181818181818" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.006060606060606061" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.012121212121212121" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.32727272727272727" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06666666666666667" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.34545454545454546" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.01818181818181818" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.05454545454545454" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.024242424242424242" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.006060606060606061" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.030303030303030304" reward="0.0003822617606295571"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.02702702702702703" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.02702702702702703" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1891891891891892" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16216216216216217" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.02702702702702703" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2702702702702703" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16216216216216217" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.02702702702702703" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02702702702702703" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="MatchEnd" probability="0.08108108108108109" reward="-0.0029108205666065748"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.004424778761061947" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.022123893805309734" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.030973451327433628" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.030973451327433628" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.09292035398230089" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.004424778761061947" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.588495575221239" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.008849557522123894" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.017699115044247787" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.004424778761061947" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.004424778761061947" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.004424778761061947" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.008849557522123894" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.084070796460177" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.008849557522123894" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.084070796460177" reward="0.00021613652889513504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.011363636363636364" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.10227272727272728" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.011363636363636364" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.06818181818181818" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.011363636363636364" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.5340909090909091" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.011363636363636364" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.011363636363636364" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.13636363636363635" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.011363636363636364" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.09090909090909091" reward="-0.00016887801537562812"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.009615384615384616" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.014423076923076924" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.009615384615384616" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8269230769230769" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.04807692307692308" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.004807692307692308" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.057692307692307696" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.004807692307692308" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.004807692307692308" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.019230769230769232" reward="-0.0013063595751315134"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.0020242914979757085" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.004048582995951417" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.006072874493927126" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.012145748987854251" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.0020242914979757085" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7813765182186235" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.004048582995951417" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.02631578947368421" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.0020242914979757085" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.10728744939271255" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.006072874493927126" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.004048582995951417" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.04251012145748988" reward="0.0004996828577037909"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.08333333333333333" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.027777777777777776" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.027777777777777776" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.5555555555555556" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.08333333333333333" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.027777777777777776" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.027777777777777776" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.05555555555555555" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="MatchEnd" probability="0.1111111111111111" reward="0.0010318591030238113"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.043478260869565216" reward="-0.0002014098285287775"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.08695652173913043" reward="-0.0002014098285287775"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.6521739130434783" reward="-0.0002014098285287775"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.043478260869565216" reward="-0.0002014098285287775"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.17391304347826086" reward="-0.0002014098285287775"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.014285714285714285" reward="0.0007774596803540626"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.047619047619047616" reward="0.0007774596803540626"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.7714285714285715" reward="0.0007774596803540626"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.004761904761904762" reward="0.0007774596803540626"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.07142857142857142" reward="0.0007774596803540626"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.023809523809523808" reward="0.0007774596803540626"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.06666666666666667" reward="0.0007774596803540626"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.35294117647058826" reward="-0.012050531277739265"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.23529411764705882" reward="-0.012050531277739265"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.23529411764705882" reward="-0.012050531277739265"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.11764705882352941" reward="-0.012050531277739265"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.058823529411764705" reward="-0.012050531277739265"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.375" reward="-0.0001650078989602361"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.0625" reward="-0.0001650078989602361"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.0625" reward="-0.0001650078989602361"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.375" reward="-0.0001650078989602361"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.125" reward="-0.0001650078989602361"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.1875" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.0625" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.25" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.3125" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.0625" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0625" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.0625" reward="5.889611186824526e-05"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.23076923076923078" reward="-0.002647222661760346"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.3076923076923077" reward="-0.002647222661760346"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.46153846153846156" reward="-0.002647222661760346"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3798449612403101" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.007751937984496124" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.031007751937984496" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.007751937984496124" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.031007751937984496" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.007751937984496124" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.31007751937984496" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.015503875968992248" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.007751937984496124" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.10852713178294573" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.007751937984496124" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.023255813953488372" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.015503875968992248" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.046511627906976744" reward="0.0029546461216745216"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.08571428571428572" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Side" probability="0.05714285714285714" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.02857142857142857" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.14285714285714285" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.05714285714285714" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.17142857142857143" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.08571428571428572" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.05714285714285714" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.05714285714285714" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05714285714285714" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.05714285714285714" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.02857142857142857" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.02857142857142857" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="MatchEnd" probability="0.08571428571428572" reward="-0.0007503934620149719"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.2" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.1" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.2" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.1" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.1" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.1" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.1" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="MatchEnd" probability="0.1" reward="0.018699427808994716"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.07650273224043716" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03278688524590164" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.09836065573770492" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.00546448087431694" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.00546448087431694" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.00546448087431694" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.06557377049180328" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.04371584699453552" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.01092896174863388" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.34972677595628415" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.00546448087431694" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.0273224043715847" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08743169398907104" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.0273224043715847" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.00546448087431694" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.00546448087431694" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.01639344262295082" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.01092896174863388" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.12021857923497267" reward="0.002183924938488387"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.16666666666666666" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.08333333333333333" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.25" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.08333333333333333" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.25" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.08333333333333333" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.08333333333333333" reward="-0.019140716400880046"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.02" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.06" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.02" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.16" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.14" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.18" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.02" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.02" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.02" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="MatchEnd" probability="0.2" reward="-0.00789035522767226"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.07692307692307693" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.038461538461538464" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.23076923076923078" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.11538461538461539" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.038461538461538464" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3076923076923077" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.038461538461538464" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="MatchEnd" probability="0.15384615384615385" reward="0.028136114879347498"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.01079136690647482" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.14028776978417265" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.01079136690647482" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Side" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.01079136690647482" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09352517985611511" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.014388489208633094" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.014388489208633094" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.4136690647482014" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.050359712230215826" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.02158273381294964" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0035971223021582736" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.01079136690647482" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.007194244604316547" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.17625899280575538" reward="-0.0017235558223150484"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.045454545454545456" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.22727272727272727" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.045454545454545456" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.3181818181818182" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.045454545454545456" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.22727272727272727" reward="-0.003660419031100002"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.07692307692307693" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.07692307692307693" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.07692307692307693" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.23076923076923078" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.15384615384615385" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.07692307692307693" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.3076923076923077" reward="-0.01179217020908231"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.0625" reward="-0.0019100589737105034"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.1875" reward="-0.0019100589737105034"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.0625" reward="-0.0019100589737105034"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.25" reward="-0.0019100589737105034"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.0625" reward="-0.0019100589737105034"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.375" reward="-0.0019100589737105034"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.025974025974025976" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.05194805194805195" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.012987012987012988" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.23376623376623376" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.15584415584415584" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.012987012987012988" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.03896103896103896" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="MatchEnd" probability="0.4675324675324675" reward="0.009387092935342118"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="-0.012847563344723392"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.1" reward="-0.012847563344723392"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.012847563344723392"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.6" reward="-0.012847563344723392"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.08333333333333333" reward="-0.010413401669433104"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.16666666666666666" reward="-0.010413401669433104"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Side" probability="0.16666666666666666" reward="-0.010413401669433104"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Behind" probability="0.08333333333333333" reward="-0.010413401669433104"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Far/Ahead" probability="0.08333333333333333" reward="-0.010413401669433104"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="MatchEnd" probability="0.4166666666666667" reward="-0.010413401669433104"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.047619047619047616" reward="-0.0019379256457643119"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.14285714285714285" reward="-0.0019379256457643119"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.42857142857142855" reward="-0.0019379256457643119"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.38095238095238093" reward="-0.0019379256457643119"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.2926829268292683" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07317073170731707" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.04878048780487805" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.12195121951219512" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.024390243902439025" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.2926829268292683" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.024390243902439025" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.12195121951219512" reward="-0.0030749168022294313"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.1875" reward="-0.00812427327086198"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0625" reward="-0.00812427327086198"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.5625" reward="-0.00812427327086198"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.125" reward="-0.00812427327086198"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.0625" reward="-0.00812427327086198"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.18181818181818182" reward="-0.0009467196567355178"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.09090909090909091" reward="-0.0009467196567355178"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.36363636363636365" reward="-0.0009467196567355178"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.18181818181818182" reward="-0.0009467196567355178"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.0009467196567355178"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.09090909090909091" reward="-0.0009467196567355178"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.18518518518518517" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.018518518518518517" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.009259259259259259" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.018518518518518517" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.35185185185185186" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.25925925925925924" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.009259259259259259" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.14814814814814814" reward="0.007259566147329769"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.023255813953488372" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.023255813953488372" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.11627906976744186" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6046511627906976" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.023255813953488372" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.023255813953488372" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.18604651162790697" reward="-0.00034666290639945676"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0021929824561403508" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.10526315789473684" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.0043859649122807015" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.05701754385964912" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6140350877192983" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.0021929824561403508" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.02412280701754386" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0021929824561403508" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.0021929824561403508" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.18640350877192982" reward="0.0019259914071869694"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.00909090909090909" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.1590909090909091" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.004545454545454545" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.05" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.013636363636363636" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.022727272727272728" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.004545454545454545" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.13636363636363635" reward="0.00434328679764345"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="0.0027418241848861037"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.02" reward="0.0027418241848861037"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.06" reward="0.0027418241848861037"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.62" reward="0.0027418241848861037"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.2" reward="0.0027418241848861037"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.02127659574468085" reward="0.016435805406573363"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.48936170212765956" reward="0.016435805406573363"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.10638297872340426" reward="0.016435805406573363"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.02127659574468085" reward="0.016435805406573363"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0425531914893617" reward="0.016435805406573363"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="MatchEnd" probability="0.3191489361702128" reward="0.016435805406573363"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.029411764705882353" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.16176470588235295" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.014705882352941176" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.029411764705882353" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.058823529411764705" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.6029411764705882" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="MatchEnd" probability="0.10294117647058823" reward="-0.0058546384113846595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03225806451612903" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.5376344086021505" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Behind" probability="0.010752688172043012" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03225806451612903" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.010752688172043012" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.08602150537634409" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.17204301075268819" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.010752688172043012" reward="-0.0034706561310133767"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="MatchEnd" probability="0.10752688172043011" reward="-0.0034706561310133767"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.33695652173913043" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.021739130434782608" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.021739130434782608" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.03260869565217391" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.010869565217391304" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.010869565217391304" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2608695652173913" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03260869565217391" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.10869565217391304" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.010869565217391304" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.15217391304347827" reward="0.005127533484231193"/>
  <transition from="Loose/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.3" reward="-0.008024147702441196"/>
  <transition from="Loose/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.1" reward="-0.008024147702441196"/>
  <transition from="Loose/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.3" reward="-0.008024147702441196"/>
  <transition from="Loose/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.2" reward="-0.008024147702441196"/>
  <transition from="Loose/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="-0.008024147702441196"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.07692307692307693" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Side" probability="0.07692307692307693" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.07692307692307693" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.15384615384615385" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.038461538461538464" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.11538461538461539" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.038461538461538464" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.038461538461538464" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.19230769230769232" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.038461538461538464" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="MatchEnd" probability="0.15384615384615385" reward="-0.0036068852092173012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.032467532467532464" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.025974025974025976" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.1038961038961039" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.012987012987012988" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.045454545454545456" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.05844155844155844" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.06493506493506493" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.01948051948051948" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2792207792207792" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.032467532467532464" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.11688311688311688" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.006493506493506494" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.12987012987012986" reward="0.004314253708266561"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.07692307692307693" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.07692307692307693" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.3076923076923077" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.07692307692307693" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.07692307692307693" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.23076923076923078" reward="-0.0067930087859453415"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.07407407407407407" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2222222222222222" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.18518518518518517" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.07407407407407407" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.037037037037037035" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.1111111111111111" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="MatchEnd" probability="0.07407407407407407" reward="0.006722071937754332"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0625" reward="-0.0011455826076305934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03125" reward="-0.0011455826076305934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.65625" reward="-0.0011455826076305934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.03125" reward="-0.0011455826076305934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.09375" reward="-0.0011455826076305934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.125" reward="-0.0011455826076305934"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.006802721088435374" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Side" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.12698412698412698" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.0045351473922902496" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.006802721088435374" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.0045351473922902496" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.006802721088435374" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.02040816326530612" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.011337868480725623" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.009070294784580499" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.10884353741496598" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.011337868480725623" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.0045351473922902496" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.47392290249433106" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.009070294784580499" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Behind" probability="0.0022675736961451248" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.08843537414965986" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.0045351473922902496" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.08163265306122448" reward="0.002527388357345252"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.014814814814814815" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.17777777777777778" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.014814814814814815" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.014814814814814815" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.022222222222222223" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.45185185185185184" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.15555555555555556" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.007407407407407408" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0962962962962963" reward="0.003690039194952636"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.04" reward="0.0025398113614694263"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.12" reward="0.0025398113614694263"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.44" reward="0.0025398113614694263"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.24" reward="0.0025398113614694263"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.16" reward="0.0025398113614694263"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.05" reward="0.006620975376798755"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.025" reward="0.006620975376798755"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.275" reward="0.006620975376798755"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.15" reward="0.006620975376798755"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.125" reward="0.006620975376798755"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="MatchEnd" probability="0.375" reward="0.006620975376798755"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.1" reward="-0.00908512798510439"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.1" reward="-0.00908512798510439"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.3" reward="-0.00908512798510439"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.00908512798510439"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0040650406504065045" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.052845528455284556" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.052845528455284556" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0040650406504065045" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.012195121951219513" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0040650406504065045" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.06504065040650407" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.5447154471544715" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.0040650406504065045" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0040650406504065045" reward="-0.0018763081938961202"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.25203252032520324" reward="-0.0018763081938961202"/>
</coulomb-mdp>
