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
  <state name="Loose/Midfield/Mid/Behind"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6756756756756757" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.009009009009009009" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.05855855855855856" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.0045045045045045045" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.04954954954954955" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.17117117117117117" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.0045045045045045045" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.02702702702702703" reward="0.001144118199984156"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.6829268292682927" reward="-0.005313844014199681"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.024390243902439025" reward="-0.005313844014199681"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.04878048780487805" reward="-0.005313844014199681"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.21951219512195122" reward="-0.005313844014199681"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="MatchEnd" probability="0.024390243902439025" reward="-0.005313844014199681"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7283236994219653" reward="-0.0004699621268649638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.017341040462427744" reward="-0.0004699621268649638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.046242774566473986" reward="-0.0004699621268649638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.028901734104046242" reward="-0.0004699621268649638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.005780346820809248" reward="-0.0004699621268649638"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.17341040462427745" reward="-0.0004699621268649638"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8075313807531381" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.006276150627615063" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.02615062761506276" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0020920502092050207" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.030334728033472803" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0031380753138075313" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.11297071129707113" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Side" probability="0.0010460251046025104" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.010460251046025104" reward="-0.0009722549286756106"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7878787878787878" reward="-0.002961384102207899"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.030303030303030304" reward="-0.002961384102207899"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.12121212121212122" reward="-0.002961384102207899"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.015151515151515152" reward="-0.002961384102207899"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.045454545454545456" reward="-0.002961384102207899"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7333333333333333" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.016666666666666666" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.05" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Side" probability="0.016666666666666666" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.016666666666666666" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.05" reward="-0.0023243187828409367"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.05" reward="-0.0023243187828409367"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.018018018018018018" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.009009009009009009" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7747747747747747" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.009009009009009009" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.009009009009009009" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.02702702702702703" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.009009009009009009" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.12612612612612611" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.018018018018018018" reward="-0.0003118641767116629"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.01020408163265306" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.02040816326530612" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.6938775510204082" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.030612244897959183" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.01020408163265306" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.05102040816326531" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.15306122448979592" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.01020408163265306" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.02040816326530612" reward="-0.00025435766876434374"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.029411764705882353" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.022058823529411766" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6617647058823529" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Side" probability="0.007352941176470588" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.022058823529411766" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.007352941176470588" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.07352941176470588" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.04411764705882353" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.1323529411764706" reward="-0.0014185030689067694"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.012195121951219513" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.04878048780487805" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7317073170731707" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.012195121951219513" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Side" probability="0.012195121951219513" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.012195121951219513" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.04878048780487805" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.036585365853658534" reward="0.0009000098381138719"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.08536585365853659" reward="0.0009000098381138719"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.2222222222222222" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.3333333333333333" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.1111111111111111" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.1111111111111111" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.1111111111111111" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.05555555555555555" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="MatchEnd" probability="0.05555555555555555" reward="0.004624259714913929"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.05263157894736842" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.02631578947368421" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3157894736842105" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.02631578947368421" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2894736842105263" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02631578947368421" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.21052631578947367" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.02631578947368421" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.02631578947368421" reward="0.006364594986405378"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.2" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.1" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.1" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.1" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="0.000869644578128352"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.0390625" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6484375" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.0078125" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.0546875" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.046875" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.0078125" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1328125" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0078125" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0546875" reward="0.0010664605994275022"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.028368794326241134" reward="-0.00047222788359683706"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.900709219858156" reward="-0.00047222788359683706"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Side" probability="0.0070921985815602835" reward="-0.00047222788359683706"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0425531914893617" reward="-0.00047222788359683706"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.02127659574468085" reward="-0.00047222788359683706"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.21621621621621623" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Side" probability="0.013513513513513514" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.12162162162162163" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.10810810810810811" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.14864864864864866" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.17567567567567569" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.013513513513513514" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.013513513513513514" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.02702702702702703" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.013513513513513514" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.013513513513513514" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.02702702702702703" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Side" probability="0.013513513513513514" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.04054054054054054" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Side" probability="0.02702702702702703" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="MatchEnd" probability="0.02702702702702703" reward="-0.0033401113097857225"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.26666666666666666" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.23333333333333334" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.13333333333333333" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.03333333333333333" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.1" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.06666666666666667" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.03333333333333333" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.03333333333333333" reward="-0.0036216663349225935"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.03773584905660377" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.11320754716981132" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.05660377358490566" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.49056603773584906" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.05660377358490566" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.11320754716981132" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.018867924528301886" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.018867924528301886" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.018867924528301886" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.03773584905660377" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.018867924528301886" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.018867924528301886" reward="-0.0003678448799492986"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.05555555555555555" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.05555555555555555" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5555555555555556" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.1111111111111111" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.05555555555555555" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.05555555555555555" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.05555555555555555" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.05555555555555555" reward="-0.006764195591629709"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.006756756756756757" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.02702702702702703" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.006756756756756757" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.36486486486486486" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.08783783783783784" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.32432432432432434" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.02027027027027027" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.033783783783783786" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.033783783783783786" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Side" probability="0.013513513513513514" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.02702702702702703" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.05405405405405406" reward="-0.0027385286654050293"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.4418604651162791" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.06976744186046512" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.3953488372093023" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.023255813953488372" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.023255813953488372" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.023255813953488372" reward="-0.0003733588070008432"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.25806451612903225" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.16129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22580645161290322" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.1774193548387097" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.016129032258064516" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.06451612903225806" reward="-0.002511130404135882"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.043478260869565216" reward="-0.0020996946352263195"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.855072463768116" reward="-0.0020996946352263195"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.028985507246376812" reward="-0.0020996946352263195"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.014492753623188406" reward="-0.0020996946352263195"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.057971014492753624" reward="-0.0020996946352263195"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.11764705882352941" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.011764705882352941" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.7294117647058823" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.023529411764705882" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.011764705882352941" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.023529411764705882" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.03529411764705882" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.047058823529411764" reward="-0.0013737617754874957"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.011986301369863013" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0017123287671232876" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8304794520547946" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.003424657534246575" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0008561643835616438" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.03424657534246575" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.0008561643835616438" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0008561643835616438" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04280821917808219" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.003424657534246575" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0025684931506849314" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.0008561643835616438" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.029965753424657533" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0017123287671232876" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.03424657534246575" reward="4.4916428401790044e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.03260869565217391" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.875" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.03804347826086957" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.010869565217391304" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.005434782608695652" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.02717391304347826" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.010869565217391304" reward="-0.00044320938739146994"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.022727272727272728" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.022727272727272728" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.5909090909090909" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.13636363636363635" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.022727272727272728" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.045454545454545456" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Far/Behind" probability="0.022727272727272728" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Opponent/Defence/Mid/Side" probability="0.022727272727272728" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.045454545454545456" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.06818181818181818" reward="-0.00439093678432654"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.10526315789473684" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.631578947368421" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.004048582995951417" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.008097165991902834" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.15384615384615385" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.02834008097165992" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.06882591093117409" reward="0.001786310407549766"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="-0.004644382969698989"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.6" reward="-0.004644382969698989"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.05" reward="-0.004644382969698989"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.15" reward="-0.004644382969698989"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.05" reward="-0.004644382969698989"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.05" reward="-0.004644382969698989"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03529411764705882" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.8117647058823529" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.023529411764705882" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03529411764705882" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.058823529411764705" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.023529411764705882" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.011764705882352941" reward="0.00024643754733521145"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="-0.0006467976292897947"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.65" reward="-0.0006467976292897947"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.15" reward="-0.0006467976292897947"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.05" reward="-0.0006467976292897947"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.05" reward="-0.0006467976292897947"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.09090909090909091" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.36363636363636365" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.18181818181818182" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.00949501376551311"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.1" reward="0.007252225100110331"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.1" reward="0.007252225100110331"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.3" reward="0.007252225100110331"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2" reward="0.007252225100110331"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.2" reward="0.007252225100110331"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.1" reward="0.007252225100110331"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.1" reward="-0.002147739592364303"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.002147739592364303"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.7" reward="-0.002147739592364303"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.1" reward="-0.002147739592364303"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02040816326530612" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.02040816326530612" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3877551020408163" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.08163265306122448" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.32653061224489793" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.05102040816326531" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01020408163265306" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.04081632653061224" reward="0.0003919268307501255"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.043478260869565216" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.043478260869565216" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2608695652173913" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.043478260869565216" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.30434782608695654" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.21739130434782608" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.043478260869565216" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Behind" probability="0.043478260869565216" reward="0.004813262246663547"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.023255813953488372" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.023255813953488372" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.813953488372093" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.023255813953488372" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.046511627906976744" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.023255813953488372" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.046511627906976744" reward="0.00020498051361250854"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.007936507936507936" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.015873015873015872" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.10317460317460317" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.06349206349206349" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.626984126984127" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.007936507936507936" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.007936507936507936" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.06349206349206349" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.10317460317460317" reward="-0.0009428212700447038"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0026666666666666666" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0017777777777777779" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.015111111111111112" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0071111111111111115" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8604444444444445" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0017777777777777779" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03911111111111111" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0026666666666666666" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0008888888888888889" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.04533333333333334" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0008888888888888889" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.022222222222222223" reward="0.0005183764092513202"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.044444444444444446" reward="-0.00034814090608485904"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.022222222222222223" reward="-0.00034814090608485904"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8444444444444444" reward="-0.00034814090608485904"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.022222222222222223" reward="-0.00034814090608485904"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.00034814090608485904"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.04" reward="-0.002044555318983835"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.88" reward="-0.002044555318983835"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.04" reward="-0.002044555318983835"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.04" reward="-0.002044555318983835"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.05" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0875" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.05" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1375" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.5625" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.0875" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.025" reward="0.0023830696345225615"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.004048582995951417" reward="0.00019813066556624163"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04048582995951417" reward="0.00019813066556624163"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8421052631578947" reward="0.00019813066556624163"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.004048582995951417" reward="0.00019813066556624163"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.06882591093117409" reward="0.00019813066556624163"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.008097165991902834" reward="0.00019813066556624163"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.032388663967611336" reward="0.00019813066556624163"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.09090909090909091" reward="-0.007738911472535306"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.09090909090909091" reward="-0.007738911472535306"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.18181818181818182" reward="-0.007738911472535306"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.36363636363636365" reward="-0.007738911472535306"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.09090909090909091" reward="-0.007738911472535306"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.09090909090909091" reward="-0.007738911472535306"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="-0.007738911472535306"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.38461538461538464" reward="-0.003911049163082139"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.11538461538461539" reward="-0.003911049163082139"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.19230769230769232" reward="-0.003911049163082139"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.15384615384615385" reward="-0.003911049163082139"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.11538461538461539" reward="-0.003911049163082139"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.038461538461538464" reward="-0.003911049163082139"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.2777777777777778" reward="-0.004547689546061002"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2222222222222222" reward="-0.004547689546061002"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.004547689546061002"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.25" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.011363636363636364" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.03409090909090909" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.022727272727272728" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.011363636363636364" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.045454545454545456" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.26136363636363635" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.022727272727272728" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.125" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.056818181818181816" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.011363636363636364" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.022727272727272728" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.125" reward="0.03830801288472772"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.2222222222222222" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.05555555555555555" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.1111111111111111" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.16666666666666666" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.05555555555555555" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.1111111111111111" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.1111111111111111" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.05555555555555555" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="MatchEnd" probability="0.1111111111111111" reward="-0.005241649761731496"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.1079136690647482" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03597122302158273" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.007194244604316547" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.050359712230215826" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.03597122302158273" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.04316546762589928" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.02158273381294964" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.4244604316546763" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.02158273381294964" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.02158273381294964" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07913669064748201" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.007194244604316547" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03597122302158273" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.007194244604316547" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.007194244604316547" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.09352517985611511" reward="0.009125043276582782"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.09375" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.15625" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.0625" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.03125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="MatchEnd" probability="0.125" reward="-0.008341841017395778"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.08333333333333333" reward="-0.014176728109059698"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.08333333333333333" reward="-0.014176728109059698"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.25" reward="-0.014176728109059698"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.5" reward="-0.014176728109059698"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="MatchEnd" probability="0.08333333333333333" reward="-0.014176728109059698"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.017543859649122806" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.07017543859649122" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.017543859649122806" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.03508771929824561" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.017543859649122806" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12280701754385964" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.017543859649122806" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.3684210526315789" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.05263157894736842" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.017543859649122806" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.2631578947368421" reward="0.034683260846409616"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.015151515151515152" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.015151515151515152" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Side" probability="0.015151515151515152" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.06060606060606061" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.24242424242424243" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.015151515151515152" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.3333333333333333" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.06060606060606061" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.015151515151515152" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.030303030303030304" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.15151515151515152" reward="0.007308180419659832"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.039473684210526314" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.013157894736842105" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.013157894736842105" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06578947368421052" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.4473684210526316" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.06578947368421052" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.039473684210526314" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Side" probability="0.013157894736842105" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.013157894736842105" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.013157894736842105" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.013157894736842105" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.2631578947368421" reward="0.013430570064810944"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Me/Attack/At/Ahead" probability="0.1" reward="-0.003964735978295499"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Side" probability="0.1" reward="-0.003964735978295499"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.1" reward="-0.003964735978295499"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.5" reward="-0.003964735978295499"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.2" reward="-0.003964735978295499"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.037037037037037035" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.037037037037037035" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.037037037037037035" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2962962962962963" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.07407407407407407" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.14814814814814814" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.037037037037037035" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.3333333333333333" reward="0.03416090299322855"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08" reward="-0.0013070374848898811"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.52" reward="-0.0013070374848898811"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.08" reward="-0.0013070374848898811"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.16" reward="-0.0013070374848898811"/>
  <transition from="Loose/Attack/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.16" reward="-0.0013070374848898811"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4583333333333333" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.10416666666666667" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.03125" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.07291666666666667" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.020833333333333332" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.15625" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.041666666666666664" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.11458333333333333" reward="0.0004415501295227463"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.3076923076923077" reward="0.0006509673970064156"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.46153846153846156" reward="0.0006509673970064156"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.07692307692307693" reward="0.0006509673970064156"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.0006509673970064156"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.07692307692307693" reward="0.0006509673970064156"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.28346456692913385" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.007874015748031496" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.007874015748031496" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.3228346456692913" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.007874015748031496" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.29133858267716534" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.007874015748031496" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.015748031496062992" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.05511811023622047" reward="0.0024214160750106128"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.03676470588235294" reward="0.0016045053615660917"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.08088235294117647" reward="0.0016045053615660917"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6911764705882353" reward="0.0016045053615660917"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.029411764705882353" reward="0.0016045053615660917"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.16176470588235295" reward="0.0016045053615660917"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0043859649122807015" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.06578947368421052" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.0021929824561403508" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.07675438596491228" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6162280701754386" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.006578947368421052" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.02412280701754386" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0021929824561403508" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.015350877192982455" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.18640350877192982" reward="0.005445575300781659"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02127659574468085" reward="-0.0014500123457566014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.07446808510638298" reward="-0.0014500123457566014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7127659574468085" reward="-0.0014500123457566014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.06382978723404255" reward="-0.0014500123457566014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.010638297872340425" reward="-0.0014500123457566014"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.11702127659574468" reward="-0.0014500123457566014"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.05714285714285714" reward="0.0013752537004875162"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.14285714285714285" reward="0.0013752537004875162"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.4" reward="0.0013752537004875162"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.11428571428571428" reward="0.0013752537004875162"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.2857142857142857" reward="0.0013752537004875162"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.046511627906976744" reward="0.01151639192688292"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.5348837209302325" reward="0.01151639192688292"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.046511627906976744" reward="0.01151639192688292"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.06976744186046512" reward="0.01151639192688292"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.023255813953488372" reward="0.01151639192688292"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="MatchEnd" probability="0.27906976744186046" reward="0.01151639192688292"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.9333333333333333" reward="-0.002834535749013951"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="MatchEnd" probability="0.06666666666666667" reward="-0.002834535749013951"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.07142857142857142" reward="-0.005890832299475393"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.07142857142857142" reward="-0.005890832299475393"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Side" probability="0.14285714285714285" reward="-0.005890832299475393"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.6428571428571429" reward="-0.005890832299475393"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="MatchEnd" probability="0.07142857142857142" reward="-0.005890832299475393"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.00558659217877095" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.05027932960893855" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.00558659217877095" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0223463687150838" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.027932960893854747" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.7597765363128491" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.0111731843575419" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0335195530726257" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="MatchEnd" probability="0.08379888268156424" reward="-0.0014668521689908526"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.10526315789473684" reward="-0.009048431154659592"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.10526315789473684" reward="-0.009048431154659592"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.10526315789473684" reward="-0.009048431154659592"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.5789473684210527" reward="-0.009048431154659592"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.05263157894736842" reward="-0.009048431154659592"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="MatchEnd" probability="0.05263157894736842" reward="-0.009048431154659592"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.3191489361702128" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0425531914893617" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.02127659574468085" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.06382978723404255" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.0425531914893617" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.02127659574468085" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.02127659574468085" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2127659574468085" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0425531914893617" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06382978723404255" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.02127659574468085" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.02127659574468085" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.10638297872340426" reward="0.0030707406915737204"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.13333333333333333" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.06666666666666667" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.13333333333333333" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.2" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.13333333333333333" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="MatchEnd" probability="0.06666666666666667" reward="-0.011629709482941786"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.017391304347826087" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.034782608695652174" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.008695652173913044" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.008695652173913044" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.008695652173913044" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.043478260869565216" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.017391304347826087" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.008695652173913044" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.017391304347826087" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.017391304347826087" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.02608695652173913" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.008695652173913044" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.017391304347826087" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.09565217391304348" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.043478260869565216" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3565217391304348" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02608695652173913" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.017391304347826087" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1565217391304348" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.06956521739130435" reward="0.007296459696012737"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.1" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.1" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.2" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.3" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.1" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="MatchEnd" probability="0.1" reward="0.0038498616242250705"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.10344827586206896" reward="0.003117019408583229"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.034482758620689655" reward="0.003117019408583229"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.3448275862068966" reward="0.003117019408583229"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.13793103448275862" reward="0.003117019408583229"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.3448275862068966" reward="0.003117019408583229"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.034482758620689655" reward="0.003117019408583229"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.037037037037037035" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.037037037037037035" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2222222222222222" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.2962962962962963" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.037037037037037035" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.18518518518518517" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.037037037037037035" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="MatchEnd" probability="0.14814814814814814" reward="0.0007044968070915981"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.03333333333333333" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.03333333333333333" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06666666666666667" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.03333333333333333" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4666666666666667" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.16666666666666666" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.13333333333333333" reward="0.0017373264988872518"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.0070921985815602835" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.09219858156028368" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.0070921985815602835" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.02127659574468085" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.014184397163120567" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.0070921985815602835" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.014184397163120567" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.0070921985815602835" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.04964539007092199" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.0070921985815602835" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.48936170212765956" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.16312056737588654" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.0070921985815602835" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.11347517730496454" reward="0.004290548502709828"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.11447811447811448" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.010101010101010102" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.010101010101010102" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.006734006734006734" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.010101010101010102" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.08080808080808081" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.020202020202020204" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.4377104377104377" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.21548821548821548" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.003367003367003367" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.06734006734006734" reward="0.0033058168875847015"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.11475409836065574" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/At/Side" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Behind" probability="0.01639344262295082" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5081967213114754" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.09836065573770492" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.08196721311475409" reward="-0.001082642753892301"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.03333333333333333" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06666666666666667" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.03333333333333333" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4666666666666667" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.06666666666666667" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.1" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="MatchEnd" probability="0.2" reward="0.013847534421165233"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07692307692307693" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.15384615384615385" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.23076923076923078" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.15384615384615385" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.15384615384615385" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.15384615384615385" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Mid/Behind" action="GotoBall" to="MatchEnd" probability="0.07692307692307693" reward="0.01982191996976129"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.03553299492385787" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.07614213197969544" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.01015228426395939" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.10152284263959391" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.49238578680203043" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.005076142131979695" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.02030456852791878" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.22842639593908629" reward="0.001133231136626503"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.011494252873563218" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.08045977011494253" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.034482758620689655" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08045977011494253" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.5402298850574713" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.06896551724137931" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.1839080459770115" reward="-0.002989892360622136"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.09090909090909091" reward="-0.0118814810971697"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.09090909090909091" reward="-0.0118814810971697"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.0118814810971697"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.6363636363636364" reward="-0.0118814810971697"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.09090909090909091" reward="-0.0118814810971697"/>
</coulomb-mdp>
