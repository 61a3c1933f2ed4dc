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
  <state name="Teammate/Attack/Mid/Side"/>
  <state name="Teammate/Attack/Mid/Behind" terminal="true"/>
  <state name="Teammate/Attack/Far/Ahead" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6774193548387096" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.012096774193548387" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.04435483870967742" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.028225806451612902" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.004032258064516129" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.21774193548387097" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.008064516129032258" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.008064516129032258" reward="0.0014656237264001595"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8" reward="0.0009642146958819149"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.06666666666666667" reward="0.0009642146958819149"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.13333333333333333" reward="0.0009642146958819149"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.75" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Side" probability="0.020833333333333332" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.041666666666666664" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.020833333333333332" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.08333333333333333" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.0625" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.020833333333333332" reward="0.002170446307976755"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.8888888888888888" reward="0.006304155767730495"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.018518518518518517" reward="0.006304155767730495"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.05555555555555555" reward="0.006304155767730495"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.018518518518518517" reward="0.006304155767730495"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.018518518518518517" reward="0.006304155767730495"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6777777777777778" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Side" probability="0.003703703703703704" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.014814814814814815" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.02962962962962963" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.003703703703703704" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/Near/Ahead" probability="0.003703703703703704" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.037037037037037035" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.007407407407407408" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.21851851851851853" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.003703703703703704" reward="-0.0008652386741732107"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8076109936575053" reward="-0.0014475291702668615"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.0507399577167019" reward="-0.0014475291702668615"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.006342494714587738" reward="-0.0014475291702668615"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.035940803382663845" reward="-0.0014475291702668615"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0021141649048625794" reward="-0.0014475291702668615"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.09725158562367865" reward="-0.0014475291702668615"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.8428571428571429" reward="-0.0019163935586815296"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.04285714285714286" reward="-0.0019163935586815296"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.014285714285714285" reward="-0.0019163935586815296"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.08571428571428572" reward="-0.0019163935586815296"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.014285714285714285" reward="-0.0019163935586815296"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7666666666666667" reward="-0.006624980643737551"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.03333333333333333" reward="-0.006624980643737551"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.006624980643737551"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.1" reward="-0.006624980643737551"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.03333333333333333" reward="-0.006624980643737551"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.013333333333333334" reward="-0.0017190539192192108"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.8" reward="-0.0017190539192192108"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.02666666666666667" reward="-0.0017190539192192108"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.0017190539192192108"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.09333333333333334" reward="-0.0017190539192192108"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.05063291139240506" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.012658227848101266" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7468354430379747" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.012658227848101266" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.012658227848101266" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.1518987341772152" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.012658227848101266" reward="0.0005142871186080702"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.045454545454545456" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.05" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6818181818181818" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.004545454545454545" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.07272727272727272" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.004545454545454545" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.07727272727272727" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.00909090909090909" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="MatchEnd" probability="0.004545454545454545" reward="0.001729835043747276"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.9166666666666666" reward="0.000673468746371518"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.08333333333333333" reward="0.000673468746371518"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.30434782608695654" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.08695652173913043" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.17391304347826086" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.13043478260869565" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.08695652173913043" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Behind" probability="0.043478260869565216" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.08695652173913043" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Opponent/Attack/At/Ahead" probability="0.043478260869565216" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.043478260869565216" reward="0.00423595391377613"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.022222222222222223" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.022222222222222223" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.26666666666666666" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.06666666666666667" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2222222222222222" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.044444444444444446" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.24444444444444444" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.022222222222222223" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.022222222222222223" reward="0.005730324491706684"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.017241379310344827" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6551724137931034" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.005747126436781609" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.022988505747126436" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06896551724137931" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.011494252873563218" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.16666666666666666" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.005747126436781609" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.005747126436781609" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.034482758620689655" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.005747126436781609" reward="0.002673215886007385"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.09090909090909091" reward="0.0007992787075597641"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.09090909090909091" reward="0.0007992787075597641"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2727272727272727" reward="0.0007992787075597641"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.18181818181818182" reward="0.0007992787075597641"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.09090909090909091" reward="0.0007992787075597641"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.09090909090909091" reward="0.0007992787075597641"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.18181818181818182" reward="0.0007992787075597641"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.21875" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.140625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.140625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.28125" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09375" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.015625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.015625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.015625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.015625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.03125" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.015625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Side" probability="0.015625" reward="-0.0003373448946717316"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.25" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.1" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.05" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.15" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.2" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.1" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.05" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/At/Side" probability="0.1" reward="-0.005853231856103596"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.039603960396039604" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.13861386138613863" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.0297029702970297" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.009900990099009901" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.5544554455445545" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.12871287128712872" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.07920792079207921" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.009900990099009901" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.009900990099009901" reward="-0.00018499991151599282"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.1" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.1" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Behind" probability="0.1" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.4" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.1" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.1" reward="-0.012388038429596392"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.045454545454545456" reward="-0.00539429970315713"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="-0.00539429970315713"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09090909090909091" reward="-0.00539429970315713"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2727272727272727" reward="-0.00539429970315713"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.045454545454545456" reward="-0.00539429970315713"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="-0.00539429970315713"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.006211180124223602" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.031055900621118012" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.012422360248447204" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.45962732919254656" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.055900621118012424" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.3167701863354037" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.024844720496894408" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.012422360248447204" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.049689440993788817" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Near/Ahead" probability="0.006211180124223602" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.006211180124223602" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.012422360248447204" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.006211180124223602" reward="-0.0014369932731123597"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.0125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.0125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.1875" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.025" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2625" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0875" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.025" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Opponent/Defence/Near/Side" probability="0.0125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.025" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.0125" reward="-0.0033286308302180796"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.07692307692307693" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.01098901098901099" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.8351648351648352" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.02197802197802198" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.02197802197802198" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.02197802197802198" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.01098901098901099" reward="-0.0009407351752010348"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.0072992700729927005" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.2116788321167883" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.014598540145985401" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.0072992700729927005" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.5985401459854015" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.029197080291970802" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.021897810218978103" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Side" probability="0.0072992700729927005" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.0072992700729927005" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.029197080291970802" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.051094890510948905" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.014598540145985401" reward="0.0012627849591780283"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.021238938053097345" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.005309734513274336" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8247787610619469" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.010619469026548672" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0017699115044247787" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0584070796460177" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0017699115044247787" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03008849557522124" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0017699115044247787" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0017699115044247787" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0035398230088495575" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03008849557522124" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.005309734513274336" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0035398230088495575" reward="0.0001282295481360595"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.03404255319148936" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.00425531914893617" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.851063829787234" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.00425531914893617" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.01276595744680851" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.059574468085106386" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.00425531914893617" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.02553191489361702" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.00425531914893617" reward="0.00044100757330572314"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.07894736842105263" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7105263157894737" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.10526315789473684" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02631578947368421" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.02631578947368421" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02631578947368421" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.02631578947368421" reward="0.0009644789358007008"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.04081632653061224" reward="-0.003713853326013065"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6326530612244898" reward="-0.003713853326013065"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.02040816326530612" reward="-0.003713853326013065"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.30612244897959184" reward="-0.003713853326013065"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.07142857142857142" reward="0.0009306937993659068"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7857142857142857" reward="0.0009306937993659068"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="0.0009306937993659068"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.05379746835443038" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0031645569620253164" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7246835443037974" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.0031645569620253164" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0031645569620253164" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.028481012658227847" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.0031645569620253164" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.00949367088607595" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.12341772151898735" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.04746835443037975" reward="0.0037844425184340247"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6444444444444445" reward="0.001341446315644674"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.28888888888888886" reward="0.001341446315644674"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.06666666666666667" reward="0.001341446315644674"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.18181818181818182" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.15151515151515152" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.030303030303030304" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.30303030303030304" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.12121212121212122" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.18181818181818182" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.030303030303030304" reward="-0.003881213231667367"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.08333333333333333" reward="-0.003602398948073101"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.08333333333333333" reward="-0.003602398948073101"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4166666666666667" reward="-0.003602398948073101"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.4166666666666667" reward="-0.003602398948073101"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.05" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.05" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.05" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.4" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.1" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.05" reward="0.0004454228018290245"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.02824858757062147" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.011299435028248588" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.022598870056497175" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.011299435028248588" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.01694915254237288" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3389830508474576" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06779661016949153" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3220338983050847" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.01694915254237288" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0847457627118644" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.011299435028248588" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.005649717514124294" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.011299435028248588" reward="-0.00018945195195542837"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.02040816326530612" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.02040816326530612" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.02040816326530612" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1836734693877551" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16326530612244897" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.02040816326530612" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3469387755102041" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.12244897959183673" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.10204081632653061" reward="-9.303330182256798e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.02702702702702703" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.02702702702702703" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.013513513513513514" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.14189189189189189" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.013513513513513514" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6081081081081081" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.013513513513513514" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.013513513513513514" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0945945945945946" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.006756756756756757" reward="0.0006388118876344645"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.005780346820809248" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.008670520231213872" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Side" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.02023121387283237" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.09248554913294797" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.10982658959537572" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.5895953757225434" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.008670520231213872" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.02023121387283237" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.008670520231213872" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.10982658959537572" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.002890173410404624" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.005780346820809248" reward="0.0010154231870429058"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.010752688172043012" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.005376344086021506" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.010752688172043012" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8655913978494624" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.005376344086021506" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03763440860215054" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.06451612903225806" reward="-0.00012268231380368314"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.02127659574468085" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02127659574468085" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.02127659574468085" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7446808510638298" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.02127659574468085" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0851063829787234" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.06382978723404255" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.02127659574468085" reward="-4.818396395986937e-06"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.02564102564102564" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.02564102564102564" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.02564102564102564" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7435897435897436" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.07692307692307693" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.05128205128205128" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.02564102564102564" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.02564102564102564" reward="0.0009557421435420993"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.00641025641025641" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.04487179487179487" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0641025641025641" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.75" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.00641025641025641" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.00641025641025641" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.00641025641025641" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.10256410256410256" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.01282051282051282" reward="0.0011820181714593805"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="-1.751900345244371e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.7" reward="-1.751900345244371e-05"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.1" reward="-1.751900345244371e-05"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.007488685142028955"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.007488685142028955"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.007488685142028955"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.38461538461538464" reward="-0.007488685142028955"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.3076923076923077" reward="-0.007488685142028955"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.07692307692307693" reward="-0.007488685142028955"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.36363636363636365" reward="-0.004576853338302357"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.09090909090909091" reward="-0.004576853338302357"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.18181818181818182" reward="-0.004576853338302357"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.045454545454545456" reward="-0.004576853338302357"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.2727272727272727" reward="-0.004576853338302357"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.045454545454545456" reward="-0.004576853338302357"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.07692307692307693" reward="-0.004962005534999447"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.23076923076923078" reward="-0.004962005534999447"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6923076923076923" reward="-0.004962005534999447"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.34" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.04" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.01" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.02" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.01" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.03" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.01" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.01" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.29" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.02" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.14" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.03" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.02" reward="0.006483971684038861"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.15" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.2" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.05" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.05" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.15" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.25" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.1" reward="-0.007203383078608068"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.10687022900763359" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Side" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.04580152671755725" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.06870229007633588" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.022900763358778626" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.05343511450381679" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.04580152671755725" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.015267175572519083" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.37404580152671757" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.03816793893129771" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.030534351145038167" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.03816793893129771" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.007633587786259542" reward="0.00031420106675809895"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.05" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.025" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.075" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.025" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.175" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.2" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.075" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.15" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.025" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.025" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.05" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.025" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.05" reward="-0.005940238199492753"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.05555555555555555" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Behind" probability="0.05555555555555555" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05555555555555555" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05555555555555555" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.3333333333333333" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.1111111111111111" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.2777777777777778" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.05555555555555555" reward="-0.003496190325641402"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.03333333333333333" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.1" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.13333333333333333" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.1" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.36666666666666664" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.16666666666666666" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.06666666666666667" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.006353678858368538"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.019867549668874173" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.18543046357615894" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.013245033112582781" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Side" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.013245033112582781" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.15894039735099338" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.019867549668874173" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.423841059602649" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.052980132450331126" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.039735099337748346" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.006622516556291391" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.019867549668874173" reward="-0.005212022476847317"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.10256410256410256" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.02564102564102564" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02564102564102564" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.1282051282051282" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02564102564102564" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5641025641025641" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.05128205128205128" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.02564102564102564" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.05128205128205128" reward="-0.0035785488263253016"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0625" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.03125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.03125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Side" probability="0.03125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.03125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.3125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.25" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.03125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.03125" reward="-0.017994747914551832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.058823529411764705" reward="-0.0007894641321058424"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.8823529411764706" reward="-0.0007894641321058424"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.058823529411764705" reward="-0.0007894641321058424"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5079365079365079" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.12698412698412698" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.047619047619047616" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.09523809523809523" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.015873015873015872" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.14285714285714285" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.06349206349206349" reward="0.00012192187619192027"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.5" reward="-0.0074447918414842235"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.5" reward="-0.0074447918414842235"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2549019607843137" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0196078431372549" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.30392156862745096" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.35294117647058826" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0196078431372549" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.029411764705882353" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0196078431372549" reward="0.009640100318019368"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.18181818181818182" reward="0.007846169469797605"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.18181818181818182" reward="0.007846169469797605"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.18181818181818182" reward="0.007846169469797605"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.45454545454545453" reward="0.007846169469797605"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.08823529411764706" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.00980392156862745" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0784313725490196" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.00980392156862745" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7352941176470589" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.00980392156862745" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.058823529411764705" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.00980392156862745" reward="-0.000576601523168525"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.15" reward="-0.0028486364871669967"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.05" reward="-0.0028486364871669967"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.725" reward="-0.0028486364871669967"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.075" reward="-0.0028486364871669967"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004424778761061947" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.12389380530973451" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.01327433628318584" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.05088495575221239" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7389380530973452" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.008849557522123894" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.05088495575221239" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.008849557522123894" reward="6.105091703426873e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.058823529411764705" reward="-0.0021355582770893945"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.058823529411764705" reward="-0.0021355582770893945"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.7941176470588235" reward="-0.0021355582770893945"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.08823529411764706" reward="-0.0021355582770893945"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Opponent/Defence/Far/Side" probability="0.03225806451612903" reward="0.009987059524735001"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03225806451612903" reward="0.009987059524735001"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6774193548387096" reward="0.009987059524735001"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.22580645161290322" reward="0.009987059524735001"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.03225806451612903" reward="0.009987059524735001"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.012987012987012988" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.025974025974025976" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.09090909090909091" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.025974025974025976" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.03896103896103896" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.06493506493506493" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.7272727272727273" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.012987012987012988" reward="-0.004565800039669229"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.017341040462427744" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Opponent/Defence/Far/Side" probability="0.002890173410404624" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Side" probability="0.005780346820809248" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.017341040462427744" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Side" probability="0.02023121387283237" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.9335260115606936" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.002890173410404624" reward="-0.001106457767467114"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="1" reward="-0.0007327550872040653"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.038461538461538464" reward="-0.0051092764611146615"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.11538461538461539" reward="-0.0051092764611146615"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.038461538461538464" reward="-0.0051092764611146615"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.07692307692307693" reward="-0.0051092764611146615"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.7307692307692307" reward="-0.0051092764611146615"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4189189189189189" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.10810810810810811" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.02702702702702703" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.04054054054054054" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.013513513513513514" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.013513513513513514" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.22972972972972974" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.06756756756756757" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06756756756756757" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.013513513513513514" reward="0.0041063139167216"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.1111111111111111" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.2222222222222222" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.05555555555555555" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.1111111111111111" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2777777777777778" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.1111111111111111" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05555555555555555" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.05555555555555555" reward="0.010197268795281274"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.055900621118012424" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.037267080745341616" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.11180124223602485" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.018633540372670808" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.012422360248447204" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.012422360248447204" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.012422360248447204" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.018633540372670808" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.037267080745341616" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.037267080745341616" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.037267080745341616" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.024844720496894408" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2919254658385093" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.031055900621118012" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.006211180124223602" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.14906832298136646" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.024844720496894408" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.018633540372670808" reward="0.009061185583907595"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.25" reward="-0.0020121677147924674"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.08333333333333333" reward="-0.0020121677147924674"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.08333333333333333" reward="-0.0020121677147924674"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.08333333333333333" reward="-0.0020121677147924674"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.3333333333333333" reward="-0.0020121677147924674"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.16666666666666666" reward="-0.0020121677147924674"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2" reward="0.0008273678020613281"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.1" reward="0.0008273678020613281"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.1" reward="0.0008273678020613281"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.4" reward="0.0008273678020613281"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.1" reward="0.0008273678020613281"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.1" reward="0.0008273678020613281"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2222222222222222" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.25925925925925924" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.1111111111111111" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="MatchEnd" probability="0.037037037037037035" reward="0.0024202426414009584"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.11538461538461539" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.038461538461538464" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08653846153846154" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.47115384615384615" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.20192307692307693" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.009615384615384616" reward="0.003697147484276876"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.008733624454148471" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.026200873362445413" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Behind" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.1572052401746725" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.017467248908296942" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.008733624454148471" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.008733624454148471" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.14410480349344978" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.462882096069869" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.008733624454148471" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.10480349344978165" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.004366812227074236" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.008733624454148471" reward="0.0035976844114385532"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.004784688995215311" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.14832535885167464" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.004784688995215311" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.009569377990430622" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.014354066985645933" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Behind" probability="0.004784688995215311" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.05741626794258373" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.014354066985645933" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5358851674641149" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.009569377990430622" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.19617224880382775" reward="0.0038643815206312712"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.11764705882352941" reward="0.00503651108179583"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.058823529411764705" reward="0.00503651108179583"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.058823529411764705" reward="0.00503651108179583"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.47058823529411764" reward="0.00503651108179583"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.29411764705882354" reward="0.00503651108179583"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.034482758620689655" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.06896551724137931" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.034482758620689655" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.034482758620689655" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.13793103448275862" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.034482758620689655" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4482758620689655" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.10344827586206896" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.10344827586206896" reward="0.004279984841626851"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.07692307692307693" reward="-0.017555781827698128"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="-0.017555781827698128"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.7692307692307693" reward="-0.017555781827698128"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.07692307692307693" reward="-0.017555781827698128"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.16666666666666666" reward="-0.04273562363088451"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.04273562363088451"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6666666666666666" reward="-0.04273562363088451"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.08333333333333333" reward="-0.04273562363088451"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.015789473684210527" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.06842105263157895" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.005263157894736842" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.05263157894736842" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.010526315789473684" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.005263157894736842" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.005263157894736842" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.12631578947368421" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.005263157894736842" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6789473684210526" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.005263157894736842" reward="-0.006840061446384533"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.021052631578947368" reward="-0.006840061446384533"/>
</coulomb-mdp>
