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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6735537190082644" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.012396694214876033" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.05785123966942149" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.05785123966942149" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.008264462809917356" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.17768595041322313" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.008264462809917356" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Behind" probability="0.004132231404958678" reward="0.0015592883749220908"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.76" reward="0.0038261894050756183"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.12" reward="0.0038261894050756183"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.08" reward="0.0038261894050756183"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Side" probability="0.04" reward="0.0038261894050756183"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6856540084388185" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.023206751054852322" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.04219409282700422" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.008438818565400843" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.052742616033755275" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.004219409282700422" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.004219409282700422" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.17721518987341772" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.002109704641350211" reward="-0.0006559286753358301"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7058823529411765" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.003676470588235294" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.014705882352941176" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.003676470588235294" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.058823529411764705" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.007352941176470588" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.1948529411764706" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.003676470588235294" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.007352941176470588" reward="-0.0018215538310224595"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7419354838709677" reward="-0.0035725748162120105"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.06451612903225806" reward="-0.0035725748162120105"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Side" probability="0.03225806451612903" reward="-0.0035725748162120105"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.12903225806451613" reward="-0.0035725748162120105"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.03225806451612903" reward="-0.0035725748162120105"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7450980392156863" reward="-0.002522481665227449"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.0196078431372549" reward="-0.002522481665227449"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.0196078431372549" reward="-0.002522481665227449"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Side" probability="0.0196078431372549" reward="-0.002522481665227449"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.0784313725490196" reward="-0.002522481665227449"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.11764705882352941" reward="-0.002522481665227449"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.6" reward="0.0014664393139962382"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.1" reward="0.0014664393139962382"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.3" reward="0.0014664393139962382"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.016666666666666666" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.011111111111111112" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7388888888888889" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.005555555555555556" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.03888888888888889" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.011111111111111112" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.022222222222222223" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.15" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.005555555555555556" reward="0.0006697426606263061"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.038834951456310676" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.02912621359223301" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7233009708737864" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.024271844660194174" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.014563106796116505" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.0048543689320388345" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.10194174757281553" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Side" probability="0.0048543689320388345" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.05339805825242718" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.0048543689320388345" reward="0.00024031745475513138"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.02040816326530612" reward="0.00045516906190071785"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.061224489795918366" reward="0.00045516906190071785"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7755102040816326" reward="0.00045516906190071785"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.061224489795918366" reward="0.00045516906190071785"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.04081632653061224" reward="0.00045516906190071785"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.04081632653061224" reward="0.00045516906190071785"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.19047619047619047" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.19047619047619047" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.09523809523809523" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.09523809523809523" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.23809523809523808" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.047619047619047616" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.047619047619047616" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.047619047619047616" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.047619047619047616" reward="-0.005808605818295072"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.03125" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.03125" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.015625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.390625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.125" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.015625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.046875" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.015625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.015625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.171875" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.046875" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.015625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.015625" reward="0.00026751889962156925"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.06201550387596899" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6046511627906976" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.007751937984496124" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.007751937984496124" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09302325581395349" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.007751937984496124" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.21705426356589147" reward="0.0016737000381253902"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.9" reward="0.0006208213282693128"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05" reward="0.0006208213282693128"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.05" reward="0.0006208213282693128"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.3404255319148936" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.02127659574468085" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.3617021276595745" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.0851063829787234" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.06382978723404255" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.06382978723404255" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.02127659574468085" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.02127659574468085" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.02127659574468085" reward="2.2961644133694333e-05"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.047619047619047616" reward="-0.0003713581232305622"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.6190476190476191" reward="-0.0003713581232305622"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.19047619047619047" reward="-0.0003713581232305622"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.047619047619047616" reward="-0.0003713581232305622"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.047619047619047616" reward="-0.0003713581232305622"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.047619047619047616" reward="-0.0003713581232305622"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.00023912046189234154"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="-0.00023912046189234154"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.08333333333333333" reward="-0.00023912046189234154"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.08333333333333333" reward="-0.00023912046189234154"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.16666666666666666" reward="-0.00023912046189234154"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.08333333333333333" reward="-0.00023912046189234154"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.03260869565217391" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4673913043478261" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.06521739130434782" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3695652173913043" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.010869565217391304" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03260869565217391" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.021739130434782608" reward="0.00025390764295346184"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.011627906976744186" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.01937984496124031" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.015503875968992248" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Behind" probability="0.007751937984496124" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.42248062015503873" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.07751937984496124" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Behind" probability="0.003875968992248062" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.3178294573643411" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.011627906976744186" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Behind" probability="0.007751937984496124" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.015503875968992248" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.01937984496124031" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.011627906976744186" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.003875968992248062" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.03875968992248062" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.003875968992248062" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.003875968992248062" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.007751937984496124" reward="0.004840813170437265"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.030303030303030304" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.36363636363636365" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.19696969696969696" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.015151515151515152" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22727272727272727" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.10606060606060606" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.015151515151515152" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.015151515151515152" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Opponent/Defence/Near/Side" probability="0.015151515151515152" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.015151515151515152" reward="-0.0003777328179294079"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.2" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.2" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.1" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.1" reward="-0.001550106858607752"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.15625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.71875" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Behind" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.015625" reward="-0.0008592252708505431"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.004464285714285714" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.21205357142857142" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.017857142857142856" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.002232142857142857" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6316964285714286" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.008928571428571428" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Behind" probability="0.004464285714285714" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.024553571428571428" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.011160714285714286" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.022321428571428572" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.002232142857142857" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.002232142857142857" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.03571428571428571" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Side" probability="0.002232142857142857" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.004464285714285714" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.008928571428571428" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.002232142857142857" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.002232142857142857" reward="0.00017853689734340848"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0196078431372549" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.004901960784313725" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8431372549019608" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0196078431372549" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.024509803921568627" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06372549019607843" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0196078431372549" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.004901960784313725" reward="-0.0026453907945544522"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.03636363636363636" reward="-0.001992441498873361"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8181818181818182" reward="-0.001992441498873361"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.05454545454545454" reward="-0.001992441498873361"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.03636363636363636" reward="-0.001992441498873361"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.03636363636363636" reward="-0.001992441498873361"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.01818181818181818" reward="-0.001992441498873361"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.02564102564102564" reward="0.00013478689290491222"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.6923076923076923" reward="0.00013478689290491222"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.1794871794871795" reward="0.00013478689290491222"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.00013478689290491222"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.02564102564102564" reward="0.00013478689290491222"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.07407407407407407" reward="-0.0020251858339770867"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.7407407407407407" reward="-0.0020251858339770867"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.018518518518518517" reward="-0.0020251858339770867"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.018518518518518517" reward="-0.0020251858339770867"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.07407407407407407" reward="-0.0020251858339770867"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.07407407407407407" reward="-0.0020251858339770867"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.15384615384615385" reward="-0.004184207044013598"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.6153846153846154" reward="-0.004184207044013598"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.15384615384615385" reward="-0.004184207044013598"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.038461538461538464" reward="-0.004184207044013598"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.038461538461538464" reward="-0.004184207044013598"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.00411522633744856" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.037037037037037035" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6995884773662552" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.00411522633744856" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.00411522633744856" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.15637860082304528" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.09465020576131687" reward="0.0024895383195960605"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0625" reward="0.0012412585885397712"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.8125" reward="0.0012412585885397712"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.0625" reward="0.0012412585885397712"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0625" reward="0.0012412585885397712"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.18181818181818182" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.030303030303030304" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.21212121212121213" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2727272727272727" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.030303030303030304" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.06060606060606061" reward="-0.0009116463839911479"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.047619047619047616" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.09523809523809523" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.23809523809523808" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.14285714285714285" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.38095238095238093" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Opponent/Midfield/At/Side" probability="0.047619047619047616" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/Near/Behind" probability="0.047619047619047616" reward="-0.0016536515513325373"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.0078125" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.015625" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.0234375" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.0078125" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.0078125" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.0234375" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.015625" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0859375" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.0625" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.484375" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.046875" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.0078125" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1015625" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.015625" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0859375" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0078125" reward="0.0018970007092436994"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.022222222222222223" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.022222222222222223" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.05555555555555555" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.4" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.011111111111111112" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.022222222222222223" reward="-0.0016828594757739204"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.037037037037037035" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2777777777777778" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.12962962962962962" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.037037037037037035" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2222222222222222" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16666666666666666" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.018518518518518517" reward="0.00220793841887818"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.006349206349206349" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.009523809523809525" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.012698412698412698" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.022222222222222223" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.0031746031746031746" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.14285714285714285" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.012698412698412698" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6349206349206349" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.012698412698412698" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.022222222222222223" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.0031746031746031746" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.006349206349206349" reward="0.0010482432391023641"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.029411764705882353" reward="-0.002923977778057667"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.08823529411764706" reward="-0.002923977778057667"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.7058823529411765" reward="-0.002923977778057667"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Defence/Near/Ahead" probability="0.029411764705882353" reward="-0.002923977778057667"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.14705882352941177" reward="-0.002923977778057667"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02032520325203252" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.012195121951219513" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8577235772357723" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.056910569105691054" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.024390243902439025" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0040650406504065045" reward="0.0014407328144454429"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.011627906976744186" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Far/Ahead" probability="0.011627906976744186" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.023255813953488372" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.011627906976744186" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8488372093023255" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.011627906976744186" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.023255813953488372" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Side" probability="0.011627906976744186" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.046511627906976744" reward="-0.0004883067347893285"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.125" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.625" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.041666666666666664" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.041666666666666664" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Behind" probability="0.041666666666666664" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.041666666666666664" reward="0.000490698711853556"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08264462809917356" reward="-0.0015147676547945597"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8016528925619835" reward="-0.0015147676547945597"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Side" probability="0.008264462809917356" reward="-0.0015147676547945597"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.09090909090909091" reward="-0.0015147676547945597"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.01652892561983471" reward="-0.0015147676547945597"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.10526315789473684" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.10526315789473684" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.05263157894736842" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.05263157894736842" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.3684210526315789" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.21052631578947367" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.05263157894736842" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.05263157894736842" reward="-0.0048669353747662495"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4864864864864865" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.13513513513513514" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.02702702702702703" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.1891891891891892" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.02702702702702703" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.10810810810810811" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.02702702702702703" reward="-0.0028459910489661315"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.23076923076923078" reward="-0.006741927067013312"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.006741927067013312"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.15384615384615385" reward="-0.006741927067013312"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.38461538461538464" reward="-0.006741927067013312"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.07692307692307693" reward="-0.006741927067013312"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="-0.006741927067013312"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.25" reward="-0.004210065488467219"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.1875" reward="-0.004210065488467219"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.5625" reward="-0.004210065488467219"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.2857142857142857" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.054945054945054944" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.06593406593406594" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.03296703296703297" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.26373626373626374" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.13186813186813187" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.01098901098901099" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03296703296703297" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.04395604395604396" reward="-0.0013041189195049702"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.22580645161290322" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.25806451612903225" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0967741935483871" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.0967741935483871" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.03225806451612903" reward="-0.0022630951809189913"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.0967741935483871" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.010752688172043012" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.07526881720430108" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.010752688172043012" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.12903225806451613" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.053763440860215055" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.3870967741935484" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.043010752688172046" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.021505376344086023" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07526881720430108" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.021505376344086023" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.021505376344086023" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.010752688172043012" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.021505376344086023" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.010752688172043012" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.010752688172043012" reward="0.0020414345628637994"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.09090909090909091" reward="-0.012054816848909123"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.09090909090909091" reward="-0.012054816848909123"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.09090909090909091" reward="-0.012054816848909123"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.2727272727272727" reward="-0.012054816848909123"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.36363636363636365" reward="-0.012054816848909123"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.09090909090909091" reward="-0.012054816848909123"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.07692307692307693" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.11538461538461539" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.15384615384615385" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.15384615384615385" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.19230769230769232" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.038461538461538464" reward="-0.014125280539478726"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.07142857142857142" reward="-0.019666416868839232"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.07142857142857142" reward="-0.019666416868839232"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.07142857142857142" reward="-0.019666416868839232"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.07142857142857142" reward="-0.019666416868839232"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.5714285714285714" reward="-0.019666416868839232"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.14285714285714285" reward="-0.019666416868839232"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.09090909090909091" reward="-0.005896160710836926"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.2727272727272727" reward="-0.005896160710836926"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.36363636363636365" reward="-0.005896160710836926"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.09090909090909091" reward="-0.005896160710836926"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.09090909090909091" reward="-0.005896160710836926"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.09090909090909091" reward="-0.005896160710836926"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.022988505747126436" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.09195402298850575" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.022988505747126436" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.12643678160919541" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.5172413793103449" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.022988505747126436" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.11494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Side" probability="0.011494252873563218" reward="0.0004054111929823022"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.016129032258064516" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.1774193548387097" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.13709677419354838" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5241935483870968" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.03225806451612903" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.04838709677419355" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.008064516129032258" reward="-0.0004945106616352863"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Far/Side" probability="0.04" reward="-0.01019133596680335"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.04" reward="-0.01019133596680335"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.6" reward="-0.01019133596680335"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.2" reward="-0.01019133596680335"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.08" reward="-0.01019133596680335"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.04" reward="-0.01019133596680335"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.11538461538461539" reward="-0.002900124435094215"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.038461538461538464" reward="-0.002900124435094215"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.8076923076923077" reward="-0.002900124435094215"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.038461538461538464" reward="-0.002900124435094215"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.6559139784946236" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.03225806451612903" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.021505376344086023" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.021505376344086023" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.06451612903225806" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.021505376344086023" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.010752688172043012" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.16129032258064516" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.010752688172043012" reward="0.0014406600828813915"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.375" reward="0.008442980899565909"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.020833333333333332" reward="0.008442980899565909"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.3541666666666667" reward="0.008442980899565909"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.22916666666666666" reward="0.008442980899565909"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.020833333333333332" reward="0.008442980899565909"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.05555555555555555" reward="-0.00768979175810218"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.1111111111111111" reward="-0.00768979175810218"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7222222222222222" reward="-0.00768979175810218"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.05555555555555555" reward="-0.00768979175810218"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05555555555555555" reward="-0.00768979175810218"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.09090909090909091" reward="-0.006845254875570698"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.022727272727272728" reward="-0.006845254875570698"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.13636363636363635" reward="-0.006845254875570698"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6590909090909091" reward="-0.006845254875570698"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.06818181818181818" reward="-0.006845254875570698"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.022727272727272728" reward="-0.006845254875570698"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.005089058524173028" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.07888040712468193" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.005089058524173028" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.08396946564885496" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7709923664122137" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.010178117048346057" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.04071246819338423" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.002544529262086514" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.002544529262086514" reward="-0.0018638088925928935"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.05405405405405406" reward="-0.004517668040868866"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.02702702702702703" reward="-0.004517668040868866"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.08108108108108109" reward="-0.004517668040868866"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.8108108108108109" reward="-0.004517668040868866"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.02702702702702703" reward="-0.004517668040868866"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0625" reward="0.011597368406340658"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Opponent/Defence/Far/Side" probability="0.0625" reward="0.011597368406340658"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0625" reward="0.011597368406340658"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.4375" reward="0.011597368406340658"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.1875" reward="0.011597368406340658"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1875" reward="0.011597368406340658"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.09090909090909091" reward="-0.006414190264858361"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.09090909090909091" reward="-0.006414190264858361"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.09090909090909091" reward="-0.006414190264858361"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.7272727272727273" reward="-0.006414190264858361"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Side" probability="0.09090909090909091" reward="-0.001616547554412484"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.9090909090909091" reward="-0.001616547554412484"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.06451612903225806" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.06451612903225806" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.3225806451612903" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.03225806451612903" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0967741935483871" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.0967741935483871" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.2903225806451613" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Side" probability="0.03225806451612903" reward="0.0021402850799918335"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="-0.009143936610953456"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="-0.009143936610953456"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Side" probability="0.1" reward="-0.009143936610953456"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1" reward="-0.009143936610953456"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.6" reward="-0.009143936610953456"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.43478260869565216" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.13043478260869565" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.028985507246376812" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.014492753623188406" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.057971014492753624" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.014492753623188406" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2463768115942029" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.014492753623188406" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.014492753623188406" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.043478260869565216" reward="0.00614920841653179"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.25" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.05" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.05" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.05" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.25" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.1" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.15" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.05" reward="0.013786754117416755"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.020833333333333332" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.020833333333333332" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.013888888888888888" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.041666666666666664" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.125" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.020833333333333332" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.013888888888888888" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.020833333333333332" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.0625" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.027777777777777776" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.05555555555555555" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.013888888888888888" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3263888888888889" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.04861111111111111" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.020833333333333332" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.006944444444444444" reward="0.009431094890357865"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06896551724137931" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.10344827586206896" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.13793103448275862" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.3103448275862069" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.13793103448275862" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.034482758620689655" reward="-0.00063651871482513"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.037037037037037035" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.037037037037037035" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.037037037037037035" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.1111111111111111" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4444444444444444" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.037037037037037035" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.18518518518518517" reward="-0.0026350231176393577"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.007380073800738007" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.14391143911439114" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.007380073800738007" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.02214022140221402" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.007380073800738007" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.11070110701107011" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.007380073800738007" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.0036900369003690036" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.5018450184501845" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.01845018450184502" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.13284132841328414" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.007380073800738007" reward="0.005602679768979698"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.10294117647058823" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.007352941176470588" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.007352941176470588" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.007352941176470588" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.014705882352941176" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.07352941176470588" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.007352941176470588" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5441176470588235" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.029411764705882353" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.19852941176470587" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.007352941176470588" reward="0.006943130508869751"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.1" reward="0.00017470988288198703"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.05" reward="0.00017470988288198703"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.1" reward="0.00017470988288198703"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5" reward="0.00017470988288198703"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.25" reward="0.00017470988288198703"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.037037037037037035" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.07407407407407407" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.037037037037037035" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5925925925925926" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.07407407407407407" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.14814814814814814" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.037037037037037035" reward="0.011155420743035162"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.23076923076923078" reward="-0.030094106237804504"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="-0.030094106237804504"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.6923076923076923" reward="-0.030094106237804504"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05357142857142857" reward="-0.009500569291944014"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.08928571428571429" reward="-0.009500569291944014"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.008928571428571428" reward="-0.009500569291944014"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.125" reward="-0.009500569291944014"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.7142857142857143" reward="-0.009500569291944014"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.008928571428571428" reward="-0.009500569291944014"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.21052631578947367" reward="-0.020679072127018493"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.05263157894736842" reward="-0.020679072127018493"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.21052631578947367" reward="-0.020679072127018493"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5263157894736842" reward="-0.020679072127018493"/>
</coulomb-mdp>
