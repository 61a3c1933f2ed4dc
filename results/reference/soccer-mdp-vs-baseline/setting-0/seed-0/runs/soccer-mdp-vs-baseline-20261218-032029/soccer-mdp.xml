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
  <state name="Teammate/Attack/Near/Side" terminal="true"/>
  <state name="Teammate/Attack/Near/Behind" terminal="true"/>
  <state name="Teammate/Attack/Mid/Ahead"/>
  <state name="Teammate/Attack/Mid/Side" terminal="true"/>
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
  <state name="Loose/Attack/Near/Behind" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6731707317073171" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.004878048780487805" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.004878048780487805" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.05365853658536585" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.24390243902439024" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.014634146341463415" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.004878048780487805" reward="0.0017197596041187075"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8055555555555556" reward="-1.8732418523407245e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.037037037037037035" reward="-1.8732418523407245e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.018518518518518517" reward="-1.8732418523407245e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.12962962962962962" reward="-1.8732418523407245e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Side" probability="0.009259259259259259" reward="-1.8732418523407245e-05"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.4666666666666667" reward="-0.005042522137023858"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.13333333333333333" reward="-0.005042522137023858"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Side" probability="0.06666666666666667" reward="-0.005042522137023858"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.13333333333333333" reward="-0.005042522137023858"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.2" reward="-0.005042522137023858"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.7931034482758621" reward="0.004879979565320656"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.034482758620689655" reward="0.004879979565320656"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.06896551724137931" reward="0.004879979565320656"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.10344827586206896" reward="0.004879979565320656"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7163461538461539" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Side" probability="0.004807692307692308" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.009615384615384616" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.009615384615384616" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.004807692307692308" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.04807692307692308" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.009615384615384616" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.19230769230769232" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.004807692307692308" reward="-0.0007132017773037989"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8306188925081434" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.006514657980456026" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.003257328990228013" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.03908794788273615" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.009771986970684038" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.10749185667752444" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.003257328990228013" reward="0.0006465578563667798"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7058823529411765" reward="-0.0006364825761148528"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.1323529411764706" reward="-0.0006364825761148528"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.029411764705882353" reward="-0.0006364825761148528"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.058823529411764705" reward="-0.0006364825761148528"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.058823529411764705" reward="-0.0006364825761148528"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.014705882352941176" reward="-0.0006364825761148528"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7875" reward="-0.001640919342051167"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.05" reward="-0.001640919342051167"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.0375" reward="-0.001640919342051167"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.0875" reward="-0.001640919342051167"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.0375" reward="-0.001640919342051167"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.8089887640449438" reward="-0.0006538184610235062"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.011235955056179775" reward="-0.0006538184610235062"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.07865168539325842" reward="-0.0006538184610235062"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.011235955056179775" reward="-0.0006538184610235062"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.0898876404494382" reward="-0.0006538184610235062"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.006134969325153374" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.8098159509202454" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.024539877300613498" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.006134969325153374" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.024539877300613498" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.012269938650306749" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.11349693251533742" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.003067484662576687" reward="-3.7957797177063235e-05"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.015544041450777202" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.025906735751295335" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7616580310880829" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Side" probability="0.0051813471502590676" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.06217616580310881" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.09326424870466321" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Side" probability="0.0051813471502590676" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.0051813471502590676" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.025906735751295335" reward="-0.0005474526802586412"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.0196078431372549" reward="-0.00360416971829872"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.8235294117647058" reward="-0.00360416971829872"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.0392156862745098" reward="-0.00360416971829872"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.00360416971829872"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.00360416971829872"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.30434782608695654" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.08695652173913043" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.17391304347826086" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.13043478260869565" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.08695652173913043" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Opponent/Attack/At/Ahead" probability="0.08695652173913043" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.13043478260869565" reward="-3.680878674620474e-05"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.4" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.03076923076923077" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.13846153846153847" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.015384615384615385" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.03076923076923077" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.015384615384615385" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06153846153846154" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.015384615384615385" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.015384615384615385" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.2153846153846154" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.03076923076923077" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.03076923076923077" reward="0.001065814103330429"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.012195121951219513" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6585365853658537" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.006097560975609756" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.07317073170731707" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Side" probability="0.006097560975609756" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04878048780487805" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.012195121951219513" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.15853658536585366" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.012195121951219513" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.006097560975609756" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.006097560975609756" reward="0.0001892992860174208"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Side" probability="0.1" reward="-0.0003835167417942084"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.5" reward="-0.0003835167417942084"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.3" reward="-0.0003835167417942084"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Behind" probability="0.1" reward="-0.0003835167417942084"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.09259259259259259" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.018518518518518517" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.6481481481481481" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.07407407407407407" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Opponent/Attack/Far/Ahead" probability="0.018518518518518517" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.037037037037037035" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.1111111111111111" reward="-0.0028380732690729323"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.09090909090909091" reward="-0.008439527522340907"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.45454545454545453" reward="-0.008439527522340907"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.09090909090909091" reward="-0.008439527522340907"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.18181818181818182" reward="-0.008439527522340907"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Opponent/Defence/Near/Ahead" probability="0.09090909090909091" reward="-0.008439527522340907"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.09090909090909091" reward="-0.008439527522340907"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.017857142857142856" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.005952380952380952" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4226190476190476" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09523809523809523" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3273809523809524" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.03571428571428571" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.005952380952380952" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.017857142857142856" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.005952380952380952" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.023809523809523808" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.005952380952380952" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.005952380952380952" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.023809523809523808" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.005952380952380952" reward="0.0011995082158983747"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.01639344262295082" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.21311475409836064" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.26229508196721313" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.01639344262295082" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.29508196721311475" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.11475409836065574" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.01639344262295082" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03278688524590164" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.03278688524590164" reward="0.00022877856493884932"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.0603448275862069" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.017241379310344827" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.7586206896551724" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.017241379310344827" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.02586206896551724" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.02586206896551724" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.05172413793103448" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.034482758620689655" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.008620689655172414" reward="0.0009527092032513729"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.025974025974025976" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.15584415584415584" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.7272727272727273" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.012987012987012988" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.012987012987012988" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.012987012987012988" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.03896103896103896" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.012987012987012988" reward="0.0007762051421639521"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.011615628299894404" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0021119324181626186" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8405491024287223" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.006335797254487857" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0675818373812038" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Behind" probability="0.0010559662090813093" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0010559662090813093" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.030623020063357972" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0010559662090813093" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.004223864836325237" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.026399155227032733" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0021119324181626186" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0031678986272439284" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0010559662090813093" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0010559662090813093" reward="0.0009237553392417167"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.05263157894736842" reward="-0.003246441663834794"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7368421052631579" reward="-0.003246441663834794"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.07894736842105263" reward="-0.003246441663834794"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.02631578947368421" reward="-0.003246441663834794"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.07894736842105263" reward="-0.003246441663834794"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.02631578947368421" reward="-0.003246441663834794"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.65" reward="2.4325173109256288e-05"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.3" reward="2.4325173109256288e-05"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05" reward="2.4325173109256288e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.8055555555555556" reward="0.001124238930344341"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.08333333333333333" reward="0.001124238930344341"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.08333333333333333" reward="0.001124238930344341"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.027777777777777776" reward="0.001124238930344341"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.10344827586206896" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.5862068965517241" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Side" probability="0.034482758620689655" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.034482758620689655" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.034482758620689655" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.13793103448275862" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.06896551724137931" reward="-0.007698799012379242"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.024844720496894408" reward="-0.0009423453722522506"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.8633540372670807" reward="-0.0009423453722522506"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.018633540372670808" reward="-0.0009423453722522506"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.06832298136645963" reward="-0.0009423453722522506"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.024844720496894408" reward="-0.0009423453722522506"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0594059405940594" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.7346534653465346" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.0019801980198019802" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.011881188118811881" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.0019801980198019802" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.007920792079207921" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1405940594059406" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.03564356435643564" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.0019801980198019802" reward="0.0006527831781455361"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0039603960396039604" reward="0.0006527831781455361"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.5454545454545454" reward="-0.00018986657757906695"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.00018986657757906695"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.09090909090909091" reward="-0.00018986657757906695"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.09090909090909091" reward="-0.00018986657757906695"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.00018986657757906695"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.09090909090909091" reward="-0.00018986657757906695"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.06451612903225806" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03225806451612903" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.16129032258064516" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.0967741935483871" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.25806451612903225" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0967741935483871" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.03225806451612903" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.0967741935483871" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.12903225806451613" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.03225806451612903" reward="0.00570413220304074"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.015625" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.0234375" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.015625" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0234375" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.0078125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.40625" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0703125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.0078125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.328125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.015625" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.0078125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0390625" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0078125" reward="-0.00024400090778088952"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03125" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03125" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.34375" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.1875" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.21875" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.125" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.0625" reward="-0.000283468695736647"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.029411764705882353" reward="-0.0023270192364005403"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.08823529411764706" reward="-0.0023270192364005403"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.11764705882352941" reward="-0.0023270192364005403"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6470588235294118" reward="-0.0023270192364005403"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.029411764705882353" reward="-0.0023270192364005403"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.08823529411764706" reward="-0.0023270192364005403"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.007407407407407408" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.014814814814814815" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.02962962962962963" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.02962962962962963" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.06666666666666667" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.007407407407407408" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.1111111111111111" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.007407407407407408" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6370370370370371" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.022222222222222223" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.007407407407407408" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.007407407407407408" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.05185185185185185" reward="-0.00014860337500864238"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0019083969465648854" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.026717557251908396" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0019083969465648854" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.003816793893129771" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.011450381679389313" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7958015267175572" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.007633587786259542" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.04389312977099236" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.0019083969465648854" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.003816793893129771" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0019083969465648854" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0019083969465648854" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08587786259541985" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.007633587786259542" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.003816793893129771" reward="8.201135265252857e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.9375" reward="-0.005969556920202793"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.005969556920202793"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.08" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.04" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.6" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.08" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.04" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.04" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.04" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Behind" probability="0.04" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.04" reward="-0.001114962446420329"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.10256410256410256" reward="0.00356844162162111"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.8461538461538461" reward="0.00356844162162111"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.05128205128205128" reward="0.00356844162162111"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Attack/Far/Ahead" probability="0.05263157894736842" reward="0.0009447917455806161"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.8421052631578947" reward="0.0009447917455806161"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.05263157894736842" reward="0.0009447917455806161"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.05263157894736842" reward="0.0009447917455806161"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.921875" reward="0.0004107616873189719"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.0078125" reward="0.0004107616873189719"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0390625" reward="0.0004107616873189719"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.03125" reward="0.0004107616873189719"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.006666666666666667" reward="7.726968328742661e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.02" reward="7.726968328742661e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="7.726968328742661e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.8333333333333334" reward="7.726968328742661e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.04" reward="7.726968328742661e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.06666666666666667" reward="7.726968328742661e-05"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.20833333333333334" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.08333333333333333" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.041666666666666664" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.20833333333333334" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.16666666666666666" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.041666666666666664" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.20833333333333334" reward="0.0006364396795756985"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.041666666666666664" reward="0.0006364396795756985"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5833333333333334" reward="-0.008294543288544492"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.008294543288544492"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.25" reward="-0.008294543288544492"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.08333333333333333" reward="-0.008294543288544492"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.32142857142857145" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.03571428571428571" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.10714285714285714" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.03571428571428571" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.42857142857142855" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.03571428571428571" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.03571428571428571" reward="-0.007187862231213981"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.16666666666666666" reward="-0.0027141693350399647"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.16666666666666666" reward="-0.0027141693350399647"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6666666666666666" reward="-0.0027141693350399647"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3673469387755102" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.061224489795918366" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.08163265306122448" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.24489795918367346" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.1326530612244898" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.030612244897959183" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.01020408163265306" reward="-0.0020011804082789345"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.13636363636363635" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Side" probability="0.045454545454545456" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.045454545454545456" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.13636363636363635" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.045454545454545456" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Mid/Behind" probability="0.045454545454545456" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.22727272727272727" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.18181818181818182" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.09090909090909091" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.045454545454545456" reward="-0.002892716748312267"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.11428571428571428" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.02142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.007142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.10714285714285714" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.007142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.014285714285714285" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.02142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.09285714285714286" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.02857142857142857" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.02142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.37142857142857144" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.02857142857142857" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.007142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07142857142857142" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.007142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.02857142857142857" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.02142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.007142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.02142857142857143" reward="0.0010849463690787587"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.05555555555555555" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.05555555555555555" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.1111111111111111" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.16666666666666666" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.2222222222222222" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.1111111111111111" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.2222222222222222" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.05555555555555555" reward="-0.003052465770948485"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.05" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.05" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.15" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.05" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.55" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.05" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.0015528728559751973"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.05" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.05" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.15" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.15" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.45" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.05" reward="-0.002219668965014643"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.005780346820809248" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.15028901734104047" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.005780346820809248" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Near/Side" probability="0.005780346820809248" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.011560693641618497" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.10982658959537572" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.017341040462427744" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5028901734104047" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.028901734104046242" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.10404624277456648" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.005780346820809248" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.005780346820809248" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.046242774566473986" reward="0.0010200781911649736"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.02857142857142857" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.05714285714285714" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Side" probability="0.02857142857142857" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.4857142857142857" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.2571428571428571" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Behind" probability="0.02857142857142857" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.08571428571428572" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="-0.01435243640263983"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Teammate/Attack/Mid/Behind" probability="0.07142857142857142" reward="-0.010315241990299246"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.07142857142857142" reward="-0.010315241990299246"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Opponent/Attack/Mid/Behind" probability="0.07142857142857142" reward="-0.010315241990299246"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.21428571428571427" reward="-0.010315241990299246"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.42857142857142855" reward="-0.010315241990299246"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.14285714285714285" reward="-0.010315241990299246"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.8947368421052632" reward="0.00019990872003748826"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.05263157894736842" reward="0.00019990872003748826"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.05263157894736842" reward="0.00019990872003748826"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.07017543859649122" reward="-0.00040026463414825274"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.07017543859649122" reward="-0.00040026463414825274"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.7894736842105263" reward="-0.00040026463414825274"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.05263157894736842" reward="-0.00040026463414825274"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.017543859649122806" reward="-0.00040026463414825274"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.6078431372549019" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0196078431372549" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.058823529411764705" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.058823529411764705" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.058823529411764705" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.058823529411764705" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.0196078431372549" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.11764705882352941" reward="9.47753254936751e-05"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.5238095238095238" reward="0.006800517431902118"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.2857142857142857" reward="0.006800517431902118"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.09523809523809523" reward="0.006800517431902118"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.047619047619047616" reward="0.006800517431902118"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.047619047619047616" reward="0.006800517431902118"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.23529411764705882" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.00980392156862745" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.38235294117647056" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.00980392156862745" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.3333333333333333" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.00980392156862745" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0196078431372549" reward="0.007012601477121761"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.010869565217391304" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.10869565217391304" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.0036231884057971015" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.0036231884057971015" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.08333333333333333" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7355072463768116" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.010869565217391304" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.03260869565217391" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0036231884057971015" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.007246376811594203" reward="0.0013338754791052934"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.16260162601626016" reward="-0.0008604250654896402"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.008130081300813009" reward="-0.0008604250654896402"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.06504065040650407" reward="-0.0008604250654896402"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.7560975609756098" reward="-0.0008604250654896402"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.008130081300813009" reward="-0.0008604250654896402"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.12972972972972974" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.005405405405405406" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.07027027027027027" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7081081081081081" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.02702702702702703" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.043243243243243246" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.016216216216216217" reward="0.0007338539623200479"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.18181818181818182" reward="-0.0010185681077080249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.8181818181818182" reward="-0.0010185681077080249"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.06666666666666667" reward="0.019348351282955322"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.06666666666666667" reward="0.019348351282955322"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.5333333333333333" reward="0.019348351282955322"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.2" reward="0.019348351282955322"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.06666666666666667" reward="0.019348351282955322"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.06666666666666667" reward="0.019348351282955322"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06666666666666667" reward="-0.012991987653660619"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.06666666666666667" reward="-0.012991987653660619"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.06666666666666667" reward="-0.012991987653660619"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.8" reward="-0.012991987653660619"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.01020408163265306" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.02040816326530612" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.1326530612244898" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Side" probability="0.01020408163265306" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.01020408163265306" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.030612244897959183" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Side" probability="0.04081632653061224" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.7448979591836735" reward="-0.004046128713862558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.013513513513513514" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02702702702702703" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.04054054054054054" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.8648648648648649" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Mid/Behind" probability="0.013513513513513514" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.013513513513513514" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.02702702702702703" reward="-0.004049101794160372"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="1" reward="-0.012152526620344087"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.35" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0625" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.2125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.25" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.025" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.0125" reward="0.00011093305883742152"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.07692307692307693" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.11538461538461539" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.19230769230769232" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.038461538461538464" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.038461538461538464" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.11538461538461539" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.19230769230769232" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.038461538461538464" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.07692307692307693" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.11538461538461539" reward="0.0028454748293281"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.07407407407407407" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.022222222222222223" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.0962962962962963" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.014814814814814815" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.05185185185185185" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.022222222222222223" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.08148148148148149" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.022222222222222223" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2740740740740741" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.05925925925925926" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.02962962962962963" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.15555555555555556" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.007407407407407408" reward="0.010716677549431943"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.045454545454545456" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.045454545454545456" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.045454545454545456" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.045454545454545456" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.045454545454545456" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2727272727272727" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.22727272727272727" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.13636363636363635" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.045454545454545456" reward="0.00477322696336824"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.021739130434782608" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.13043478260869565" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.021739130434782608" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.021739130434782608" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.021739130434782608" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06521739130434782" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5434782608695652" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.17391304347826086" reward="-0.002746221145669238"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.007936507936507936" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.10714285714285714" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.011904761904761904" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.027777777777777776" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.007936507936507936" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.007936507936507936" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.13095238095238096" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.03968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.43253968253968256" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.003968253968253968" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.1746031746031746" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.015873015873015872" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.007936507936507936" reward="0.0022625692846831107"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.15384615384615385" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.038461538461538464" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.038461538461538464" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.038461538461538464" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.038461538461538464" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.11538461538461539" reward="-0.0010735006936938862"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.0935672514619883" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.005847953216374269" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.011695906432748537" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.011695906432748537" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.011695906432748537" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Behind" probability="0.005847953216374269" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.005847953216374269" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.017543859649122806" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.08771929824561403" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.023391812865497075" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5263157894736842" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.029239766081871343" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.1695906432748538" reward="0.0017485513474283503"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.04" reward="0.02177656183932954"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.08" reward="0.02177656183932954"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04" reward="0.02177656183932954"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.04" reward="0.02177656183932954"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.56" reward="0.02177656183932954"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.24" reward="0.02177656183932954"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.00856773711081873"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.08333333333333333" reward="-0.00856773711081873"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.00856773711081873"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.75" reward="-0.00856773711081873"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.005649717514124294" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.062146892655367235" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.005649717514124294" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.0903954802259887" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.011299435028248588" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.02824858757062147" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.005649717514124294" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.11299435028248588" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6384180790960452" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.01694915254237288" reward="-0.009670140966112996"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.022598870056497175" reward="-0.009670140966112996"/>
</coulomb-mdp>
