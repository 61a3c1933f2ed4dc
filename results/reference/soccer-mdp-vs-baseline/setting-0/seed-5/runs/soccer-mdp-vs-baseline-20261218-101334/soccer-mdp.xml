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
  <state name="Teammate/Attack/Near/Behind"/>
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
  <state name="Opponent/Attack/At/Side"/>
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
  <state name="Loose/Defence/Mid/Side"/>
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
  <action name="Shoot"/>
  <action name="Pass"/>
  <action name="Dribble"/>
  <action name="GotoGoal"/>
  <action name="GotoBall"/>
  <action name="Intercept"/>
  <action name="Support"/>
  <action name="MarkOpponent"/>
  <action name="Restart"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6837837837837838" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Side" probability="0.002702702702702703" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.002702702702702703" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.03783783783783784" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.04054054054054054" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.008108108108108109" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.1783783783783784" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.021621621621621623" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.KickOff.Ours" probability="0.002702702702702703" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.002702702702702703" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.010810810810810811" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.008108108108108109" reward="0.0006006867354339915"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.7450980392156863" reward="-0.003621290532005381"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.0392156862745098" reward="-0.003621290532005381"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Side" probability="0.0196078431372549" reward="-0.003621290532005381"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.0392156862745098" reward="-0.003621290532005381"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.13725490196078433" reward="-0.003621290532005381"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Side" probability="0.0196078431372549" reward="-0.003621290532005381"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.6071428571428571" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.10714285714285714" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.03571428571428571" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.07142857142857142" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.07142857142857142" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.03571428571428571" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.07142857142857142" reward="0.00022619737889070964"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.6756756756756757" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.05405405405405406" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.05405405405405406" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.05405405405405406" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Side" probability="0.02702702702702703" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.05405405405405406" reward="0.0026736248646377888"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Stoppage.GoalKick.Theirs" probability="0.05405405405405406" reward="0.0026736248646377888"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6983240223463687" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.00558659217877095" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.05027932960893855" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.00558659217877095" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.03910614525139665" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.1787709497206704" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.00558659217877095" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.00558659217877095" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.Corner.Theirs" probability="0.00558659217877095" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.00558659217877095" reward="-0.0019427252581018487"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7473684210526316" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.010526315789473684" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.014035087719298246" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0035087719298245615" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.05789473684210526" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0035087719298245615" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.14385964912280702" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.0017543859649122807" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.KickOff.Ours" probability="0.0017543859649122807" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.0017543859649122807" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.0035087719298245615" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.GoalKick.Ours" probability="0.0017543859649122807" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.Corner.Theirs" probability="0.0017543859649122807" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.0017543859649122807" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.005263157894736842" reward="-0.0011850302878330787"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7" reward="-0.005570302177526889"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.025" reward="-0.005570302177526889"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.025" reward="-0.005570302177526889"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.15" reward="-0.005570302177526889"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.05" reward="-0.005570302177526889"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="-0.005570302177526889"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7" reward="-0.0006578274837275468"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.05" reward="-0.0006578274837275468"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.075" reward="-0.0006578274837275468"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.075" reward="-0.0006578274837275468"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.025" reward="-0.0006578274837275468"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.075" reward="-0.0006578274837275468"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.014563106796116505" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7281553398058253" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.043689320388349516" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.009708737864077669" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.043689320388349516" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.009708737864077669" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.0048543689320388345" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.12135922330097088" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.009708737864077669" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.009708737864077669" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.0048543689320388345" reward="0.0012847876914864912"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7435897435897436" reward="-0.0033739872746566322"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.1282051282051282" reward="-0.0033739872746566322"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.05128205128205128" reward="-0.0033739872746566322"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="-0.0033739872746566322"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.044642857142857144" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.03125" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6428571428571429" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.026785714285714284" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.004464285714285714" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.08928571428571429" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.049107142857142856" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.10267857142857142" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.ThrowIn.Theirs" probability="0.004464285714285714" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.004464285714285714" reward="-0.00024042997949502636"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.02127659574468085" reward="-0.001976641580329188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.06382978723404255" reward="-0.001976641580329188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6808510638297872" reward="-0.001976641580329188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.02127659574468085" reward="-0.001976641580329188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.06382978723404255" reward="-0.001976641580329188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.06382978723404255" reward="-0.001976641580329188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.0851063829787234" reward="-0.001976641580329188"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.36363636363636365" reward="0.001238441994605121"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.09090909090909091" reward="0.001238441994605121"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.09090909090909091" reward="0.001238441994605121"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Behind" probability="0.09090909090909091" reward="0.001238441994605121"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="0.001238441994605121"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.2727272727272727" reward="0.001238441994605121"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.2727272727272727" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.13636363636363635" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.18181818181818182" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.09090909090909091" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.09090909090909091" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.18181818181818182" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.045454545454545456" reward="0.005600259273002271"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Me/Attack/At/Ahead" probability="0.07142857142857142" reward="-0.007720086736160758"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Ahead" probability="0.14285714285714285" reward="-0.007720086736160758"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Side" probability="0.21428571428571427" reward="-0.007720086736160758"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2857142857142857" reward="-0.007720086736160758"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.21428571428571427" reward="-0.007720086736160758"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.07142857142857142" reward="-0.007720086736160758"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.015384615384615385" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.03076923076923077" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.03076923076923077" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3230769230769231" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.015384615384615385" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12307692307692308" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.015384615384615385" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.046153846153846156" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.015384615384615385" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.26153846153846155" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.046153846153846156" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.046153846153846156" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.015384615384615385" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.015384615384615385" reward="0.0005449716084238282"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.24242424242424243" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.15151515151515152" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.21212121212121213" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.030303030303030304" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.21212121212121213" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.030303030303030304" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.030303030303030304" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.030303030303030304" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.030303030303030304" reward="-0.006102237698035378"/>
  <transition from="Teammate/Attack/Near/Behind" action="Support" to="Teammate/Attack/Near/Side" probability="0.15384615384615385" reward="0.0007267391896026868"/>
  <transition from="Teammate/Attack/Near/Behind" action="Support" to="Teammate/Attack/Near/Behind" probability="0.38461538461538464" reward="0.0007267391896026868"/>
  <transition from="Teammate/Attack/Near/Behind" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.07692307692307693" reward="0.0007267391896026868"/>
  <transition from="Teammate/Attack/Near/Behind" action="Support" to="Loose/Attack/Near/Behind" probability="0.3076923076923077" reward="0.0007267391896026868"/>
  <transition from="Teammate/Attack/Near/Behind" action="Support" to="Loose/Attack/Far/Behind" probability="0.07692307692307693" reward="0.0007267391896026868"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.16666666666666666" reward="-0.01656993472769485"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.6666666666666666" reward="-0.01656993472769485"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.01656993472769485"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08333333333333333" reward="-0.01656993472769485"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.5454545454545454" reward="-0.010123718194460339"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.010123718194460339"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.09090909090909091" reward="-0.010123718194460339"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.2727272727272727" reward="-0.010123718194460339"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.027149321266968326" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5972850678733032" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.004524886877828055" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.00904977375565611" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.18552036199095023" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.004524886877828055" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.004524886877828055" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.04072398190045249" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.013574660633484163" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02262443438914027" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.013574660633484163" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.013574660633484163" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.004524886877828055" reward="-0.00035607422879172803"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.8" reward="0.004060257050991345"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.1" reward="0.004060257050991345"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="0.004060257050991345"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.02857142857142857" reward="-0.004218851861375197"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.7428571428571429" reward="-0.004218851861375197"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05714285714285714" reward="-0.004218851861375197"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.02857142857142857" reward="-0.004218851861375197"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.11428571428571428" reward="-0.004218851861375197"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02857142857142857" reward="-0.004218851861375197"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.23404255319148937" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.14893617021276595" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.0425531914893617" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2553191489361702" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0851063829787234" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.02127659574468085" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.02127659574468085" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.06382978723404255" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.0425531914893617" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Side" probability="0.0425531914893617" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02127659574468085" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.02127659574468085" reward="0.00018545464076324185"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.25" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.25" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.08333333333333333" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.16666666666666666" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.08333333333333333" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.08333333333333333" reward="-0.0005093190955828712"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.46153846153846156" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="-2.98966078580761e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.02" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.04" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.08" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.56" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.04" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.02" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.06" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.04" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.02" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.04" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.02" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.04" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.02" reward="-0.00208514022848585"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.007168458781362007" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.025089605734767026" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.010752688172043012" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4731182795698925" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.06810035842293907" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.27598566308243727" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.007168458781362007" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.035842293906810034" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02867383512544803" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.010752688172043012" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.010752688172043012" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.007168458781362007" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.007168458781362007" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.007168458781362007" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.0035842293906810036" reward="-0.0009399478251007775"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.5555555555555556" reward="-0.0007983187235453927"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.05555555555555555" reward="-0.0007983187235453927"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2222222222222222" reward="-0.0007983187235453927"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Near/Ahead" probability="0.05555555555555555" reward="-0.0007983187235453927"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.1111111111111111" reward="-0.0007983187235453927"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.030303030303030304" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.21212121212121213" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.21212121212121213" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.24242424242424243" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.15151515151515152" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.030303030303030304" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.030303030303030304" reward="-0.0023508931101980306"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.1437908496732026" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.006535947712418301" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.0032679738562091504" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6241830065359477" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.006535947712418301" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.026143790849673203" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Behind" probability="0.0032679738562091504" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.013071895424836602" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.02287581699346405" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.0032679738562091504" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.006535947712418301" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.006535947712418301" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.058823529411764705" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.049019607843137254" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.00980392156862745" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Ours" probability="0.0032679738562091504" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.DroppedBall" probability="0.0032679738562091504" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.00980392156862745" reward="-0.00025172448857992016"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.012195121951219513" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.012195121951219513" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.14634146341463414" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.012195121951219513" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.5975609756097561" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.024390243902439025" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.036585365853658534" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.012195121951219513" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.012195121951219513" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.06097560975609756" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.06097560975609756" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.012195121951219513" reward="-0.0017803016464260895"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.014423076923076924" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7772435897435898" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.011217948717948718" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.057692307692307696" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.003205128205128205" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.049679487179487176" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0016025641025641025" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.019230769230769232" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.0016025641025641025" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.057692307692307696" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.00641025641025641" reward="-9.491424461631578e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.05405405405405406" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7297297297297297" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.05405405405405406" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.04054054054054054" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.02702702702702703" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.02702702702702703" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.04054054054054054" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Theirs" probability="0.02702702702702703" reward="-0.001674181831651702"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.046153846153846156" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.03076923076923077" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.49230769230769234" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.2923076923076923" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.015384615384615385" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.015384615384615385" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03076923076923077" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.015384615384615385" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.015384615384615385" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.046153846153846156" reward="0.002059669742403994"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06622516556291391" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6423841059602649" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.006622516556291391" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.006622516556291391" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.16556291390728478" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.046357615894039736" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.006622516556291391" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.046357615894039736" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.013245033112582781" reward="0.0006314856882646498"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0661764705882353" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.6691176470588235" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.007352941176470588" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.15441176470588236" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.03676470588235294" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.04411764705882353" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Ours" probability="0.007352941176470588" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.014705882352941176" reward="0.0020140203961449936"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03503184713375796" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7165605095541401" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.025477707006369428" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.12738853503184713" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.05732484076433121" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03184713375796178" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0031847133757961785" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.0031847133757961785" reward="0.001846844194817533"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02830188679245283" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.660377358490566" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.009433962264150943" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.16037735849056603" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.05660377358490566" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.05660377358490566" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.018867924528301886" reward="0.0009589527236314741"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.009433962264150943" reward="0.0009589527236314741"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.1935483870967742" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.1935483870967742" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.16129032258064516" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.16129032258064516" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.12903225806451613" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.03225806451612903" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.06451612903225806" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.03225806451612903" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.03225806451612903" reward="-7.870020472492011e-05"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.07142857142857142" reward="-0.006274299868531119"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.07142857142857142" reward="-0.006274299868531119"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2857142857142857" reward="-0.006274299868531119"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.35714285714285715" reward="-0.006274299868531119"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.07142857142857142" reward="-0.006274299868531119"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.14285714285714285" reward="-0.006274299868531119"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.1" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.4" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.1" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Behind" probability="0.1" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.1" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.1" reward="-0.0006291701088088519"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.5" reward="0.00029275225028956947"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.1" reward="0.00029275225028956947"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="0.00029275225028956947"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.1" reward="0.00029275225028956947"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.1" reward="0.00029275225028956947"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.012295081967213115" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02459016393442623" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.00819672131147541" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01639344262295082" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.02459016393442623" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.01639344262295082" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.38934426229508196" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.04918032786885246" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.28688524590163933" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.012295081967213115" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.00819672131147541" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.06557377049180328" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01639344262295082" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.004098360655737705" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.028688524590163935" reward="0.0008292891011961095"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.02564102564102564" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.02564102564102564" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.02564102564102564" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.02564102564102564" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.38461538461538464" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.15384615384615385" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.23076923076923078" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.02564102564102564" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.02564102564102564" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="0.000783397278734953"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.007952286282306162" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.02385685884691849" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.02982107355864811" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06958250497017893" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.003976143141153081" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0019880715705765406" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.12127236580516898" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.013916500994035786" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.5546719681908548" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.013916500994035786" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.007952286282306162" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.003976143141153081" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.003976143141153081" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09343936381709742" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.007952286282306162" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.02385685884691849" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.009940357852882704" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.0019880715705765406" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.DroppedBall" probability="0.0019880715705765406" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.003976143141153081" reward="-0.00045173699736018907"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.75" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.03571428571428571" reward="-2.1987540738288986e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.020833333333333332" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.010416666666666666" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8125" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.005208333333333333" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.041666666666666664" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.005208333333333333" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.046875" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.046875" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.010416666666666666" reward="0.0011912026812600054"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.01694915254237288" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.01694915254237288" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.00847457627118644" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.00847457627118644" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7711864406779662" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.00847457627118644" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.03389830508474576" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.05084745762711865" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.00847457627118644" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.07627118644067797" reward="-0.0016601832084076726"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03225806451612903" reward="0.0023614326092709485"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.6774193548387096" reward="0.0023614326092709485"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16129032258064516" reward="0.0023614326092709485"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.03225806451612903" reward="0.0023614326092709485"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03225806451612903" reward="0.0023614326092709485"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.06451612903225806" reward="0.0023614326092709485"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.09090909090909091" reward="0.0011945109526916567"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.7272727272727273" reward="0.0011945109526916567"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.09090909090909091" reward="0.0011945109526916567"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.09090909090909091" reward="0.0011945109526916567"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.016129032258064516" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.036290322580645164" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.7016129032258065" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.008064516129032258" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.12903225806451613" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.04032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.008064516129032258" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.016129032258064516" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Ours" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.004032258064516129" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.008064516129032258" reward="0.0016721090928897304"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.7272727272727273" reward="0.0011821405835492364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.18181818181818182" reward="0.0011821405835492364"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.09090909090909091" reward="0.0011821405835492364"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.2727272727272727" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.09090909090909091" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.18181818181818182" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.045454545454545456" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.2727272727272727" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.045454545454545456" reward="-0.004150446694855349"/>
  <transition from="Opponent/Attack/At/Side" action="Intercept" to="Opponent/Attack/At/Side" probability="0.09090909090909091" reward="0.0009096890664996932"/>
  <transition from="Opponent/Attack/At/Side" action="Intercept" to="Loose/Attack/At/Side" probability="0.9090909090909091" reward="0.0009096890664996932"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4482758620689655" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.034482758620689655" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.034482758620689655" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.034482758620689655" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.13793103448275862" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.1724137931034483" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.06896551724137931" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.034482758620689655" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Ours" probability="0.034482758620689655" reward="-0.0006968632755785694"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.21739130434782608" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.08695652173913043" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.08695652173913043" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.17391304347826086" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Side" probability="0.08695652173913043" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.2608695652173913" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.08695652173913043" reward="-0.008795149130642128"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.18181818181818182" reward="-0.003262070887739285"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.18181818181818182" reward="-0.003262070887739285"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6363636363636364" reward="-0.003262070887739285"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.375886524822695" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0070921985815602835" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.0425531914893617" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.014184397163120567" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.04964539007092199" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.0070921985815602835" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.014184397163120567" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.2624113475177305" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.014184397163120567" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.10638297872340426" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04964539007092199" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.0070921985815602835" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.0070921985815602835" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0070921985815602835" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.014184397163120567" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.014184397163120567" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0070921985815602835" reward="-0.0002894849304935707"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.08888888888888889" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.022222222222222223" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.06666666666666667" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.022222222222222223" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.1111111111111111" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.15555555555555556" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.3111111111111111" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.022222222222222223" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.044444444444444446" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.044444444444444446" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.044444444444444446" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.022222222222222223" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.022222222222222223" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.022222222222222223" reward="-0.002875783827748043"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.07692307692307693" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.15384615384615385" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.15384615384615385" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.15384615384615385" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.15384615384615385" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.07692307692307693" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.07692307692307693" reward="-0.001475757002057026"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.04878048780487805" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.004878048780487805" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.014634146341463415" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.07317073170731707" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.004878048780487805" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.014634146341463415" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.004878048780487805" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.00975609756097561" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.004878048780487805" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.05365853658536585" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.024390243902439025" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.44878048780487806" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04390243902439024" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.01951219512195122" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03902439024390244" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.004878048780487805" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.00975609756097561" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.014634146341463415" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.014634146341463415" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.00975609756097561" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.02926829268292683" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.014634146341463415" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.08292682926829269" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.00975609756097561" reward="0.000986584213273003"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Side" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.47619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.09523809523809523" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.047619047619047616" reward="-0.007856638052314208"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.07407407407407407" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.4074074074074074" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.1111111111111111" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.037037037037037035" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.18518518518518517" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.037037037037037035" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.037037037037037035" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.1111111111111111" reward="0.0015600191254492427"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Side" probability="0.08333333333333333" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.08333333333333333" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.4166666666666667" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.16666666666666666" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.08333333333333333" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.08333333333333333" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="0.002328137024296781"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.09090909090909091" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.09090909090909091" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.18181818181818182" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.18181818181818182" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.18181818181818182" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.09090909090909091" reward="-0.009648090648907206"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Me/Attack/At/Ahead" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.03278688524590164" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Opponent/Attack/Near/Side" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.16393442622950818" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.21311475409836064" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Behind" probability="0.08196721311475409" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.08196721311475409" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.16393442622950818" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Behind" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Far/Behind" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.03278688524590164" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.04918032786885246" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03278688524590164" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.01639344262295082" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.03278688524590164" reward="-0.0065616785349994185"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Behind" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.06896551724137931" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.10344827586206896" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.13793103448275862" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.2413793103448276" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.06896551724137931" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.10344827586206896" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.034482758620689655" reward="-0.002047502749306135"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.008928571428571428" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.03571428571428571" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.013392857142857142" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.004464285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.004464285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.10714285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.03571428571428571" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.017857142857142856" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.4732142857142857" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.07589285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.03125" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.008928571428571428" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.004464285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.004464285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.017857142857142856" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.004464285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.004464285714285714" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.017857142857142856" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.008928571428571428" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.03125" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.06696428571428571" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.013392857142857142" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.008928571428571428" reward="-0.003955088921987602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.011764705882352941" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.10588235294117647" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Side" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.10588235294117647" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.041176470588235294" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.4823529411764706" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.047058823529411764" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.023529411764705882" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.011764705882352941" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.052941176470588235" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.047058823529411764" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.01764705882352941" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.0058823529411764705" reward="-0.00031307936294645166"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.056179775280898875" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06741573033707865" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.02247191011235955" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5393258426966292" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.056179775280898875" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.02247191011235955" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0449438202247191" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0898876404494382" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.011235955056179775" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02247191011235955" reward="-0.003534387189600282"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.034482758620689655" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.034482758620689655" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.7586206896551724" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.06896551724137931" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.034482758620689655" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.034482758620689655" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.034482758620689655" reward="-0.005817717939321852"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.024691358024691357" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.024691358024691357" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Side" probability="0.012345679012345678" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.25925925925925924" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.24691358024691357" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Behind" probability="0.024691358024691357" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.037037037037037035" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Behind" probability="0.012345679012345678" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.012345679012345678" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.012345679012345678" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.024691358024691357" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.2839506172839506" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.024691358024691357" reward="-0.013144493631624864"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.09090909090909091" reward="-0.016476566838146127"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.36363636363636365" reward="-0.016476566838146127"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.09090909090909091" reward="-0.016476566838146127"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.45454545454545453" reward="-0.016476566838146127"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.07142857142857142" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.14285714285714285" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Side" probability="0.14285714285714285" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Behind" probability="0.2857142857142857" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Far/Ahead" probability="0.07142857142857142" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.21428571428571427" reward="0.00047569599084944643"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.029411764705882353" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.029411764705882353" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.029411764705882353" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.029411764705882353" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.4411764705882353" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.058823529411764705" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.2647058823529412" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.058823529411764705" reward="-0.0052641100154786616"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.058823529411764705" reward="-0.0052641100154786616"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.7142857142857143" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07142857142857142" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.011904761904761904" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.03571428571428571" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.011904761904761904" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.011904761904761904" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Behind" probability="0.011904761904761904" reward="-0.0010662841919847862"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.12857142857142856" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.04285714285714286" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.02857142857142857" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.38571428571428573" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.32857142857142857" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.014285714285714285" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.014285714285714285" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.014285714285714285" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.014285714285714285" reward="0.011032498556832694"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.2" reward="0.003763186421552518"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="0.003763186421552518"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.1" reward="0.003763186421552518"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.3" reward="0.003763186421552518"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.1" reward="0.003763186421552518"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="0.003763186421552518"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3023255813953488" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.023255813953488372" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.023255813953488372" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.023255813953488372" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.32558139534883723" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.27906976744186046" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="0.01070470446134617"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05263157894736842" reward="0.023933627847676123"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.10526315789473684" reward="0.023933627847676123"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.05263157894736842" reward="0.023933627847676123"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.47368421052631576" reward="0.023933627847676123"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.10526315789473684" reward="0.023933627847676123"/>
  <transition from="Loose/Defence/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.21052631578947367" reward="0.023933627847676123"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.004975124378109453" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.14925373134328357" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Side" probability="0.004975124378109453" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.004975124378109453" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.014925373134328358" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6766169154228856" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.004975124378109453" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.03980099502487562" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.004975124378109453" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.004975124378109453" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.03482587064676617" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.01990049751243781" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.024875621890547265" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.009950248756218905" reward="0.0032367801656362693"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.06349206349206349" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.12698412698412698" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.5396825396825397" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.015873015873015872" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.015873015873015872" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.031746031746031744" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.015873015873015872" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.047619047619047616" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.06349206349206349" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.047619047619047616" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.031746031746031744" reward="-0.001766761380607741"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.009940357852882704" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.08349900596421471" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.005964214711729622" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03578528827037773" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6242544731610338" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.005964214711729622" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03578528827037773" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.013916500994035786" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.015904572564612324" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.06759443339960239" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.04970178926441352" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03777335984095427" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.013916500994035786" reward="0.0042043757265480194"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.010101010101010102" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.1111111111111111" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.020202020202020204" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.010101010101010102" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.5656565656565656" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.04040404040404041" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.010101010101010102" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.12121212121212122" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.050505050505050504" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.06060606060606061" reward="0.0073221037497287166"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.02040816326530612" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.5510204081632653" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.12244897959183673" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.04081632653061224" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.08163265306122448" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.02040816326530612" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.10204081632653061" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.04081632653061224" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.Corner.Ours" probability="0.02040816326530612" reward="0.015774959535319294"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.06060606060606061" reward="-0.007349793023944639"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.010101010101010102" reward="-0.007349793023944639"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.04040404040404041" reward="-0.007349793023944639"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.04040404040404041" reward="-0.007349793023944639"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.8282828282828283" reward="-0.007349793023944639"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.010101010101010102" reward="-0.007349793023944639"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.010101010101010102" reward="-0.007349793023944639"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.38333333333333336" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.03333333333333333" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.03333333333333333" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.18333333333333332" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.016666666666666666" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.11666666666666667" reward="0.004777011055694669"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.03125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.0625" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.03125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.03125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.09375" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.3125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.0625" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.03125" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.09375" reward="0.002067257892566536"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0427807486631016" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.016042780748663103" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.08021390374331551" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.016042780748663103" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.0106951871657754" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.016042780748663103" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.053475935828877004" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.016042780748663103" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.026737967914438502" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0374331550802139" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3850267379679144" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0374331550802139" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.12834224598930483" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.0106951871657754" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.0106951871657754" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.0374331550802139" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.0053475935828877" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.016042780748663103" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0106951871657754" reward="0.007939240244805669"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.047619047619047616" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.09523809523809523" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.09523809523809523" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.047619047619047616" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.047619047619047616" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.047619047619047616" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.38095238095238093" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.047619047619047616" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.14285714285714285" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.047619047619047616" reward="0.009668091940115012"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06451612903225806" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2903225806451613" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.2903225806451613" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.06451612903225806" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.06451612903225806" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03225806451612903" reward="0.006062162087719207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.006666666666666667" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.08666666666666667" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.006666666666666667" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.006666666666666667" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.006666666666666667" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.01" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.07666666666666666" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.01" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.0033333333333333335" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5833333333333334" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.016666666666666666" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.12" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.013333333333333334" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.023333333333333334" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.006666666666666667" reward="0.0022360610643688207"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.010101010101010102" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.09595959595959595" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Near/Side" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.010101010101010102" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.010101010101010102" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.08585858585858586" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.015151515151515152" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.51010101010101" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.010101010101010102" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.10101010101010101" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.020202020202020204" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.025252525252525252" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.050505050505050504" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.005050505050505051" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.010101010101010102" reward="0.003563643877642679"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05982905982905983" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.008547008547008548" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.008547008547008548" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.017094017094017096" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.08547008547008547" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.6239316239316239" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.008547008547008548" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.10256410256410256" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.017094017094017096" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.017094017094017096" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.02564102564102564" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02564102564102564" reward="-0.0007716545073960501"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.09859154929577464" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.014084507042253521" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.07042253521126761" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.647887323943662" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.014084507042253521" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.11267605633802817" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.028169014084507043" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.014084507042253521" reward="0.0019936907730959833"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.04081632653061224" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Near/Side" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Side" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.2653061224489796" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.22448979591836735" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.14285714285714285" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02040816326530612" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.12244897959183673" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.04081632653061224" reward="0.006529151167532979"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.003257328990228013" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0749185667752443" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.006514657980456026" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.05211726384364821" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.003257328990228013" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.003257328990228013" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.009771986970684038" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08469055374592833" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.003257328990228013" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.498371335504886" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.016286644951140065" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.006514657980456026" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.003257328990228013" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.09120521172638436" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.06188925081433225" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03908794788273615" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.04234527687296417" reward="0.0010742016834351718"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.06666666666666667" reward="0.0015823202526866502"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="0.0015823202526866502"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5333333333333333" reward="0.0015823202526866502"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.13333333333333333" reward="0.0015823202526866502"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.2" reward="0.0015823202526866502"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.010416666666666666" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.052083333333333336" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.4270833333333333" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.010416666666666666" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.23958333333333334" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.19791666666666666" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.010416666666666666" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.010416666666666666" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.041666666666666664" reward="0.06326899124260375"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.18055555555555555" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.19444444444444445" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.027777777777777776" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.3472222222222222" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.013888888888888888" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.027777777777777776" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.013888888888888888" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.013888888888888888" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.125" reward="-0.06518374586511887"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.05555555555555555" reward="-0.06518374586511887"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.023076923076923078" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Behind" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.019230769230769232" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Behind" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Behind" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.015384615384615385" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.015384615384615385" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.07692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.08076923076923077" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.011538461538461539" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.08846153846153847" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.011538461538461539" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.06538461538461539" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.09230769230769231" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.05" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.0038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.015384615384615385" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.023076923076923078" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.08846153846153847" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.038461538461538464" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.011538461538461539" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.03076923076923077" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.007692307692307693" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.015384615384615385" reward="0.06475580249416786"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.05" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.004347826086956522" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.008695652173913044" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.015217391304347827" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.05" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.03695652173913044" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.017391304347826087" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.14347826086956522" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.08260869565217391" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.03695652173913044" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Side" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.004347826086956522" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.02608695652173913" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.017391304347826087" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Near/Behind" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.004347826086956522" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.02391304347826087" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.004347826086956522" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.030434782608695653" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.008695652173913044" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.002173913043478261" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.010869565217391304" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.17608695652173914" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.004347826086956522" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.017391304347826087" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.017391304347826087" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.02608695652173913" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08043478260869565" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.01956521739130435" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.015217391304347827" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.008695652173913044" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.02826086956521739" reward="-0.0736043861272074"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.008695652173913044" reward="-0.0736043861272074"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.009868421052631578" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.03289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.009868421052631578" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.013157894736842105" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.40789473684210525" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.046052631578947366" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.009868421052631578" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.009868421052631578" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.05921052631578947" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.006578947368421052" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.029605263157894735" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.02631578947368421" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.013157894736842105" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.019736842105263157" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.006578947368421052" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.006578947368421052" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.029605263157894735" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.06578947368421052" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08223684210526316" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.003289473684210526" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.06578947368421052" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.02631578947368421" reward="0.0363910145217299"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.008333333333333333" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/At/Ahead" probability="0.008333333333333333" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.029166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.03333333333333333" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Behind" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.4125" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0625" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.0125" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Side" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.008333333333333333" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.004166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.029166666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.008333333333333333" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.06666666666666667" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.04583333333333333" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0375" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="-0.047536816381508355"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.09166666666666666" reward="-0.047536816381508355"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.02727272727272727" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.031818181818181815" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.006818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.015909090909090907" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.006818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.006818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.031818181818181815" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.006818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.075" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.031818181818181815" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.00909090909090909" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.006818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.056818181818181816" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Midfield/At/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.013636363636363636" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.04090909090909091" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.08863636363636364" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Far/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.01818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.08863636363636364" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.011363636363636364" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.056818181818181816" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.00909090909090909" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.04772727272727273" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.03409090909090909" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.03409090909090909" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.013636363636363636" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.1431818181818182" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.004545454545454545" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.0022727272727272726" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.01818181818181818" reward="0.057125725244485004"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.01652892561983471" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.014462809917355372" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.030991735537190084" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.02066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.014462809917355372" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.03925619834710744" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.026859504132231406" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.012396694214876033" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.008264462809917356" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.008264462809917356" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Attack/Mid/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.004132231404958678" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.030991735537190084" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.008264462809917356" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.006198347107438017" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.008264462809917356" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.004132231404958678" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.028925619834710745" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.006198347107438017" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.004132231404958678" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.004132231404958678" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.008264462809917356" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.1487603305785124" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.02066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.02066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.014462809917355372" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.006198347107438017" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.024793388429752067" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.01652892561983471" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.04132231404958678" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.049586776859504134" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.13636363636363635" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.002066115702479339" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.12396694214876033" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.008264462809917356" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.004132231404958678" reward="-0.04762703229265833"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.03512396694214876" reward="-0.04762703229265833"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.037037037037037035" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.018518518518518517" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.027777777777777776" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.12037037037037036" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.10185185185185185" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.12962962962962962" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.018518518518518517" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.009259259259259259" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.027777777777777776" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Side" probability="0.009259259259259259" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.018518518518518517" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.18518518518518517" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.2222222222222222" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="MatchEnd" probability="0.07407407407407407" reward="0.03721492937084813"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.022727272727272728" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.007575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.007575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.030303030303030304" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.007575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05303030303030303" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.015151515151515152" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.007575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.007575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.007575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.06060606060606061" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.12121212121212122" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.48484848484848486" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.07575757575757576" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.030303030303030304" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.030303030303030304" reward="-0.03456434164694375"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="MatchEnd" probability="0.030303030303030304" reward="-0.03456434164694375"/>
</coulomb-mdp>
