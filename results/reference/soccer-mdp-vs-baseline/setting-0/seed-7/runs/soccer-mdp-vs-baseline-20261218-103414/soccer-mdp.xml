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
  <state name="Teammate/Attack/Far/Ahead"/>
  <state name="Teammate/Attack/Far/Side" terminal="true"/>
  <state name="Teammate/Attack/Far/Behind" terminal="true"/>
  <state name="Teammate/Defence/At/Ahead"/>
  <state name="Teammate/Defence/At/Side"/>
  <state name="Teammate/Defence/At/Behind" terminal="true"/>
  <state name="Teammate/Defence/Near/Ahead"/>
  <state name="Teammate/Defence/Near/Side"/>
  <state name="Teammate/Defence/Near/Behind"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.7309236947791165" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.012048192771084338" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.01606425702811245" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.04417670682730924" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.004016064257028112" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.1566265060240964" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.008032128514056224" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.008032128514056224" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.012048192771084338" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.004016064257028112" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="MatchEnd" probability="0.004016064257028112" reward="0.00019722010183241147"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.625" reward="-0.0009030008896605186"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.0625" reward="-0.0009030008896605186"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.0625" reward="-0.0009030008896605186"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.125" reward="-0.0009030008896605186"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.125" reward="-0.0009030008896605186"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.8" reward="-0.0017906362795559049"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.02857142857142857" reward="-0.0017906362795559049"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.05714285714285714" reward="-0.0017906362795559049"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.05714285714285714" reward="-0.0017906362795559049"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.02857142857142857" reward="-0.0017906362795559049"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="MatchEnd" probability="0.02857142857142857" reward="-0.0017906362795559049"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.8461538461538461" reward="-0.0009607263445212797"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.0009607263445212797"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.0009607263445212797"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.69" reward="-0.0005844175272909952"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.05" reward="-0.0005844175272909952"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.05" reward="-0.0005844175272909952"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.19" reward="-0.0005844175272909952"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.01" reward="-0.0005844175272909952"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.01" reward="-0.0005844175272909952"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7883895131086143" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.003745318352059925" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.02902621722846442" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.006554307116104869" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.02902621722846442" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.0046816479400749065" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.12827715355805244" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.KickOff.Ours" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.KickOff.Theirs" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.0009363295880149813" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.003745318352059925" reward="-0.0010406163433045244"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.75" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.013157894736842105" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.039473684210526314" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.07894736842105263" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.02631578947368421" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/Near/Ahead" probability="0.013157894736842105" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.06578947368421052" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.Corner.Theirs" probability="0.013157894736842105" reward="-0.0013968236620410764"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7402597402597403" reward="-0.0020058070091034668"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.025974025974025976" reward="-0.0020058070091034668"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.025974025974025976" reward="-0.0020058070091034668"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.11688311688311688" reward="-0.0020058070091034668"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.06493506493506493" reward="-0.0020058070091034668"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.012987012987012988" reward="-0.0020058070091034668"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.012987012987012988" reward="-0.0020058070091034668"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.045454545454545456" reward="0.00021041204572308625"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.8636363636363636" reward="0.00021041204572308625"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.022727272727272728" reward="0.00021041204572308625"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.022727272727272728" reward="0.00021041204572308625"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Side" probability="0.022727272727272728" reward="0.00021041204572308625"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.022727272727272728" reward="0.00021041204572308625"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.0028011204481792717" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.0070028011204481795" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.803921568627451" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.028011204481792718" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.0014005602240896359" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.014005602240896359" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.0028011204481792717" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.0014005602240896359" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.12745098039215685" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Side" probability="0.0014005602240896359" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.KickOff.Ours" probability="0.0014005602240896359" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.004201680672268907" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.0028011204481792717" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.ThrowIn.Theirs" probability="0.0014005602240896359" reward="0.0003632965229628524"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.031914893617021274" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.010638297872340425" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6808510638297872" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.06382978723404255" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.02127659574468085" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.06382978723404255" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Ours" probability="0.010638297872340425" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.10638297872340426" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.ThrowIn.Theirs" probability="0.010638297872340425" reward="0.0006623888112475052"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.010101010101010102" reward="0.0017997103212596746"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.030303030303030304" reward="0.0017997103212596746"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7676767676767676" reward="0.0017997103212596746"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.030303030303030304" reward="0.0017997103212596746"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.08080808080808081" reward="0.0017997103212596746"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.010101010101010102" reward="0.0017997103212596746"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.0707070707070707" reward="0.0017997103212596746"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.46153846153846156" reward="-0.008799964720859511"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.008799964720859511"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.23076923076923078" reward="-0.008799964720859511"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.15384615384615385" reward="-0.008799964720859511"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.008799964720859511"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.02857142857142857" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3142857142857143" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.11428571428571428" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.02857142857142857" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02857142857142857" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.14285714285714285" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.02857142857142857" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.2857142857142857" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02857142857142857" reward="-0.00019017197135918842"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.018292682926829267" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5975609756097561" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.006097560975609756" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.018292682926829267" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.006097560975609756" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08536585365853659" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.20121951219512196" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.012195121951219513" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.012195121951219513" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03048780487804878" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.006097560975609756" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.006097560975609756" reward="0.0006439809863051358"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="-0.0013400226235866827"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.5" reward="-0.0013400226235866827"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.1" reward="-0.0013400226235866827"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="-0.0013400226235866827"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.1" reward="-0.0013400226235866827"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Behind" probability="0.1" reward="-0.0013400226235866827"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.45454545454545453" reward="0.011343381700109715"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.09090909090909091" reward="0.011343381700109715"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.09090909090909091" reward="0.011343381700109715"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.18181818181818182" reward="0.011343381700109715"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Behind" probability="0.09090909090909091" reward="0.011343381700109715"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.09090909090909091" reward="0.011343381700109715"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.029411764705882353" reward="-4.169663867435272e-05"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.8382352941176471" reward="-4.169663867435272e-05"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.058823529411764705" reward="-4.169663867435272e-05"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.04411764705882353" reward="-4.169663867435272e-05"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.014705882352941176" reward="-4.169663867435272e-05"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="MatchEnd" probability="0.014705882352941176" reward="-4.169663867435272e-05"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.2608695652173913" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.09782608695652174" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.06521739130434782" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Behind" probability="0.021739130434782608" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.29347826086956524" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.15217391304347827" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.010869565217391304" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.010869565217391304" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.010869565217391304" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Side" probability="0.010869565217391304" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.010869565217391304" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.010869565217391304" reward="-0.00032914803778744323"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.10256410256410256" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.02564102564102564" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07692307692307693" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.358974358974359" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.07692307692307693" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05128205128205128" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.15384615384615385" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/At/Side" probability="0.07692307692307693" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/Near/Side" probability="0.02564102564102564" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.02564102564102564" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.02564102564102564" reward="-0.003658414184533593"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.1" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.03333333333333333" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.03333333333333333" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.5666666666666667" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.03333333333333333" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06666666666666667" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03333333333333333" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.03333333333333333" reward="-0.004744859363570842"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.0410958904109589" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.0821917808219178" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.0410958904109589" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5342465753424658" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.0684931506849315" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0684931506849315" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.0273972602739726" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Opponent/Defence/Near/Ahead" probability="0.0136986301369863" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.0136986301369863" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.0136986301369863" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.0136986301369863" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.0684931506849315" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.Corner.Theirs" probability="0.0136986301369863" reward="-0.0010321713079390633"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.02912621359223301" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.009708737864077669" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4967637540453074" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.07766990291262135" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.006472491909385114" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.28640776699029125" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0048543689320388345" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02912621359223301" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.009708737864077669" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.014563106796116505" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.003236245954692557" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.006472491909385114" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0048543689320388345" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.003236245954692557" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0016181229773462784" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.003236245954692557" reward="0.0002803603869371781"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.012195121951219513" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.012195121951219513" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.024390243902439025" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.5121951219512195" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.07317073170731707" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2926829268292683" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.012195121951219513" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.024390243902439025" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.036585365853658534" reward="0.0004680626622496626"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.012269938650306749" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.018404907975460124" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2392638036809816" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.2392638036809816" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3006134969325153" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0736196319018405" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.012269938650306749" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03680981595092025" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.012269938650306749" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.006134969325153374" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.012269938650306749" reward="-0.0006044198712335342"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.3888888888888889" reward="-0.0007305366441693541"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.16666666666666666" reward="-0.0007305366441693541"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Near/Behind" probability="0.05555555555555555" reward="-0.0007305366441693541"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2777777777777778" reward="-0.0007305366441693541"/>
  <transition from="Teammate/Defence/Near/Side" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.1111111111111111" reward="-0.0007305366441693541"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Near/Side" probability="0.25" reward="-0.0001141092469081405"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Near/Behind" probability="0.4" reward="-0.0001141092469081405"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.05" reward="-0.0001141092469081405"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.15" reward="-0.0001141092469081405"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.1" reward="-0.0001141092469081405"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="-0.0001141092469081405"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.0029644268774703555" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.19466403162055335" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.018774703557312252" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6195652173913043" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.015810276679841896" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Behind" probability="0.0029644268774703555" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.012845849802371542" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.01383399209486166" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.02865612648221344" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.003952569169960474" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.037549407114624504" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.015810276679841896" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.001976284584980237" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.001976284584980237" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.004940711462450593" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.008893280632411068" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0029644268774703555" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.DroppedBall" probability="0.0009881422924901185" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.004940711462450593" reward="-1.5361041146150998e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.17142857142857143" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6476190476190476" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.0380952380952381" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.02857142857142857" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.009523809523809525" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.0380952380952381" reward="-0.002224464959392426"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03666666666666667" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.83" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02666666666666667" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.013333333333333334" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0033333333333333335" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0033333333333333335" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0033333333333333335" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.04666666666666667" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.0033333333333333335" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0033333333333333335" reward="1.89566181548707e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.03773584905660377" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.018867924528301886" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7735849056603774" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.018867924528301886" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05660377358490566" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.05660377358490566" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.018867924528301886" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.018867924528301886" reward="-0.00038488017422804073"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.04878048780487805" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.04878048780487805" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.6341463414634146" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0975609756097561" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.024390243902439025" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.024390243902439025" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.024390243902439025" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.04878048780487805" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.024390243902439025" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.024390243902439025" reward="-0.0005372509679355131"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.04887218045112782" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6729323308270677" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.011278195488721804" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.18045112781954886" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.03759398496240601" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.015037593984962405" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="MatchEnd" probability="0.0037593984962406013" reward="0.0005079451401712066"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.15" reward="0.001596497175110853"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7" reward="0.001596497175110853"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.05" reward="0.001596497175110853"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.05" reward="0.001596497175110853"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="0.001596497175110853"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.06766917293233082" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6541353383458647" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.007518796992481203" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.045112781954887216" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.007518796992481203" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.05263157894736842" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.015037593984962405" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.007518796992481203" reward="0.0006541606132903075"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6956521739130435" reward="9.090862822408082e-06"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.043478260869565216" reward="9.090862822408082e-06"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.13043478260869565" reward="9.090862822408082e-06"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.043478260869565216" reward="9.090862822408082e-06"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.043478260869565216" reward="9.090862822408082e-06"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.043478260869565216" reward="9.090862822408082e-06"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.22033898305084745" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.01694915254237288" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.01694915254237288" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.13559322033898305" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.1016949152542373" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.13559322033898305" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.1864406779661017" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.01694915254237288" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.01694915254237288" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Ahead" probability="0.01694915254237288" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.01694915254237288" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.0847457627118644" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.03389830508474576" reward="0.0014272042735035426"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.04081632653061224" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.02040816326530612" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.04081632653061224" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.02040816326530612" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.04081632653061224" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.4897959183673469" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.12244897959183673" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.02040816326530612" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.061224489795918366" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Behind" probability="0.02040816326530612" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.02040816326530612" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.10204081632653061" reward="-0.0001701901708858318"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.01818181818181818" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.006060606060606061" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.07272727272727272" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01818181818181818" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.012121212121212121" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.006060606060606061" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.40606060606060607" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.048484848484848485" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2787878787878788" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.01818181818181818" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.006060606060606061" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.06060606060606061" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01818181818181818" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.012121212121212121" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.006060606060606061" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.012121212121212121" reward="0.000642852750285553"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.36363636363636365" reward="-0.0012578209338776258"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.0012578209338776258"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.5454545454545454" reward="-0.0012578209338776258"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.037037037037037035" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.037037037037037035" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.24074074074074073" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.12962962962962962" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.037037037037037035" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.35185185185185186" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.037037037037037035" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.018518518518518517" reward="-0.00039948845464148666"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.025210084033613446" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.008403361344537815" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.03361344537815126" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.08403361344537816" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.008403361344537815" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.7058823529411765" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Side" probability="0.008403361344537815" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.01680672268907563" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.04201680672268908" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.008403361344537815" reward="0.0006334910335952684"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.014705882352941176" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.014705882352941176" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.014705882352941176" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.04411764705882353" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.8235294117647058" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.029411764705882353" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.04411764705882353" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.014705882352941176" reward="-0.0006099104875191559"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.005405405405405406" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.005405405405405406" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.05405405405405406" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07297297297297298" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.002702702702702703" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03513513513513514" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.008108108108108109" reward="-9.776676125715121e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.004709576138147566" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Side" probability="0.0007849293563579278" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.0015698587127158557" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.013343799058084773" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.0007849293563579278" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.00706436420722135" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.002354788069073783" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8563579277864992" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.0015698587127158557" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0282574568288854" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.0015698587127158557" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.0031397174254317113" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.06750392464678179" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.0031397174254317113" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.0007849293563579278" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.002354788069073783" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.0007849293563579278" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.0007849293563579278" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.0007849293563579278" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.002354788069073783" reward="-6.635484035907846e-05"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.043478260869565216" reward="0.004148931475639648"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.043478260869565216" reward="0.004148931475639648"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.782608695652174" reward="0.004148931475639648"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.08695652173913043" reward="0.004148931475639648"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="0.004148931475639648"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="0.0015272415487551981"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.8260869565217391" reward="0.0015272415487551981"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.08695652173913043" reward="0.0015272415487551981"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.043478260869565216" reward="0.0015272415487551981"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.25" reward="-0.0014109840773597073"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.7" reward="-0.0014109840773597073"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.05" reward="-0.0014109840773597073"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.002028397565922921" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.002028397565922921" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.008113590263691683" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04665314401622718" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8661257606490872" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.002028397565922921" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.004056795131845842" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.038539553752535496" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.014198782961460446" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.002028397565922921" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.002028397565922921" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.006085192697768763" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.004056795131845842" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.002028397565922921" reward="0.0004909559341607605"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.08108108108108109" reward="-0.0011962561449103122"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.8648648648648649" reward="-0.0011962561449103122"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.013513513513513514" reward="-0.0011962561449103122"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.013513513513513514" reward="-0.0011962561449103122"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.013513513513513514" reward="-0.0011962561449103122"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.013513513513513514" reward="-0.0011962561449103122"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.36666666666666664" reward="-0.010009238243460781"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.06666666666666667" reward="-0.010009238243460781"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.23333333333333334" reward="-0.010009238243460781"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.03333333333333333" reward="-0.010009238243460781"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.1" reward="-0.010009238243460781"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.16666666666666666" reward="-0.010009238243460781"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.03333333333333333" reward="-0.010009238243460781"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.0625" reward="-0.007230664489022253"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.1875" reward="-0.007230664489022253"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.75" reward="-0.007230664489022253"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.29069767441860467" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.03488372093023256" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.023255813953488372" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.3488372093023256" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.023255813953488372" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.023255813953488372" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09302325581395349" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.023255813953488372" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.023255813953488372" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.023255813953488372" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.011627906976744186" reward="0.014437165800449361"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.13636363636363635" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.045454545454545456" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.045454545454545456" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.045454545454545456" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.13636363636363635" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.18181818181818182" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.13636363636363635" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.045454545454545456" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.045454545454545456" reward="0.00060735467463584"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.038461538461538464" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.03296703296703297" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.01098901098901099" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.01098901098901099" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.04945054945054945" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.04395604395604396" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.016483516483516484" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.46703296703296704" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.038461538461538464" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.01098901098901099" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04945054945054945" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.016483516483516484" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.03296703296703297" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.01098901098901099" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.027472527472527472" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.016483516483516484" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.005494505494505495" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.054945054945054944" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.01098901098901099" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.016483516483516484" reward="0.0022442759571422066"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.36363636363636365" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.09090909090909091" reward="-0.00486234820012407"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/At/Side" probability="0.1" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.4" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.1" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Behind" probability="0.1" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.1" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.1" reward="-0.0030644512142707116"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.047619047619047616" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.047619047619047616" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.09523809523809523" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.21428571428571427" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.07142857142857142" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07142857142857142" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.09523809523809523" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.047619047619047616" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.047619047619047616" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.023809523809523808" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.047619047619047616" reward="0.022641777270312545"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.047619047619047616" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Mid/Behind" probability="0.047619047619047616" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.09523809523809523" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.047619047619047616" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09523809523809523" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.14285714285714285" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.14285714285714285" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.047619047619047616" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.047619047619047616" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.047619047619047616" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.23809523809523808" reward="-0.012304356394077245"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.022222222222222223" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.08888888888888889" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.022222222222222223" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.022222222222222223" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.044444444444444446" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5555555555555556" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.044444444444444446" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.044444444444444446" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.06666666666666667" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.022222222222222223" reward="-0.0018542053923539885"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.07894736842105263" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.07894736842105263" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.42105263157894735" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.13157894736842105" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.05263157894736842" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.02631578947368421" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.05263157894736842" reward="-0.0006342568332504602"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0764525993883792" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Side" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.0061162079510703364" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.0061162079510703364" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.08256880733944955" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.01834862385321101" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5474006116207951" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.04892966360856269" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.045871559633027525" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.0061162079510703364" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03058103975535168" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.021406727828746176" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.01529051987767584" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.04892966360856269" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0030581039755351682" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.01834862385321101" reward="0.0005940070732334997"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.125" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.0625" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.125" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.5" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.0625" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.0625" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.0625" reward="-0.004503676469173204"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Mid/Side" probability="0.041666666666666664" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.041666666666666664" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.20833333333333334" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.375" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.041666666666666664" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.25" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.041666666666666664" reward="-0.00928239609213286"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.05555555555555555" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Side" probability="0.018518518518518517" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.018518518518518517" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2222222222222222" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.2777777777777778" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.09259259259259259" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.018518518518518517" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.037037037037037035" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.25925925925925924" reward="-0.012686000244680418"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.3" reward="-0.014943301474803657"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3" reward="-0.014943301474803657"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.014943301474803657"/>
  <transition from="Loose/Attack/Mid/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.3" reward="-0.014943301474803657"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.08695652173913043" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Opponent/Attack/Far/Ahead" probability="0.021739130434782608" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.021739130434782608" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.4782608695652174" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.021739130434782608" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.021739130434782608" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.043478260869565216" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.2608695652173913" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.021739130434782608" reward="0.0006825448264795158"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.021739130434782608" reward="0.0006825448264795158"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.5384615384615384" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.07692307692307693" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.02564102564102564" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.008547008547008548" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.06837606837606838" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.02564102564102564" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.19658119658119658" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.017094017094017096" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03418803418803419" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.008547008547008548" reward="0.00017176528809145688"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.18055555555555555" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.013888888888888888" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.3888888888888889" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.3055555555555556" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.013888888888888888" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.027777777777777776" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.027777777777777776" reward="0.0068464721983844705"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.14583333333333334" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.5208333333333334" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.1875" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.020833333333333332" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.020833333333333332" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.020833333333333332" reward="0.004552422386296569"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.21153846153846154" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.41346153846153844" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.22115384615384615" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.009615384615384616" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.019230769230769232" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.04807692307692308" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.019230769230769232" reward="0.005454383525437024"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.08695652173913043" reward="0.0027536156899755602"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.5217391304347826" reward="0.0027536156899755602"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.2608695652173913" reward="0.0027536156899755602"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.08695652173913043" reward="0.0027536156899755602"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.043478260869565216" reward="0.0027536156899755602"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0037735849056603774" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.06037735849056604" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.007547169811320755" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.06037735849056604" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.7018867924528301" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.007547169811320755" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.045283018867924525" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.01509433962264151" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.011320754716981131" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.04150943396226415" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.03018867924528302" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.01509433962264151" reward="0.004235710119699563"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.002849002849002849" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.06837606837606838" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.08547008547008547" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6581196581196581" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.002849002849002849" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.017094017094017096" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.005698005698005698" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.002849002849002849" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.002849002849002849" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.011396011396011397" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.039886039886039885" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.04843304843304843" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.04843304843304843" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.005698005698005698" reward="0.0023163805507710198"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.16145833333333334" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.010416666666666666" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.046875" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6354166666666666" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.046875" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.015625" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005208333333333333" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.020833333333333332" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.036458333333333336" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.005208333333333333" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.015625" reward="0.00014426918647442809"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.1111111111111111" reward="0.003248957731579937"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.6296296296296297" reward="0.003248957731579937"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.037037037037037035" reward="0.003248957731579937"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.07407407407407407" reward="0.003248957731579937"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.07407407407407407" reward="0.003248957731579937"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.07407407407407407" reward="0.003248957731579937"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/At/Side" probability="0.03225806451612903" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.03225806451612903" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3870967741935484" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.03225806451612903" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.06451612903225806" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.06451612903225806" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.22580645161290322" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03225806451612903" reward="-0.0024980570907790866"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.12903225806451613" reward="-0.0024980570907790866"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.5137614678899083" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.06422018348623854" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.009174311926605505" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.22018348623853212" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.03669724770642202" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.009174311926605505" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05504587155963303" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.009174311926605505" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.009174311926605505" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.01834862385321101" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.009174311926605505" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.009174311926605505" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03669724770642202" reward="0.004389486519133863"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Attack/At/Side" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.07692307692307693" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.19230769230769232" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Behind" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.07692307692307693" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.11538461538461539" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.038461538461538464" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.11538461538461539" reward="0.0027940959784064005"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.0055248618784530384" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.03314917127071823" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.016574585635359115" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.04419889502762431" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.0055248618784530384" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.011049723756906077" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0055248618784530384" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.03314917127071823" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.027624309392265192" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.049723756906077346" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.027624309392265192" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.011049723756906077" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.4972375690607735" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.022099447513812154" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.011049723756906077" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09392265193370165" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.0055248618784530384" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.0055248618784530384" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.011049723756906077" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.06629834254143646" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.011049723756906077" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0055248618784530384" reward="0.004369759389781612"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.02631578947368421" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.013157894736842105" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.013157894736842105" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.17105263157894737" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.06578947368421052" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.013157894736842105" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.013157894736842105" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.4868421052631579" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.02631578947368421" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.10526315789473684" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.02631578947368421" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.013157894736842105" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.02631578947368421" reward="0.003938752622969106"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.038461538461538464" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.038461538461538464" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.038461538461538464" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Opponent/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.34615384615384615" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.38461538461538464" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.038461538461538464" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.038461538461538464" reward="0.0043634943999611535"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.15384615384615385" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.3076923076923077" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.07692307692307693" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.07692307692307693" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.038461538461538464" reward="0.0016128688938571846"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.05555555555555555" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.08333333333333333" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.3611111111111111" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.2222222222222222" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.027777777777777776" reward="0.0014716484990090237"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.005076142131979695" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.005076142131979695" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.1218274111675127" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.017766497461928935" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.007614213197969543" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.017766497461928935" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.005076142131979695" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.007614213197969543" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.06852791878172589" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.015228426395939087" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.49746192893401014" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.116751269035533" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.017766497461928935" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.007614213197969543" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.04314720812182741" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.015228426395939087" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.0025380710659898475" reward="0.002310996513428063"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.1509433962264151" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.009433962264150943" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.018867924528301886" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.009433962264150943" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.02358490566037736" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.04245283018867924" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.014150943396226415" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5283018867924528" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.10849056603773585" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.04716981132075472" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.014150943396226415" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.0047169811320754715" reward="0.0011530340968338802"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06451612903225806" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.06451612903225806" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5161290322580645" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.1935483870967742" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.03225806451612903" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.03225806451612903" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.0967741935483871" reward="0.0035554773017859977"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Side" probability="0.04" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.36" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.2" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.16" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.04" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.04" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.12" reward="0.004726758650338121"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.006896551724137931" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.041379310344827586" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.006896551724137931" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.06206896551724138" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.006896551724137931" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1103448275862069" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.45517241379310347" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.006896551724137931" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0896551724137931" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.1103448275862069" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.041379310344827586" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.06206896551724138" reward="-0.006254481213198255"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.005496240367129034"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.005496240367129034"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.8333333333333334" reward="-0.005496240367129034"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0975609756097561" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.04878048780487805" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.06097560975609756" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.012195121951219513" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6463414634146342" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.036585365853658534" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.04878048780487805" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.024390243902439025" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.012195121951219513" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.012195121951219513" reward="-0.008261546429164362"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.16666666666666666" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.0625" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.020833333333333332" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.020833333333333332" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Side" probability="0.020833333333333332" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.0625" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.08333333333333333" reward="-0.0021701572115534425"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.020833333333333332" reward="-0.0021701572115534425"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.043478260869565216" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.010869565217391304" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.13043478260869565" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.40217391304347827" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.021739130434782608" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.010869565217391304" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.22826086956521738" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.14130434782608695" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.010869565217391304" reward="0.03883508888607127"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.011363636363636364" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.14772727272727273" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.10227272727272728" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.19318181818181818" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.011363636363636364" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.03409090909090909" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.011363636363636364" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.011363636363636364" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.045454545454545456" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.25" reward="-0.08676076096924698"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.09090909090909091" reward="-0.08676076096924698"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.010714285714285714" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.02857142857142857" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.007142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Side" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.02857142857142857" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Side" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.017857142857142856" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.014285714285714285" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.08571428571428572" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.014285714285714285" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.010714285714285714" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.02857142857142857" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.039285714285714285" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Side" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.007142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.04642857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.09285714285714286" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.007142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.010714285714285714" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0035714285714285713" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.07142857142857142" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.08571428571428572" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.014285714285714285" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.014285714285714285" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.08214285714285714" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.007142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.05" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.007142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.03571428571428571" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.039285714285714285" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.007142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.02142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.02142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.02142857142857143" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.03571428571428571" reward="0.048637725204898806"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.05434782608695652" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.010869565217391304" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.016304347826086956" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.043478260869565216" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.029891304347826088" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.021739130434782608" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.09510869565217392" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.04076086956521739" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.016304347826086956" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.005434782608695652" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.024456521739130436" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.005434782608695652" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.02717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Side" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.016304347826086956" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.04619565217391304" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.005434782608695652" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Behind" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.035326086956521736" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.005434782608695652" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.008152173913043478" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.010869565217391304" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.005434782608695652" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.11684782608695653" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.002717391304347826" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.008152173913043478" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.043478260869565216" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.021739130434782608" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.03804347826086957" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.09239130434782608" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.06521739130434782" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.024456521739130436" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.008152173913043478" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.010869565217391304" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.016304347826086956" reward="-0.06859296519377044"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.010869565217391304" reward="-0.06859296519377044"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.006097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Side" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.04573170731707317" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.024390243902439025" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.006097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.3353658536585366" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.051829268292682924" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.006097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.012195121951219513" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.06097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.027439024390243903" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.009146341463414634" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.006097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.012195121951219513" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.006097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.006097560975609756" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.003048780487804878" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.021341463414634148" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.07926829268292683" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.07926829268292683" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.01524390243902439" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.09146341463414634" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.04573170731707317" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.024390243902439025" reward="0.030820534861905568"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.013888888888888888" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.013888888888888888" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.006944444444444444" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.04861111111111111" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.027777777777777776" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.2986111111111111" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.08333333333333333" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.013888888888888888" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.006944444444444444" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.11805555555555555" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.020833333333333332" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.11805555555555555" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.027777777777777776" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.020833333333333332" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0625" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.027777777777777776" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.034722222222222224" reward="-0.043764310385457"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.05555555555555555" reward="-0.043764310385457"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.03211009174311927" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.02522935779816514" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/At/Side" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.006880733944954129" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.01834862385321101" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.006880733944954129" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Behind" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.05504587155963303" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.006880733944954129" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.0963302752293578" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.011467889908256881" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.009174311926605505" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.016055045871559634" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0045871559633027525" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.05733944954128441" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0045871559633027525" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Defence/At/Side" probability="0.0045871559633027525" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Midfield/At/Side" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.011467889908256881" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.034403669724770644" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.0045871559633027525" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.06880733944954129" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Far/Side" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.03669724770642202" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.09403669724770643" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.06422018348623854" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.02522935779816514" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.016055045871559634" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.08486238532110092" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.034403669724770644" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.03669724770642202" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.0022935779816513763" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.0779816513761468" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.009174311926605505" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.01834862385321101" reward="0.07593441758118277"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.04128440366972477" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.006880733944954129" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.011467889908256881" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.016055045871559634" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.013761467889908258" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.06192660550458716" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.02522935779816514" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.01834862385321101" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.06880733944954129" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.016055045871559634" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.011467889908256881" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.0045871559633027525" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0045871559633027525" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.016055045871559634" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.009174311926605505" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.006880733944954129" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.02981651376146789" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.006880733944954129" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Behind" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.011467889908256881" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.12155963302752294" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.006880733944954129" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.0045871559633027525" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0022935779816513763" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.01834862385321101" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.05504587155963303" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08256880733944955" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.11926605504587157" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.0871559633027523" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.009174311926605505" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.0389908256880734" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.009174311926605505" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.DroppedBall" probability="0.009174311926605505" reward="-0.04639635213863052"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.01834862385321101" reward="-0.04639635213863052"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.011904761904761904" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.023809523809523808" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Side" probability="0.011904761904761904" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.023809523809523808" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.03571428571428571" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.11904761904761904" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.13095238095238096" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.011904761904761904" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.16666666666666666" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.023809523809523808" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.03571428571428571" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.023809523809523808" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.047619047619047616" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.05952380952380952" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.21428571428571427" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.05952380952380952" reward="0.026500812068675668"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Side" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.05172413793103448" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.04310344827586207" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.017241379310344827" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.008620689655172414" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.034482758620689655" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.10344827586206896" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.6206896551724138" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.034482758620689655" reward="-0.04487814396057358"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="MatchEnd" probability="0.034482758620689655" reward="-0.04487814396057358"/>
</coulomb-mdp>
