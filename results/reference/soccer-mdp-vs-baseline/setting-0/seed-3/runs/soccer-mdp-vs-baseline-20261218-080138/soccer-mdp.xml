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
  <state name="Teammate/Attack/Mid/Side"/>
  <state name="Teammate/Attack/Mid/Behind" terminal="true"/>
  <state name="Teammate/Attack/Far/Ahead"/>
  <state name="Teammate/Attack/Far/Side" terminal="true"/>
  <state name="Teammate/Attack/Far/Behind" terminal="true"/>
  <state name="Teammate/Defence/At/Ahead" terminal="true"/>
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
  <state name="Teammate/Midfield/At/Ahead" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6793103448275862" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.027586206896551724" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.006896551724137931" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.05862068965517241" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.006896551724137931" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.18620689655172415" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.013793103448275862" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.0034482758620689655" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.017241379310344827" reward="0.0020599793727271803"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.5" reward="-0.01061827909767223"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.1" reward="-0.01061827909767223"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.1" reward="-0.01061827909767223"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.1" reward="-0.01061827909767223"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="MatchEnd" probability="0.2" reward="-0.01061827909767223"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.7307692307692307" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.038461538461538464" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.019230769230769232" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.038461538461538464" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.019230769230769232" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.019230769230769232" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="MatchEnd" probability="0.1346153846153846" reward="0.005814873873782981"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.8333333333333334" reward="0.0025307436546765177"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.08333333333333333" reward="0.0025307436546765177"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.08333333333333333" reward="0.0025307436546765177"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7230769230769231" reward="-0.0011333431905648683"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.015384615384615385" reward="-0.0011333431905648683"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.03076923076923077" reward="-0.0011333431905648683"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.23076923076923078" reward="-0.0011333431905648683"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7432098765432099" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.024691358024691357" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0024691358024691358" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.0345679012345679" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0024691358024691358" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.17037037037037037" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.0024691358024691358" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.019753086419753086" reward="-0.00047012019359394337"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.6382978723404256" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.07446808510638298" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.02127659574468085" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.05319148936170213" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.010638297872340425" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.0425531914893617" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.1595744680851064" reward="0.0005331894620644111"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.66" reward="-0.0029421322758665137"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.06" reward="-0.0029421322758665137"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.02" reward="-0.0029421322758665137"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.12" reward="-0.0029421322758665137"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.04" reward="-0.0029421322758665137"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.1" reward="-0.0029421322758665137"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.00423728813559322" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7838983050847458" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.01694915254237288" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.046610169491525424" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.012711864406779662" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.11016949152542373" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.025423728813559324" reward="-0.0010833860947635427"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.0069767441860465115" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.8418604651162791" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.023255813953488372" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.002325581395348837" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.002325581395348837" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.10697674418604651" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.01627906976744186" reward="-0.0003149995362695001"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.014285714285714285" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.05714285714285714" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6285714285714286" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.014285714285714285" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.1" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.02857142857142857" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.15714285714285714" reward="-0.0017977474302687511"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.0625" reward="0.0017208524196494143"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.046875" reward="0.0017208524196494143"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6875" reward="0.0017208524196494143"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.09375" reward="0.0017208524196494143"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.046875" reward="0.0017208524196494143"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Side" probability="0.015625" reward="0.0017208524196494143"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.046875" reward="0.0017208524196494143"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.26666666666666666" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.2" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.13333333333333333" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.06666666666666667" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.06666666666666667" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="-1.3616426118867245e-07"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.016129032258064516" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.03225806451612903" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2903225806451613" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.25806451612903225" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.016129032258064516" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.04838709677419355" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.03225806451612903" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03225806451612903" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.03225806451612903" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.11290322580645161" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.016129032258064516" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.03225806451612903" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.016129032258064516" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.016129032258064516" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.04838709677419355" reward="0.0020378259121268203"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.25" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.05" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.1" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.05" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.2" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="MatchEnd" probability="0.1" reward="-0.005038005540585018"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.1206896551724138" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.46551724137931033" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.017241379310344827" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.034482758620689655" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.27586206896551724" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.034482758620689655" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.05172413793103448" reward="0.0019722910142498332"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.0273972602739726" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.636986301369863" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.02054794520547945" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04794520547945205" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.00684931506849315" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2328767123287671" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.00684931506849315" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.02054794520547945" reward="-0.0006840112659251799"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.35714285714285715" reward="0.0012893771203203125"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.35714285714285715" reward="0.0012893771203203125"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.07142857142857142" reward="0.0012893771203203125"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.14285714285714285" reward="0.0012893771203203125"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.07142857142857142" reward="0.0012893771203203125"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.02631578947368421" reward="-0.00041557017494972553"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.8421052631578947" reward="-0.00041557017494972553"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.09210526315789473" reward="-0.00041557017494972553"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.013157894736842105" reward="-0.00041557017494972553"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.02631578947368421" reward="-0.00041557017494972553"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.1" reward="-0.0003638131711662763"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="-0.0003638131711662763"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="-0.0003638131711662763"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.0003638131711662763"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.2" reward="-0.0003638131711662763"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.005263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.02631578947368421" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.42105263157894735" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.05263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.005263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3473684210526316" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.015789473684210527" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.021052631578947368" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.005263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.015789473684210527" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.005263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.021052631578947368" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.005263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.05263157894736842" reward="0.001248993953049607"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.08333333333333333" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.20833333333333334" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2916666666666667" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.25" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.041666666666666664" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.041666666666666664" reward="-0.004664768798120566"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.2125" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.025" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.625" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.0125" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.0375" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.025" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.0625" reward="-0.003291603840833668"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.007518796992481203" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.15037593984962405" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.015037593984962405" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.631578947368421" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.022556390977443608" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.015037593984962405" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.015037593984962405" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.007518796992481203" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.03007518796992481" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.007518796992481203" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.09774436090225563" reward="-0.0008663841647387639"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01314459049544995" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.003033367037411527" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7997977755308392" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.006066734074823054" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0010111223458038423" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.06976744186046512" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.01314459049544995" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.0010111223458038423" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0010111223458038423" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03640040444893832" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0010111223458038423" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.003033367037411527" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.05156723963599596" reward="-0.0001131881648832596"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.00847457627118644" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.00847457627118644" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8050847457627118" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.0423728813559322" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.025423728813559324" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.00847457627118644" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.0423728813559322" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.00847457627118644" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.00847457627118644" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0423728813559322" reward="-0.001600460001471028"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.13333333333333333" reward="-0.0012052276851740268"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.4666666666666667" reward="-0.0012052276851740268"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="-0.0012052276851740268"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.2" reward="-0.0012052276851740268"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.12663755458515283" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6200873362445415" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.004366812227074236" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.008733624454148471" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.021834061135371178" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.11353711790393013" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.08296943231441048" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.004366812227074236" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.017467248908296942" reward="0.0011884874180461346"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.10416666666666667" reward="0.0017052585152180367"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.5833333333333334" reward="0.0017052585152180367"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.20833333333333334" reward="0.0017052585152180367"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.041666666666666664" reward="0.0017052585152180367"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.0625" reward="0.0017052585152180367"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.016129032258064516" reward="-0.0002319821008359446"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.8064516129032258" reward="-0.0002319821008359446"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.11290322580645161" reward="-0.0002319821008359446"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03225806451612903" reward="-0.0002319821008359446"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.03225806451612903" reward="-0.0002319821008359446"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.07421875" reward="0.0012443967357187054"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.65625" reward="0.0012443967357187054"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.00390625" reward="0.0012443967357187054"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.00390625" reward="0.0012443967357187054"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1015625" reward="0.0012443967357187054"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0859375" reward="0.0012443967357187054"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.07421875" reward="0.0012443967357187054"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.09090909090909091" reward="0.005461849628897729"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.09090909090909091" reward="0.005461849628897729"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.18181818181818182" reward="0.005461849628897729"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.45454545454545453" reward="0.005461849628897729"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.005461849628897729"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.09090909090909091" reward="0.005461849628897729"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.02040816326530612" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.02040816326530612" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02040816326530612" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01020408163265306" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.02040816326530612" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.02040816326530612" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.25510204081632654" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.08163265306122448" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.01020408163265306" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2653061224489796" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.02040816326530612" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.01020408163265306" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.01020408163265306" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.01020408163265306" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.01020408163265306" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.11224489795918367" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.030612244897959183" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.07142857142857142" reward="-0.00018745830418046962"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0625" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.14583333333333334" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.25" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2708333333333333" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0625" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.020833333333333332" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.125" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.020833333333333332" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="MatchEnd" probability="0.041666666666666664" reward="-0.0019050271901091106"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.043478260869565216" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.043478260869565216" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.021739130434782608" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.7391304347826086" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.043478260869565216" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.06521739130434782" reward="-0.00015182996200666145"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.0125" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.025" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6875" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.0125" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.0625" reward="-0.0002707205501910117"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.010440835266821345" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.004640371229698376" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.002320185614849188" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8062645011600929" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03596287703016241" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08004640371229699" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.001160092807424594" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.00580046403712297" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.04524361948955916" reward="0.0002137869767957504"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.0055248618784530384" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0055248618784530384" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.0055248618784530384" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.0055248618784530384" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8342541436464088" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.08839779005524862" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.016574585635359115" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.0055248618784530384" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.03314917127071823" reward="0.00012714742931602973"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.625" reward="0.004692708201888712"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16666666666666666" reward="0.004692708201888712"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="0.004692708201888712"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.08333333333333333" reward="0.004692708201888712"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="MatchEnd" probability="0.08333333333333333" reward="0.004692708201888712"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.1" reward="0.00021139195021266255"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.3" reward="0.00021139195021266255"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.5" reward="0.00021139195021266255"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.1" reward="0.00021139195021266255"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Attack/Far/Ahead" probability="0.031746031746031744" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.007936507936507936" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.25396825396825395" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Behind" probability="0.007936507936507936" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.5793650793650794" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.047619047619047616" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.03968253968253968" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.031746031746031744" reward="0.001379320140170116"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.007633587786259542" reward="-0.001391303451183606"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.022900763358778626" reward="-0.001391303451183606"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8320610687022901" reward="-0.001391303451183606"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.061068702290076333" reward="-0.001391303451183606"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.03816793893129771" reward="-0.001391303451183606"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.03816793893129771" reward="-0.001391303451183606"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.23809523809523808" reward="0.0010787757243991326"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.23809523809523808" reward="0.0010787757243991326"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.3333333333333333" reward="0.0010787757243991326"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.047619047619047616" reward="0.0010787757243991326"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.09523809523809523" reward="0.0010787757243991326"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.047619047619047616" reward="0.0010787757243991326"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.3125" reward="0.006462695787245241"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Side" probability="0.0625" reward="0.006462695787245241"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.125" reward="0.006462695787245241"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.3125" reward="0.006462695787245241"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.0625" reward="0.006462695787245241"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.0625" reward="0.006462695787245241"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.0625" reward="0.006462695787245241"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.17647058823529413" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.17647058823529413" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.11764705882352941" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Side" probability="0.058823529411764705" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.23529411764705882" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.17647058823529413" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.058823529411764705" reward="-0.00010667309935164356"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.1875" reward="-0.003143501141466856"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.1875" reward="-0.003143501141466856"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.625" reward="-0.003143501141466856"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3333333333333333" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.011111111111111112" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03333333333333333" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.011111111111111112" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.011111111111111112" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.011111111111111112" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.044444444444444446" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.011111111111111112" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.15555555555555556" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.2" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.011111111111111112" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.05555555555555555" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.1111111111111111" reward="0.0033891297632480037"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.05714285714285714" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.11428571428571428" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.08571428571428572" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.2" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05714285714285714" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.14285714285714285" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.05714285714285714" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.02857142857142857" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="MatchEnd" probability="0.05714285714285714" reward="-0.0013150166401025784"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.09090909090909091" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.09090909090909091" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.2727272727272727" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.2727272727272727" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.09090909090909091" reward="-0.00605324977972431"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.05263157894736842" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.021052631578947368" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.06315789473684211" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.010526315789473684" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.010526315789473684" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.021052631578947368" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.021052631578947368" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.010526315789473684" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.37894736842105264" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.07368421052631578" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.11578947368421053" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.021052631578947368" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.010526315789473684" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.021052631578947368" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.16842105263157894" reward="-0.003629147093984627"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.12698412698412698" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Side" probability="0.015873015873015872" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.015873015873015872" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.015873015873015872" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.07936507936507936" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.015873015873015872" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.031746031746031744" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.031746031746031744" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.015873015873015872" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.2857142857142857" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.031746031746031744" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.09523809523809523" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.015873015873015872" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.07936507936507936" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.14285714285714285" reward="0.014021099036751751"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Mid/Behind" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.11627906976744186" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.13953488372093023" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.046511627906976744" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.06976744186046512" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.16279069767441862" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.11627906976744186" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.023255813953488372" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="MatchEnd" probability="0.16279069767441862" reward="0.01639999769641858"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.03571428571428571" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.03571428571428571" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.07142857142857142" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.21428571428571427" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.07142857142857142" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.14285714285714285" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03571428571428571" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03571428571428571" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.07142857142857142" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.10714285714285714" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="MatchEnd" probability="0.17857142857142858" reward="-0.0053876799373214984"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.04" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.16" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.04" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.28" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.04" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.04" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.28" reward="-0.0040105391039257565"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.058823529411764705" reward="-0.008052682110976164"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.029411764705882353" reward="-0.008052682110976164"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.08823529411764706" reward="-0.008052682110976164"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.47058823529411764" reward="-0.008052682110976164"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.029411764705882353" reward="-0.008052682110976164"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.3235294117647059" reward="-0.008052682110976164"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.0078125" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.14453125" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.01171875" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0078125" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Near/Side" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.08984375" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.01171875" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.4140625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.0546875" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.03515625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.00390625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0078125" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01953125" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.015625" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.15234375" reward="-0.0003098576464270601"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.18181818181818182" reward="-0.007305570316888054"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.5454545454545454" reward="-0.007305570316888054"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.2727272727272727" reward="-0.007305570316888054"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.08333333333333333" reward="-0.022538274252973237"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.3333333333333333" reward="-0.022538274252973237"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.16666666666666666" reward="-0.022538274252973237"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.08333333333333333" reward="-0.022538274252973237"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="MatchEnd" probability="0.3333333333333333" reward="-0.022538274252973237"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.07575757575757576" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Side" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2878787878787879" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.13636363636363635" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.07575757575757576" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.015151515151515152" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.3181818181818182" reward="-0.00840314567900739"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Opponent/Attack/Mid/Side" probability="0.08333333333333333" reward="-0.011117834400765863"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.08333333333333333" reward="-0.011117834400765863"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.16666666666666666" reward="-0.011117834400765863"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.08333333333333333" reward="-0.011117834400765863"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.08333333333333333" reward="-0.011117834400765863"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="MatchEnd" probability="0.5" reward="-0.011117834400765863"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.027777777777777776" reward="-0.0017300364403209799"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.6388888888888888" reward="-0.0017300364403209799"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.027777777777777776" reward="-0.0017300364403209799"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.027777777777777776" reward="-0.0017300364403209799"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.2777777777777778" reward="-0.0017300364403209799"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.43859649122807015" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.05263157894736842" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.017543859649122806" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.07017543859649122" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.2631578947368421" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.017543859649122806" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.017543859649122806" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.12280701754385964" reward="-0.00022073061197423798"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.16666666666666666" reward="-0.00208815316549453"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.08333333333333333" reward="-0.00208815316549453"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.5833333333333334" reward="-0.00208815316549453"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.16666666666666666" reward="-0.00208815316549453"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22727272727272727" reward="0.00772942345783756"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.42727272727272725" reward="0.00772942345783756"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.2727272727272727" reward="0.00772942345783756"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.01818181818181818" reward="0.00772942345783756"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.05454545454545454" reward="0.00772942345783756"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.09917355371900827" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.004132231404958678" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.05371900826446281" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.5991735537190083" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.004132231404958678" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.028925619834710745" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.012396694214876033" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.19834710743801653" reward="0.0026327693534353215"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.13253012048192772" reward="0.0014750049529794827"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.04819277108433735" reward="0.0014750049529794827"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6144578313253012" reward="0.0014750049529794827"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.03614457831325301" reward="0.0014750049529794827"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.1686746987951807" reward="0.0014750049529794827"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.09970674486803519" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.002932551319648094" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.008797653958944282" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03225806451612903" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.002932551319648094" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6099706744868035" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.002932551319648094" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03812316715542522" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.20234604105571846" reward="0.004154040178499244"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.08333333333333333" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.05555555555555555" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.05555555555555555" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.5833333333333334" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.027777777777777776" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.013888888888888888" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.18055555555555555" reward="-0.003278615825627331"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06666666666666667" reward="-0.0013623664508018933"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.06666666666666667" reward="-0.0013623664508018933"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Opponent/Defence/Mid/Behind" probability="0.06666666666666667" reward="-0.0013623664508018933"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.06666666666666667" reward="-0.0013623664508018933"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.7333333333333333" reward="-0.0013623664508018933"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.03125" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.052083333333333336" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.010416666666666666" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.010416666666666666" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Side" probability="0.010416666666666666" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.8541666666666666" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.010416666666666666" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="MatchEnd" probability="0.020833333333333332" reward="-0.0017010592342205045"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.012738853503184714" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Near/Behind" probability="0.006369426751592357" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.006369426751592357" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.16560509554140126" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.006369426751592357" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.006369426751592357" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.006369426751592357" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.050955414012738856" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.6878980891719745" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.01910828025477707" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.012738853503184714" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="MatchEnd" probability="0.01910828025477707" reward="-0.006643566704663595"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.06666666666666667" reward="-0.001323330637006235"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.02666666666666667" reward="-0.001323330637006235"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.06666666666666667" reward="-0.001323330637006235"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.7066666666666667" reward="-0.001323330637006235"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.04" reward="-0.001323330637006235"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="MatchEnd" probability="0.09333333333333334" reward="-0.001323330637006235"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.37373737373737376" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.010101010101010102" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.04040404040404041" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.020202020202020204" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.010101010101010102" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.010101010101010102" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.010101010101010102" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.010101010101010102" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2828282828282828" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.04040404040404041" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.13131313131313133" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.010101010101010102" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.050505050505050504" reward="-0.0002951168577110254"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.23076923076923078" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Side" probability="0.038461538461538464" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.07692307692307693" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.19230769230769232" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.038461538461538464" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.038461538461538464" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.11538461538461539" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.19230769230769232" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.038461538461538464" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="MatchEnd" probability="0.038461538461538464" reward="0.0003799653401820297"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.011695906432748537" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.04093567251461988" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.08771929824561403" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.011695906432748537" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.023391812865497075" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.029239766081871343" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.005847953216374269" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.023391812865497075" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.04678362573099415" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03508771929824561" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.017543859649122806" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.30994152046783624" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.04678362573099415" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.029239766081871343" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09941520467836257" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.023391812865497075" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.0935672514619883" reward="0.00960986109932364"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.05" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.05" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.05" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.1" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.1" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.05" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.2" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.15" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.05" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="0.009678512006053363"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06060606060606061" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.15151515151515152" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.18181818181818182" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.030303030303030304" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.15151515151515152" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="MatchEnd" probability="0.09090909090909091" reward="0.004177790586279378"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.013020833333333334" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1015625" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.013020833333333334" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.0078125" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.0078125" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.005208333333333333" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03125" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.005208333333333333" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.010416666666666666" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.09114583333333333" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.013020833333333334" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4505208333333333" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.015625" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.13541666666666666" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.0026041666666666665" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.06770833333333333" reward="0.006088426703981489"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.15" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.125" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.425" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.05" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.075" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.075" reward="0.00378466434223428"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.13761467889908258" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.009174311926605505" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.01834862385321101" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.009174311926605505" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.01834862385321101" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.009174311926605505" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.027522935779816515" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.009174311926605505" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.009174311926605505" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5137614678899083" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1651376146788991" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.07339449541284404" reward="0.005227697218930804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.02040816326530612" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.14285714285714285" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.02040816326530612" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.02040816326530612" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.061224489795918366" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5510204081632653" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.02040816326530612" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.08163265306122448" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.08163265306122448" reward="-0.0012847954958012584"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.02" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.02" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.04" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Near/Behind" probability="0.02" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.36" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.18" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="MatchEnd" probability="0.24" reward="0.0017172060781890624"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.05555555555555555" reward="-0.010795654320108268"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.1111111111111111" reward="-0.010795654320108268"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05555555555555555" reward="-0.010795654320108268"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.4444444444444444" reward="-0.010795654320108268"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.05555555555555555" reward="-0.010795654320108268"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.2777777777777778" reward="-0.010795654320108268"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.09090909090909091" reward="-0.014981661443876448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.18181818181818182" reward="-0.014981661443876448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.014981661443876448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5454545454545454" reward="-0.014981661443876448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.09090909090909091" reward="-0.014981661443876448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05855855855855856" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0045045045045045045" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.04504504504504504" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0045045045045045045" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0045045045045045045" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.04504504504504504" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.5315315315315315" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.02702702702702703" reward="-0.0055165601712748496"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.27927927927927926" reward="-0.0055165601712748496"/>
</coulomb-mdp>
