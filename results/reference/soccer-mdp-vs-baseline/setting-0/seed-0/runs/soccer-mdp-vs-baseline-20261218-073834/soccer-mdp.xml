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
  <state name="Loose/Midfield/Far/Side"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6698564593301436" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.004784688995215311" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.028708133971291867" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.04784688995215311" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.004784688995215311" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.20574162679425836" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.009569377990430622" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.004784688995215311" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.023923444976076555" reward="-0.0011568447252531169"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.7946428571428571" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Side" probability="0.008928571428571428" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.017857142857142856" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.044642857142857144" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Side" probability="0.017857142857142856" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.09821428571428571" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="MatchEnd" probability="0.017857142857142856" reward="-0.0006920722784410992"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.5555555555555556" reward="0.00030755101403483486"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.1111111111111111" reward="0.00030755101403483486"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.2222222222222222" reward="0.00030755101403483486"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.05555555555555555" reward="0.00030755101403483486"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="MatchEnd" probability="0.05555555555555555" reward="0.00030755101403483486"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.6818181818181818" reward="-0.0022044786859463233"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.09090909090909091" reward="-0.0022044786859463233"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.13636363636363635" reward="-0.0022044786859463233"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.09090909090909091" reward="-0.0022044786859463233"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7468354430379747" reward="-0.0015225287392558"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.012658227848101266" reward="-0.0015225287392558"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.006329113924050633" reward="-0.0015225287392558"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.03164556962025317" reward="-0.0015225287392558"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.17721518987341772" reward="-0.0015225287392558"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.02531645569620253" reward="-0.0015225287392558"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.793002915451895" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.0029154518950437317" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.014577259475218658" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0058309037900874635" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.03498542274052478" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0058309037900874635" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.13119533527696792" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.011661807580174927" reward="-0.0007799896957547901"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7222222222222222" reward="-0.0021095272458466225"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.018518518518518517" reward="-0.0021095272458466225"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.1111111111111111" reward="-0.0021095272458466225"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.05555555555555555" reward="-0.0021095272458466225"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.09259259259259259" reward="-0.0021095272458466225"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7637130801687764" reward="-0.001301534451052753"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.029535864978902954" reward="-0.001301534451052753"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.012658227848101266" reward="-0.001301534451052753"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.06329113924050633" reward="-0.001301534451052753"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.02109704641350211" reward="-0.001301534451052753"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.10970464135021098" reward="-0.001301534451052753"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7076923076923077" reward="-0.004343171208921478"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.09230769230769231" reward="-0.004343171208921478"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.06153846153846154" reward="-0.004343171208921478"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.12307692307692308" reward="-0.004343171208921478"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.015384615384615385" reward="-0.004343171208921478"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.003105590062111801" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.004658385093167702" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7903726708074534" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.018633540372670808" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.0015527950310559005" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.018633540372670808" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.003105590062111801" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.13975155279503104" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.0015527950310559005" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.018633540372670808" reward="3.313577497776172e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.03389830508474576" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.00847457627118644" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.711864406779661" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Side" probability="0.00847457627118644" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.05084745762711865" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.05084745762711865" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.025423728813559324" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/Mid/Ahead" probability="0.00847457627118644" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.1016949152542373" reward="0.00030680180942826773"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.04838709677419355" reward="0.00010604577748852748"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.8064516129032258" reward="0.00010604577748852748"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.016129032258064516" reward="0.00010604577748852748"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.04838709677419355" reward="0.00010604577748852748"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.03225806451612903" reward="0.00010604577748852748"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.04838709677419355" reward="0.00010604577748852748"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.2" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.1" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.1" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.2" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.2" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="MatchEnd" probability="0.1" reward="0.0004501724248664252"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.015873015873015872" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3968253968253968" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12698412698412698" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.015873015873015872" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.047619047619047616" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.015873015873015872" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.20634920634920634" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.031746031746031744" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.14285714285714285" reward="-7.51148171456891e-05"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Me/Attack/At/Ahead" probability="0.07142857142857142" reward="0.006679403941674255"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2857142857142857" reward="0.006679403941674255"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.14285714285714285" reward="0.006679403941674255"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.14285714285714285" reward="0.006679403941674255"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.07142857142857142" reward="0.006679403941674255"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.2857142857142857" reward="0.006679403941674255"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.6" reward="-0.0005139249006462157"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.1" reward="-0.0005139249006462157"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.1" reward="-0.0005139249006462157"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="-0.0005139249006462157"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.023529411764705882" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5882352941176471" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.01764705882352941" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.058823529411764705" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0058823529411764705" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.0058823529411764705" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.17058823529411765" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0058823529411764705" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.023529411764705882" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0058823529411764705" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.03529411764705882" reward="0.006747140755502376"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12162162162162163" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.013513513513513514" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.7162162162162162" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.06756756756756757" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.013513513513513514" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.013513513513513514" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.013513513513513514" reward="0.0010294903574738475"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.04054054054054054" reward="0.0010294903574738475"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.20833333333333334" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.125" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.08333333333333333" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3333333333333333" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.08333333333333333" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.041666666666666664" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="MatchEnd" probability="0.041666666666666664" reward="-0.0010374919932675888"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.007301341008223311"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.06666666666666667" reward="-0.007301341008223311"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.6666666666666666" reward="-0.007301341008223311"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.13333333333333333" reward="-0.007301341008223311"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Behind" probability="0.06666666666666667" reward="-0.007301341008223311"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.0975609756097561" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.4878048780487805" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.0975609756097561" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.07317073170731707" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.07317073170731707" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.024390243902439025" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.024390243902439025" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.12195121951219512" reward="0.00025841761577360744"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.04482758620689655" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.006896551724137931" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.45517241379310347" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.07931034482758621" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.296551724137931" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.010344827586206896" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.017241379310344827" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.013793103448275862" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.0034482758620689655" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.006896551724137931" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.006896551724137931" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.05862068965517241" reward="-0.00035149855629437884"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.696969696969697" reward="-7.772053545467702e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.18181818181818182" reward="-7.772053545467702e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="-7.772053545467702e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.06060606060606061" reward="-7.772053545467702e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.030303030303030304" reward="-7.772053545467702e-05"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.010526315789473684" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.021052631578947368" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.21052631578947367" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.24210526315789474" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.021052631578947368" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2631578947368421" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.09473684210526316" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.021052631578947368" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.042105263157894736" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.021052631578947368" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.05263157894736842" reward="-0.000448699624990371"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.08035714285714286" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6964285714285714" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.008928571428571428" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.017857142857142856" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.017857142857142856" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.03571428571428571" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0625" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.026785714285714284" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.05357142857142857" reward="-0.0005166468280496301"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.0029717682020802376" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.13818722139673106" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.01337295690936107" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.0029717682020802376" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6240713224368499" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.01337295690936107" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Behind" probability="0.0014858841010401188" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.031203566121842496" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.022288261515601784" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.04606240713224369" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.0014858841010401188" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.0014858841010401188" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.04457652303120357" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.0029717682020802376" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0014858841010401188" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.05200594353640416" reward="0.0004486225018716389"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.013574660633484163" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7692307692307693" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.03619909502262444" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.027149321266968326" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.00904977375565611" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03167420814479638" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.004524886877828055" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.07692307692307693" reward="-0.0020308960367071563"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.011695906432748537" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8187134502923976" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.005847953216374269" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.005847953216374269" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.005847953216374269" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.04093567251461988" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.05263157894736842" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.05847953216374269" reward="-0.0005193561817598756"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.08108108108108109" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.02702702702702703" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.5135135135135135" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.16216216216216217" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02702702702702703" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08108108108108109" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.10810810810810811" reward="0.003628604842924033"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0731070496083551" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6710182767624021" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0026109660574412533" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.007832898172323759" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.15404699738903394" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.06527415143603134" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.02610966057441253" reward="0.0044682631818688525"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.037037037037037035" reward="-0.0006220586013976507"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.6296296296296297" reward="-0.0006220586013976507"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.18518518518518517" reward="-0.0006220586013976507"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.07407407407407407" reward="-0.0006220586013976507"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.07407407407407407" reward="-0.0006220586013976507"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.032" reward="-0.0021274009948877006"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.688" reward="-0.0021274009948877006"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.008" reward="-0.0021274009948877006"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.136" reward="-0.0021274009948877006"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.064" reward="-0.0021274009948877006"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.072" reward="-0.0021274009948877006"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.17647058823529413" reward="0.0001713653873999596"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.47058823529411764" reward="0.0001713653873999596"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.058823529411764705" reward="0.0001713653873999596"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.17647058823529413" reward="0.0001713653873999596"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.058823529411764705" reward="0.0001713653873999596"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.058823529411764705" reward="0.0001713653873999596"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.16" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.02" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.18" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.12" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.14" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.02" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.26" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.02" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="MatchEnd" probability="0.02" reward="0.0009188089774426575"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.041666666666666664" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.041666666666666664" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.08333333333333333" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.20833333333333334" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.3333333333333333" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.041666666666666664" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.20833333333333334" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.041666666666666664" reward="0.005773171618007243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.00904977375565611" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01809954751131222" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.00904977375565611" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.004524886877828055" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.013574660633484163" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.013574660633484163" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.40271493212669685" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.058823529411764705" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2986425339366516" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.004524886877828055" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.004524886877828055" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.004524886877828055" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.09502262443438914" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.013574660633484163" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01809954751131222" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.03167420814479638" reward="-4.901704868733231e-06"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3333333333333333" reward="-0.0006571162580095451"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.08333333333333333" reward="-0.0006571162580095451"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.5" reward="-0.0006571162580095451"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.027777777777777776" reward="-0.0006571162580095451"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.027777777777777776" reward="-0.0006571162580095451"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="MatchEnd" probability="0.027777777777777776" reward="-0.0006571162580095451"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.056074766355140186" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.009345794392523364" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.056074766355140186" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.7663551401869159" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.009345794392523364" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.056074766355140186" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.04672897196261682" reward="-0.0012838669020021486"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.026785714285714284" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.008928571428571428" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.13392857142857142" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.7232142857142857" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.008928571428571428" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.008928571428571428" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.05357142857142857" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.03571428571428571" reward="-0.0009036092332043334"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.001694915254237288" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01694915254237288" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.013559322033898305" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.001694915254237288" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.809322033898305" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.002542372881355932" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05084745762711865" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.000847457627118644" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.059322033898305086" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.00423728813559322" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.03389830508474576" reward="0.0002976913164725628"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.014778325123152709" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.024630541871921183" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.0049261083743842365" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7635467980295566" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.009852216748768473" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.024630541871921183" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.0049261083743842365" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.009852216748768473" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.11330049261083744" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.029556650246305417" reward="-0.0006802865947427803"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.045454545454545456" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.045454545454545456" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.5454545454545454" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Behind" probability="0.045454545454545456" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.045454545454545456" reward="0.00045651338025368864"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.0196078431372549" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0196078431372549" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.0196078431372549" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.37254901960784315" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.49019607843137253" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0196078431372549" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.0392156862745098" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.0196078431372549" reward="-0.0002490652588720817"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.004405286343612335" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.00881057268722467" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07929515418502203" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.6916299559471366" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.004405286343612335" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.004405286343612335" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1145374449339207" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.030837004405286344" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.06167400881057269" reward="0.001062163604771043"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.00020297741396408325"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.7272727272727273" reward="0.00020297741396408325"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.09090909090909091" reward="0.00020297741396408325"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.09090909090909091" reward="0.00020297741396408325"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.19047619047619047" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.047619047619047616" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.14285714285714285" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.047619047619047616" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.3333333333333333" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.09523809523809523" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.047619047619047616" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.047619047619047616" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="MatchEnd" probability="0.047619047619047616" reward="-0.0010709802260853347"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.6190476190476191" reward="-0.004912065779315026"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.004912065779315026"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.19047619047619047" reward="-0.004912065779315026"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.14285714285714285" reward="-0.004912065779315026"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.0038667309402018978"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.25" reward="-0.0038667309402018978"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6666666666666666" reward="-0.0038667309402018978"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3125" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.010416666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.0625" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.010416666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.020833333333333332" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.041666666666666664" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.010416666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.020833333333333332" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.010416666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.23958333333333334" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.010416666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.13541666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.020833333333333332" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.010416666666666666" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.08333333333333333" reward="-0.0014132849571554596"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.14814814814814814" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.037037037037037035" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Behind" probability="0.037037037037037035" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.037037037037037035" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.2962962962962963" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.037037037037037035" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.037037037037037035" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.14814814814814814" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.037037037037037035" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="MatchEnd" probability="0.18518518518518517" reward="-0.012638504749005826"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.07407407407407407" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.014814814814814815" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.014814814814814815" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.0962962962962963" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.022222222222222223" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.014814814814814815" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.08148148148148149" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.037037037037037035" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.014814814814814815" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.28888888888888886" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.014814814814814815" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08148148148148149" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.007407407407407408" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.014814814814814815" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.044444444444444446" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.007407407407407408" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.007407407407407408" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.16296296296296298" reward="0.019644256017726888"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.2" reward="-0.002543129527449882"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.1" reward="-0.002543129527449882"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.4" reward="-0.002543129527449882"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.1" reward="-0.002543129527449882"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Behind" probability="0.1" reward="-0.002543129527449882"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.1" reward="-0.002543129527449882"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Mid/Behind" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.23076923076923078" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.07692307692307693" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="MatchEnd" probability="0.15384615384615385" reward="-0.007318986172947577"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.043478260869565216" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.13043478260869565" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Behind" probability="0.043478260869565216" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.043478260869565216" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/At/Side" probability="0.13043478260869565" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.08695652173913043" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.08695652173913043" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.13043478260869565" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Side" action="Support" to="MatchEnd" probability="0.2608695652173913" reward="0.04426249736418662"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.045454545454545456" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.045454545454545456" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.045454545454545456" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.4090909090909091" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.045454545454545456" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.09090909090909091" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="MatchEnd" probability="0.13636363636363635" reward="-0.015048705636887543"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.0051813471502590676" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.11917098445595854" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0051813471502590676" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.03626943005181347" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.015544041450777202" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.010362694300518135" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.010362694300518135" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09326424870466321" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.02072538860103627" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.02072538860103627" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.41450777202072536" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.046632124352331605" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.05699481865284974" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.0051813471502590676" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.015544041450777202" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.12435233160621761" reward="0.007837699780880013"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.10714285714285714" reward="-0.005673488699011117"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Side" probability="0.03571428571428571" reward="-0.005673488699011117"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.10714285714285714" reward="-0.005673488699011117"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.07142857142857142" reward="-0.005673488699011117"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.35714285714285715" reward="-0.005673488699011117"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.32142857142857145" reward="-0.005673488699011117"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.09302325581395349" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06976744186046512" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.46511627906976744" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.09302325581395349" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.046511627906976744" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.18604651162790697" reward="-0.005073586183930371"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.07407407407407407" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.42592592592592593" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.07407407407407407" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.05555555555555555" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.018518518518518517" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.018518518518518517" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.3333333333333333" reward="0.0073876178578966565"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.18181818181818182" reward="-0.014162115754469694"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Side" probability="0.36363636363636365" reward="-0.014162115754469694"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Behind" probability="0.18181818181818182" reward="-0.014162115754469694"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Far/Side" probability="0.09090909090909091" reward="-0.014162115754469694"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="MatchEnd" probability="0.18181818181818182" reward="-0.014162115754469694"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.14285714285714285" reward="-0.0015262045535991108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.02857142857142857" reward="-0.0015262045535991108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.45714285714285713" reward="-0.0015262045535991108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.02857142857142857" reward="-0.0015262045535991108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="-0.0015262045535991108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.02857142857142857" reward="-0.0015262045535991108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.2857142857142857" reward="-0.0015262045535991108"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5517241379310345" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.05172413793103448" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.017241379310344827" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.1206896551724138" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.034482758620689655" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.1206896551724138" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.034482758620689655" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.06896551724137931" reward="-0.0008634941937905324"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.2" reward="-0.0023111206621436943"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.45" reward="-0.0023111206621436943"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.25" reward="-0.0023111206621436943"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.05" reward="-0.0023111206621436943"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.05" reward="-0.0023111206621436943"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2251655629139073" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.006622516556291391" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.006622516556291391" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.006622516556291391" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.006622516556291391" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.4370860927152318" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.25165562913907286" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.013245033112582781" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.006622516556291391" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.006622516556291391" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.033112582781456956" reward="0.003338619502098964"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.45454545454545453" reward="-6.063622674247705e-05"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.36363636363636365" reward="-6.063622674247705e-05"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.09090909090909091" reward="-6.063622674247705e-05"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-6.063622674247705e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.041666666666666664" reward="-0.003297201812765677"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.08333333333333333" reward="-0.003297201812765677"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7291666666666666" reward="-0.003297201812765677"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.14583333333333334" reward="-0.003297201812765677"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.10526315789473684" reward="-0.0025741321708520177"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.05263157894736842" reward="-0.0025741321708520177"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.631578947368421" reward="-0.0025741321708520177"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.02631578947368421" reward="-0.0025741321708520177"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.18421052631578946" reward="-0.0025741321708520177"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004838709677419355" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0967741935483871" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.004838709677419355" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0532258064516129" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6338709677419355" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.0032258064516129032" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.02258064516129032" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.00967741935483871" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.17096774193548386" reward="0.0033699012325344685"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.14457831325301204" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.012048192771084338" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.024096385542168676" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.5662650602409639" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.04819277108433735" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.012048192771084338" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.1927710843373494" reward="0.001170679437745523"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.06451612903225806" reward="0.014366178705081683"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7096774193548387" reward="0.014366178705081683"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.0967741935483871" reward="0.014366178705081683"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.03225806451612903" reward="0.014366178705081683"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03225806451612903" reward="0.014366178705081683"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="MatchEnd" probability="0.06451612903225806" reward="0.014366178705081683"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="0.011692962842067537"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="0.011692962842067537"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.1" reward="0.011692962842067537"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.5" reward="0.011692962842067537"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.2" reward="0.011692962842067537"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.36065573770491804" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.01639344262295082" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05737704918032787" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.01639344262295082" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.00819672131147541" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.04918032786885246" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.00819672131147541" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2786885245901639" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.040983606557377046" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.12295081967213115" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.00819672131147541" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.00819672131147541" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.02459016393442623" reward="0.002274806663130745"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.06896551724137931" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.06896551724137931" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.20689655172413793" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.034482758620689655" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.06896551724137931" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.1724137931034483" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06896551724137931" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.034482758620689655" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.06896551724137931" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="MatchEnd" probability="0.20689655172413793" reward="0.006136763995341853"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="-0.002801736602714782"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.15" reward="-0.002801736602714782"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.1" reward="-0.002801736602714782"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.05" reward="-0.002801736602714782"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.45" reward="-0.002801736602714782"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.2" reward="-0.002801736602714782"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.03676470588235294" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.03676470588235294" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.125" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.014705882352941176" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Opponent/Midfield/At/Side" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.04411764705882353" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.022058823529411766" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.07352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.03676470588235294" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.3235294117647059" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.014705882352941176" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.11764705882352941" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.014705882352941176" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.007352941176470588" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.08823529411764706" reward="0.0054329921939412764"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.05172413793103448" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.034482758620689655" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1206896551724138" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Behind" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.29310344827586204" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.017241379310344827" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.3448275862068966" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.034482758620689655" reward="0.004669338816066493"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.18181818181818182" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.2727272727272727" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.18181818181818182" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="MatchEnd" probability="0.045454545454545456" reward="0.006422481219024373"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.14705882352941177" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.029411764705882353" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.029411764705882353" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.058823529411764705" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.029411764705882353" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.47058823529411764" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.17647058823529413" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.058823529411764705" reward="-0.0028885680394592924"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.004464285714285714" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.011160714285714286" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.14285714285714285" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.013392857142857142" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.006696428571428571" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.004464285714285714" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.006696428571428571" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.008928571428571428" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.006696428571428571" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.004464285714285714" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.008928571428571428" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.004464285714285714" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.10491071428571429" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.004464285714285714" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.4486607142857143" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.004464285714285714" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.12946428571428573" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.002232142857142857" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.06696428571428571" reward="0.0027613130569580655"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.01098901098901099" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.13186813186813187" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.01098901098901099" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.04395604395604396" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.02197802197802198" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5054945054945055" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.18681318681318682" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.08791208791208792" reward="0.0019191623059223127"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.01098901098901099" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.14285714285714285" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.01098901098901099" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.03296703296703297" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.01098901098901099" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.01098901098901099" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.06593406593406594" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.01098901098901099" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Behind" probability="0.01098901098901099" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5604395604395604" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.06593406593406594" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.06593406593406594" reward="0.0017322379238166317"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.06521739130434782" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.021739130434782608" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.021739130434782608" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.021739130434782608" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4782608695652174" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.10869565217391304" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.06521739130434782" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.021739130434782608" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.021739130434782608" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="MatchEnd" probability="0.17391304347826086" reward="0.00247736096148298"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.029411764705882353" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.08823529411764706" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.029411764705882353" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.029411764705882353" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.08823529411764706" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.38235294117647056" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.35294117647058826" reward="-0.012179812648887803"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.06451612903225806" reward="0.004606123325166539"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.03225806451612903" reward="0.004606123325166539"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0967741935483871" reward="0.004606123325166539"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.3225806451612903" reward="0.004606123325166539"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.03225806451612903" reward="0.004606123325166539"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.45161290322580644" reward="0.004606123325166539"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0044444444444444444" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.04888888888888889" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0044444444444444444" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.05333333333333334" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0044444444444444444" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0044444444444444444" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.13333333333333333" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.5288888888888889" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.0044444444444444444" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0044444444444444444" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.2088888888888889" reward="-0.007674809487522894"/>
  <transition from="Loose/Midfield/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6363636363636364" reward="0.005945882291980887"/>
  <transition from="Loose/Midfield/Far/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.09090909090909091" reward="0.005945882291980887"/>
  <transition from="Loose/Midfield/Far/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.09090909090909091" reward="0.005945882291980887"/>
  <transition from="Loose/Midfield/Far/Side" action="Support" to="MatchEnd" probability="0.18181818181818182" reward="0.005945882291980887"/>
</coulomb-mdp>
