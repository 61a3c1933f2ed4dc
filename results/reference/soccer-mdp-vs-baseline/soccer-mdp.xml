<?xml version="1.0"?>
<coulomb-mdp format="1" name="soccer" gamma="0.95">
  <state name="Me/Attack/At/Ahead"/>
  <state name="Me/Attack/At/Side"/>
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
  <state name="Me/Midfield/At/Side"/>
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
  <state name="Teammate/Defence/At/Side"/>
  <state name="Teammate/Defence/At/Behind" terminal="true"/>
  <state name="Teammate/Defence/Near/Ahead"/>
  <state name="Teammate/Defence/Near/Side"/>
  <state name="Teammate/Defence/Near/Behind" terminal="true"/>
  <state name="Teammate/Defence/Mid/Ahead"/>
  <state name="Teammate/Defence/Mid/Side"/>
  <state name="Teammate/Defence/Mid/Behind"/>
  <state name="Teammate/Defence/Far/Ahead"/>
  <state name="Teammate/Defence/Far/Side"/>
  <state name="Teammate/Defence/Far/Behind" terminal="true"/>
  <state name="Teammate/Midfield/At/Ahead"/>
  <state name="Teammate/Midfield/At/Side"/>
  <state name="Teammate/Midfield/At/Behind"/>
  <state name="Teammate/Midfield/Near/Ahead"/>
  <state name="Teammate/Midfield/Near/Side"/>
  <state name="Teammate/Midfield/Near/Behind"/>
  <state name="Teammate/Midfield/Mid/Ahead"/>
  <state name="Teammate/Midfield/Mid/Side"/>
  <state name="Teammate/Midfield/Mid/Behind" terminal="true"/>
  <state name="Teammate/Midfield/Far/Ahead"/>
  <state name="Teammate/Midfield/Far/Side" terminal="true"/>
  <state name="Teammate/Midfield/Far/Behind"/>
  <state name="Opponent/Attack/At/Ahead" terminal="true"/>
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
  <state name="Opponent/Defence/At/Ahead" terminal="true"/>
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
  <state name="Opponent/Midfield/Far/Ahead" terminal="true"/>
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
  <state name="Loose/Attack/Mid/Behind" terminal="true"/>
  <state name="Loose/Attack/Far/Ahead"/>
  <state name="Loose/Attack/Far/Side" terminal="true"/>
  <state name="Loose/Attack/Far/Behind" terminal="true"/>
  <state name="Loose/Defence/At/Ahead" terminal="true"/>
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
  <state name="Loose/Defence/Far/Behind" terminal="true"/>
  <state name="Loose/Midfield/At/Ahead"/>
  <state name="Loose/Midfield/At/Side" terminal="true"/>
  <state name="Loose/Midfield/At/Behind" terminal="true"/>
  <state name="Loose/Midfield/Near/Ahead"/>
  <state name="Loose/Midfield/Near/Side" terminal="true"/>
  <state name="Loose/Midfield/Near/Behind" terminal="true"/>
  <state name="Loose/Midfield/Mid/Ahead"/>
  <state name="Loose/Midfield/Mid/Side" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6494117647058824" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Side" probability="0.004705882352941176" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.17411764705882352" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.07058823529411765" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/Near/Ahead" probability="0.002352941176470588" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.002352941176470588" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.08235294117647059" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.009411764705882352" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.004705882352941176" reward="0.005387781776258467"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.65" reward="0.005028007010866587"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.2" reward="0.005028007010866587"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Side" probability="0.05" reward="0.005028007010866587"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="0.005028007010866587"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="MatchEnd" probability="0.05" reward="0.005028007010866587"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.6666666666666666" reward="0.00016706139163023977"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.037037037037037035" reward="0.00016706139163023977"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.2222222222222222" reward="0.00016706139163023977"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Side" probability="0.037037037037037035" reward="0.00016706139163023977"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.037037037037037035" reward="0.00016706139163023977"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.8064516129032258" reward="0.005663690896998747"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.12903225806451613" reward="0.005663690896998747"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Side" probability="0.03225806451612903" reward="0.005663690896998747"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Side" probability="0.03225806451612903" reward="0.005663690896998747"/>
  <transition from="Me/Attack/At/Side" action="Shoot" to="Me/Attack/At/Ahead" probability="0.10714285714285714" reward="0.0037096410032081196"/>
  <transition from="Me/Attack/At/Side" action="Shoot" to="Me/Attack/At/Side" probability="0.21428571428571427" reward="0.0037096410032081196"/>
  <transition from="Me/Attack/At/Side" action="Shoot" to="Teammate/Attack/At/Side" probability="0.5" reward="0.0037096410032081196"/>
  <transition from="Me/Attack/At/Side" action="Shoot" to="Loose/Attack/At/Side" probability="0.17857142857142858" reward="0.0037096410032081196"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.9285714285714286" reward="-0.005758222918972638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.005758222918972638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.023809523809523808" reward="-0.005758222918972638"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7884615384615384" reward="-0.0038578010777304116"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.019230769230769232" reward="-0.0038578010777304116"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.17307692307692307" reward="-0.0038578010777304116"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.019230769230769232" reward="-0.0038578010777304116"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7722222222222223" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.013888888888888888" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.15138888888888888" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Side" probability="0.05138888888888889" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.001388888888888889" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.001388888888888889" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.008333333333333333" reward="-0.0032735631517191678"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.8777506112469438" reward="-0.003743234680999341"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.014669926650366748" reward="-0.003743234680999341"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.07579462102689487" reward="-0.003743234680999341"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Side" probability="0.02689486552567237" reward="-0.003743234680999341"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.004889975550122249" reward="-0.003743234680999341"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.012195121951219513" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.12195121951219512" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.6707317073170732" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.10975609756097561" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.06097560975609756" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.012195121951219513" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.012195121951219513" reward="-0.00419121926095631"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.02631578947368421" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.5789473684210527" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Side" probability="0.0029239766081871343" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.005847953216374269" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0029239766081871343" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.2894736842105263" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.0847953216374269" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.005847953216374269" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.0029239766081871343" reward="-0.0022124956288171516"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.029411764705882353" reward="-0.00302333324304131"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7647058823529411" reward="-0.00302333324304131"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.014705882352941176" reward="-0.00302333324304131"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.1323529411764706" reward="-0.00302333324304131"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.058823529411764705" reward="-0.00302333324304131"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.016260162601626018" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.08265582655826559" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7127371273712737" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.0013550135501355014" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.0040650406504065045" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Side" probability="0.0013550135501355014" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.12330623306233063" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Side" probability="0.04200542005420054" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.0013550135501355014" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.0040650406504065045" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.01084010840108401" reward="-0.001849660285348725"/>
  <transition from="Me/Midfield/At/Side" action="GotoGoal" to="Me/Midfield/At/Side" probability="0.06666666666666667" reward="-1.200455488030612e-06"/>
  <transition from="Me/Midfield/At/Side" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.06666666666666667" reward="-1.200455488030612e-06"/>
  <transition from="Me/Midfield/At/Side" action="GotoGoal" to="Teammate/Midfield/At/Side" probability="0.6666666666666666" reward="-1.200455488030612e-06"/>
  <transition from="Me/Midfield/At/Side" action="GotoGoal" to="Teammate/Midfield/At/Behind" probability="0.06666666666666667" reward="-1.200455488030612e-06"/>
  <transition from="Me/Midfield/At/Side" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.06666666666666667" reward="-1.200455488030612e-06"/>
  <transition from="Me/Midfield/At/Side" action="GotoGoal" to="Loose/Midfield/At/Behind" probability="0.06666666666666667" reward="-1.200455488030612e-06"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.4" reward="9.639697835493639e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Side" probability="0.13333333333333333" reward="9.639697835493639e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.4" reward="9.639697835493639e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.06666666666666667" reward="9.639697835493639e-05"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.3875" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Behind" probability="0.00625" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.35" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.1" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Behind" probability="0.00625" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.08125" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.00625" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.00625" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Opponent/Attack/At/Ahead" probability="0.00625" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.03125" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.01875" reward="0.0004937628150008287"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Me/Attack/At/Ahead" probability="0.2786885245901639" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Me/Attack/At/Side" probability="0.01639344262295082" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Ahead" probability="0.4098360655737705" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Side" probability="0.08196721311475409" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Behind" probability="0.01639344262295082" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.06557377049180328" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Side" probability="0.03278688524590164" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Loose/Attack/At/Ahead" probability="0.01639344262295082" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.06557377049180328" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.01639344262295082" reward="0.0007897044561584667"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Me/Attack/At/Ahead" probability="0.29545454545454547" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Me/Attack/At/Side" probability="0.07954545454545454" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Me/Attack/At/Behind" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Ahead" probability="0.10227272727272728" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Side" probability="0.19318181818181818" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Behind" probability="0.03409090909090909" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.11363636363636363" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.06818181818181818" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Behind" probability="0.022727272727272728" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Ahead" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Side" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Behind" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.011363636363636364" reward="0.004214731205640975"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.16129032258064516" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.1935483870967742" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.06451612903225806" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.41935483870967744" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.03225806451612903" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.06451612903225806" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06451612903225806" reward="0.006653971453653911"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.02830188679245283" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Side" probability="0.009433962264150943" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.16037735849056603" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.04716981132075472" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.5471698113207547" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.02830188679245283" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Behind" probability="0.009433962264150943" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.02830188679245283" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.018867924528301886" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.009433962264150943" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.08490566037735849" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.009433962264150943" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.018867924528301886" reward="0.0021937411521905335"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.0136986301369863" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.07534246575342465" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.04794520547945205" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Behind" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.5821917808219178" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.03424657534246575" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0821917808219178" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0136986301369863" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0136986301369863" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.07534246575342465" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.00684931506849315" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.0136986301369863" reward="0.001858169057476081"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/At/Ahead" probability="0.05" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/At/Side" probability="0.05" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.15" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.25" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.05" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/At/Ahead" probability="0.05" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.05" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.1" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="MatchEnd" probability="0.05" reward="0.0007343701668066625"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.04838709677419355" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.005376344086021506" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.7580645161290323" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.03763440860215054" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.005376344086021506" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.021505376344086023" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.005376344086021506" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.010752688172043012" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.010752688172043012" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.06989247311827956" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.026881720430107527" reward="0.0018535140836800326"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.05" reward="0.0025579737164181477"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.15" reward="0.0025579737164181477"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.55" reward="0.0025579737164181477"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.15" reward="0.0025579737164181477"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="0.0025579737164181477"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.937984496124031" reward="-0.002898066874225032"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Side" probability="0.023255813953488372" reward="-0.002898066874225032"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.007751937984496124" reward="-0.002898066874225032"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Opponent/Attack/Far/Ahead" probability="0.007751937984496124" reward="-0.002898066874225032"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.007751937984496124" reward="-0.002898066874225032"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.015503875968992248" reward="-0.002898066874225032"/>
  <transition from="Teammate/Defence/At/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.4375" reward="-0.00029548165409778353"/>
  <transition from="Teammate/Defence/At/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.25" reward="-0.00029548165409778353"/>
  <transition from="Teammate/Defence/At/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.3125" reward="-0.00029548165409778353"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.41784037558685444" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.16901408450704225" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.2300469483568075" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Behind" probability="0.009389671361502348" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.1267605633802817" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.04225352112676056" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004694835680751174" reward="-0.0011311864831568324"/>
  <transition from="Teammate/Defence/At/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.2" reward="-0.0030457035641493608"/>
  <transition from="Teammate/Defence/At/Ahead" action="MarkOpponent" to="Me/Defence/At/Side" probability="0.1" reward="-0.0030457035641493608"/>
  <transition from="Teammate/Defence/At/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.1" reward="-0.0030457035641493608"/>
  <transition from="Teammate/Defence/At/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.3" reward="-0.0030457035641493608"/>
  <transition from="Teammate/Defence/At/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.2" reward="-0.0030457035641493608"/>
  <transition from="Teammate/Defence/At/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.0030457035641493608"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.5370370370370371" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Me/Defence/At/Side" probability="0.024691358024691357" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.043209876543209874" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.29012345679012347" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Behind" probability="0.006172839506172839" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.06790123456790123" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.024691358024691357" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.006172839506172839" reward="-0.002336524298773647"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.1282051282051282" reward="-0.001941284078072008"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.10256410256410256" reward="-0.001941284078072008"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.5641025641025641" reward="-0.001941284078072008"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.1282051282051282" reward="-0.001941284078072008"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.07692307692307693" reward="-0.001941284078072008"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.005763688760806916" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Side" probability="0.002881844380403458" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.002881844380403458" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.0345821325648415" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.008645533141210375" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Behind" probability="0.005763688760806916" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.5878962536023055" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.01440922190201729" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.29394812680115273" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.005763688760806916" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.008645533141210375" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.023054755043227664" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.005763688760806916" reward="-0.0040468862699762015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.03333333333333333" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.13333333333333333" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.5333333333333333" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.03333333333333333" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.13333333333333333" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.03333333333333333" reward="-0.001365417089306278"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.08620689655172414" reward="-0.0054486427257802485"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.8275862068965517" reward="-0.0054486427257802485"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.06896551724137931" reward="-0.0054486427257802485"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.017241379310344827" reward="-0.0054486427257802485"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.16279069767441862" reward="-0.004394321602506149"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.7674418604651163" reward="-0.004394321602506149"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.023255813953488372" reward="-0.004394321602506149"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.023255813953488372" reward="-0.004394321602506149"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.023255813953488372" reward="-0.004394321602506149"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.025442477876106196" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7964601769911505" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.007743362831858407" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0011061946902654867" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.06637168141592921" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07190265486725664" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0011061946902654867" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.014380530973451327" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0011061946902654867" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0055309734513274336" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.008849557522123894" reward="-0.0034384133247222027"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.1935483870967742" reward="-0.004061475832445443"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.03225806451612903" reward="-0.004061475832445443"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7419354838709677" reward="-0.004061475832445443"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.03225806451612903" reward="-0.004061475832445443"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.058823529411764705" reward="0.0012967490671421536"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.11764705882352941" reward="0.0012967490671421536"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.35294117647058826" reward="0.0012967490671421536"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.29411764705882354" reward="0.0012967490671421536"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.11764705882352941" reward="0.0012967490671421536"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.058823529411764705" reward="0.0012967490671421536"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="0.002143405835955324"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.1" reward="0.002143405835955324"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.65" reward="0.002143405835955324"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="0.002143405835955324"/>
  <transition from="Teammate/Defence/Mid/Behind" action="Support" to="Teammate/Defence/Far/Side" probability="0.05" reward="0.002143405835955324"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.024390243902439025" reward="-7.634646124772364e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.8414634146341463" reward="-7.634646124772364e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.024390243902439025" reward="-7.634646124772364e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.10975609756097561" reward="-7.634646124772364e-05"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.07142857142857142" reward="0.001846596013274557"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.8571428571428571" reward="0.001846596013274557"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.07142857142857142" reward="0.001846596013274557"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.028037383177570093" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.8177570093457944" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.03271028037383177" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.056074766355140186" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.009345794392523364" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.04205607476635514" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.014018691588785047" reward="0.002713745714012977"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0125" reward="0.0009453892198619848"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.9125" reward="0.0009453892198619848"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Side" probability="0.0125" reward="0.0009453892198619848"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0125" reward="0.0009453892198619848"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.0375" reward="0.0009453892198619848"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0125" reward="0.0009453892198619848"/>
  <transition from="Teammate/Defence/Far/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.07692307692307693" reward="0.0038699958683400255"/>
  <transition from="Teammate/Defence/Far/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.23076923076923078" reward="0.0038699958683400255"/>
  <transition from="Teammate/Defence/Far/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.38461538461538464" reward="0.0038699958683400255"/>
  <transition from="Teammate/Defence/Far/Side" action="Support" to="Teammate/Defence/Far/Behind" probability="0.15384615384615385" reward="0.0038699958683400255"/>
  <transition from="Teammate/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.07692307692307693" reward="0.0038699958683400255"/>
  <transition from="Teammate/Defence/Far/Side" action="Support" to="MatchEnd" probability="0.07692307692307693" reward="0.0038699958683400255"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.35714285714285715" reward="-0.0009197213233034752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.14285714285714285" reward="-0.0009197213233034752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.14285714285714285" reward="-0.0009197213233034752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.21428571428571427" reward="-0.0009197213233034752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.07142857142857142" reward="-0.0009197213233034752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.07142857142857142" reward="-0.0009197213233034752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.3888888888888889" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.05555555555555555" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.2777777777777778" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.1388888888888889" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.027777777777777776" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/Near/Behind" probability="0.027777777777777776" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.027777777777777776" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Intercept" to="MatchEnd" probability="0.05555555555555555" reward="-0.0010432358548870752"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Defence/At/Side" probability="0.003278688524590164" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.40327868852459015" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Side" probability="0.022950819672131147" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Behind" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.013114754098360656" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/At/Behind" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01639344262295082" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.003278688524590164" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.18032786885245902" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.1377049180327869" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.022950819672131147" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1180327868852459" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.019672131147540985" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.013114754098360656" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="MatchEnd" probability="0.006557377049180328" reward="-0.0008837733922610183"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.011111111111111112" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.4222222222222222" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Side" probability="0.05555555555555555" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Attack/At/Ahead" probability="0.005555555555555556" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.011111111111111112" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.011111111111111112" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.011111111111111112" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.005555555555555556" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.07777777777777778" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.2111111111111111" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Behind" probability="0.022222222222222223" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.022222222222222223" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.011111111111111112" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.005555555555555556" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.005555555555555556" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.011111111111111112" reward="-0.0017318955470244646"/>
  <transition from="Teammate/Midfield/At/Side" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.2" reward="-0.0019104197074823377"/>
  <transition from="Teammate/Midfield/At/Side" action="MarkOpponent" to="Me/Midfield/At/Side" probability="0.13333333333333333" reward="-0.0019104197074823377"/>
  <transition from="Teammate/Midfield/At/Side" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.0019104197074823377"/>
  <transition from="Teammate/Midfield/At/Side" action="MarkOpponent" to="Teammate/Midfield/At/Side" probability="0.2" reward="-0.0019104197074823377"/>
  <transition from="Teammate/Midfield/At/Side" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.2" reward="-0.0019104197074823377"/>
  <transition from="Teammate/Midfield/At/Side" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.2" reward="-0.0019104197074823377"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Me/Midfield/At/Ahead" probability="0.12" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Me/Midfield/At/Behind" probability="0.04" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Defence/At/Side" probability="0.04" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.04" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Midfield/At/Side" probability="0.12" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Midfield/At/Behind" probability="0.2" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.28" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Midfield/Near/Side" probability="0.04" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/At/Behind" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.12" reward="-0.002317370660959961"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.06593406593406594" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Behind" probability="0.005494505494505495" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.01098901098901099" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.01098901098901099" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.038461538461538464" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.005494505494505495" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.005494505494505495" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.16483516483516483" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.07142857142857142" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.005494505494505495" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.5274725274725275" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.02197802197802198" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.01098901098901099" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.027472527472527472" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.005494505494505495" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.01098901098901099" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.01098901098901099" reward="-0.003219202101696141"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.06405693950177936" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Side" probability="0.0071174377224199285" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.014234875444839857" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.010676156583629894" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.05338078291814947" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.0071174377224199285" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0035587188612099642" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Behind" probability="0.0035587188612099642" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.1103202846975089" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.03558718861209965" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Behind" probability="0.0035587188612099642" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.597864768683274" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.046263345195729534" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Behind" probability="0.0071174377224199285" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.02491103202846975" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Behind" probability="0.0035587188612099642" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0071174377224199285" reward="-0.003065447428639726"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.011214953271028037" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.011214953271028037" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.001869158878504673" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03925233644859813" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.001869158878504673" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.029906542056074768" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.009345794392523364" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.001869158878504673" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.003738317757009346" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4654205607476635" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.005607476635514018" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.001869158878504673" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.40373831775700936" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.001869158878504673" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.007476635514018692" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.003738317757009346" reward="-0.004031565524757164"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.037037037037037035" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Side" probability="0.018518518518518517" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.018518518518518517" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.018518518518518517" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Side" probability="0.05555555555555555" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.7037037037037037" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.037037037037037035" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="-0.003862788500790935"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.058823529411764705" reward="-0.004302053225488905"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.029411764705882353" reward="-0.004302053225488905"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.5" reward="-0.004302053225488905"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.17647058823529413" reward="-0.004302053225488905"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.20588235294117646" reward="-0.004302053225488905"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="MatchEnd" probability="0.029411764705882353" reward="-0.004302053225488905"/>
  <transition from="Teammate/Midfield/Near/Behind" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.18181818181818182" reward="-0.0028877867444291826"/>
  <transition from="Teammate/Midfield/Near/Behind" action="Support" to="Teammate/Midfield/Near/Side" probability="0.2727272727272727" reward="-0.0028877867444291826"/>
  <transition from="Teammate/Midfield/Near/Behind" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.18181818181818182" reward="-0.0028877867444291826"/>
  <transition from="Teammate/Midfield/Near/Behind" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.18181818181818182" reward="-0.0028877867444291826"/>
  <transition from="Teammate/Midfield/Near/Behind" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.09090909090909091" reward="-0.0028877867444291826"/>
  <transition from="Teammate/Midfield/Near/Behind" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.09090909090909091" reward="-0.0028877867444291826"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.001358695652173913" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.001358695652173913" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.004076086956521739" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.059782608695652176" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.001358695652173913" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.15217391304347827" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6820652173913043" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.012228260869565218" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.07201086956521739" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.001358695652173913" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.005434782608695652" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.001358695652173913" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.005434782608695652" reward="-0.004805573854115142"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.011235955056179775" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.07865168539325842" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.21348314606741572" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6067415730337079" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.06741573033707865" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.011235955056179775" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.011235955056179775" reward="-0.005592495205671727"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0028169014084507044" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.005633802816901409" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.02535211267605634" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.011267605633802818" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8394366197183099" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.005633802816901409" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.10140845070422536" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.008450704225352112" reward="-0.005136007709165312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.022222222222222223" reward="-0.0047187717819945655"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.044444444444444446" reward="-0.0047187717819945655"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.13333333333333333" reward="-0.0047187717819945655"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7555555555555555" reward="-0.0047187717819945655"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.044444444444444446" reward="-0.0047187717819945655"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.5263157894736842" reward="0.0014399459089670496"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.3157894736842105" reward="0.0014399459089670496"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.10526315789473684" reward="0.0014399459089670496"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.05263157894736842" reward="0.0014399459089670496"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.004901960784313725" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.014705882352941176" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.04411764705882353" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.8872549019607843" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Side" probability="0.004901960784313725" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.03431372549019608" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.00980392156862745" reward="-0.0011554075100199308"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.043478260869565216" reward="-0.002154135625300215"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.08695652173913043" reward="-0.002154135625300215"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.8695652173913043" reward="-0.002154135625300215"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.051587301587301584" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.007936507936507936" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.007936507936507936" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8928571428571429" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.007936507936507936" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Behind" probability="0.003968253968253968" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.023809523809523808" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.003968253968253968" reward="-0.0037786220852347664"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Attack/Far/Ahead" probability="0.008547008547008548" reward="-0.0018023425071213778"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.07692307692307693" reward="-0.0018023425071213778"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06837606837606838" reward="-0.0018023425071213778"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.7948717948717948" reward="-0.0018023425071213778"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.05128205128205128" reward="-0.0018023425071213778"/>
  <transition from="Teammate/Midfield/Far/Behind" action="Support" to="Teammate/Midfield/Far/Behind" probability="0.9" reward="-0.0038970290400138683"/>
  <transition from="Teammate/Midfield/Far/Behind" action="Support" to="MatchEnd" probability="0.1" reward="-0.0038970290400138683"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.5103448275862069" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Side" probability="0.05517241379310345" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.13793103448275862" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.034482758620689655" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.13793103448275862" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06206896551724138" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.013793103448275862" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.006896551724137931" reward="0.05060334920783267"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.13333333333333333" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Side" probability="0.06666666666666667" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.06666666666666667" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.3333333333333333" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.2" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.13333333333333333" reward="-0.008550896313742519"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.15463917525773196" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.17010309278350516" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.23711340206185566" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.005154639175257732" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.005154639175257732" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.15979381443298968" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.005154639175257732" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.21649484536082475" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.005154639175257732" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.020618556701030927" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.005154639175257732" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.015463917525773196" reward="0.045880737927644924"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.20048309178743962" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Side" probability="0.0024154589371980675" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.1473429951690821" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.007246376811594203" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.24879227053140096" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.0024154589371980675" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.0024154589371980675" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.09178743961352658" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.26570048309178745" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.012077294685990338" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.014492753623188406" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.0024154589371980675" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0024154589371980675" reward="0.04743519003645833"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.14285714285714285" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.14285714285714285" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.047619047619047616" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3333333333333333" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.047619047619047616" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.14285714285714285" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.14285714285714285" reward="0.043036027460219596"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Me/Attack/At/Ahead" probability="0.043478260869565216" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Ahead" probability="0.08695652173913043" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Side" probability="0.043478260869565216" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.34782608695652173" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.17391304347826086" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.08695652173913043" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.21739130434782608" reward="0.04341703815677671"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.041666666666666664" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.125" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.08333333333333333" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.041666666666666664" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.4583333333333333" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.20833333333333334" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.041666666666666664" reward="-0.001611754260390054"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.03934426229508197" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.003278688524590164" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.3344262295081967" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.006557377049180328" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.009836065573770493" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.11475409836065574" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.46229508196721314" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.006557377049180328" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.009836065573770493" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.003278688524590164" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.009836065573770493" reward="0.026702844072013412"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.4" reward="0.029872284516950294"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.05" reward="0.029872284516950294"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.2" reward="0.029872284516950294"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.25" reward="0.029872284516950294"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.1" reward="0.029872284516950294"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.041666666666666664" reward="0.029069025220936472"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5" reward="0.029069025220936472"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.041666666666666664" reward="0.029069025220936472"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.08333333333333333" reward="0.029069025220936472"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2916666666666667" reward="0.029069025220936472"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.041666666666666664" reward="0.029069025220936472"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.01818181818181818" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.2909090909090909" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.01818181818181818" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.12727272727272726" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.509090909090909" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.01818181818181818" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.01818181818181818" reward="0.021915056229172607"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.06666666666666667" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.2" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.26666666666666666" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.13333333333333333" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.06666666666666667" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.06666666666666667" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.06666666666666667" reward="-0.0023600620796055305"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.18867924528301888" reward="0.013359573627435029"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.05660377358490566" reward="0.013359573627435029"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.6226415094339622" reward="0.013359573627435029"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.018867924528301886" reward="0.013359573627435029"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.03773584905660377" reward="0.013359573627435029"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.07547169811320754" reward="0.013359573627435029"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.14285714285714285" reward="0.00040226686228759595"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.07142857142857142" reward="0.00040226686228759595"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.42857142857142855" reward="0.00040226686228759595"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="0.00040226686228759595"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.14285714285714285" reward="0.00040226686228759595"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.07142857142857142" reward="0.00040226686228759595"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.010869565217391304" reward="0.023750994635629"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.3804347826086957" reward="0.023750994635629"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.5543478260869565" reward="0.023750994635629"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.021739130434782608" reward="0.023750994635629"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.010869565217391304" reward="0.023750994635629"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.021739130434782608" reward="0.023750994635629"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4666666666666667" reward="0.03550995533946048"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.13333333333333333" reward="0.03550995533946048"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.26666666666666666" reward="0.03550995533946048"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.13333333333333333" reward="0.03550995533946048"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.09090909090909091" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03636363636363636" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.01818181818181818" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.03636363636363636" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.21818181818181817" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Behind" probability="0.01818181818181818" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.05454545454545454" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12727272727272726" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.01818181818181818" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.01818181818181818" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.03636363636363636" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.01818181818181818" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05454545454545454" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.01818181818181818" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.03636363636363636" reward="0.023376977297662544"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1724137931034483" reward="0.017892948811393295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.6896551724137931" reward="0.017892948811393295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.034482758620689655" reward="0.017892948811393295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.10344827586206896" reward="0.017892948811393295"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.417910447761194" reward="0.026046848451658954"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.014925373134328358" reward="0.026046848451658954"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.007462686567164179" reward="0.026046848451658954"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.007462686567164179" reward="0.026046848451658954"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.5447761194029851" reward="0.026046848451658954"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.007462686567164179" reward="0.026046848451658954"/>
</coulomb-mdp>
