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
  <state name="Teammate/Attack/At/Ahead" terminal="true"/>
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
  <state name="Teammate/Defence/Near/Behind"/>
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
  <state name="Loose/Midfield/Near/Behind"/>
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
  <state name="Stoppage.DroppedBall"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.7055555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.005555555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.016666666666666666" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.005555555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.07222222222222222" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.16111111111111112" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.005555555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.005555555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.005555555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.011111111111111112" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.005555555555555556" reward="-0.0014081889883250653"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8245614035087719" reward="-0.0010057653591718548"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.017543859649122806" reward="-0.0010057653591718548"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.017543859649122806" reward="-0.0010057653591718548"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.017543859649122806" reward="-0.0010057653591718548"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/Near/Ahead" probability="0.017543859649122806" reward="-0.0010057653591718548"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.10526315789473684" reward="-0.0010057653591718548"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.7" reward="-0.001335309150718416"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Side" probability="0.1" reward="-0.001335309150718416"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.2" reward="-0.001335309150718416"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6678507992895204" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.017761989342806393" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.07460035523978685" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.0053285968028419185" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.03374777975133215" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.0053285968028419185" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.17939609236234458" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Side" probability="0.0017761989342806395" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/Near/Ahead" probability="0.0017761989342806395" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.0017761989342806395" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.003552397868561279" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.Corner.Theirs" probability="0.003552397868561279" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.003552397868561279" reward="-0.0007928763141953765"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8131868131868132" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.04395604395604396" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.003663003663003663" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.014652014652014652" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.003663003663003663" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.10622710622710622" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/Near/Ahead" probability="0.003663003663003663" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.003663003663003663" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.007326007326007326" reward="-0.0008145517122751344"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.717948717948718" reward="-0.0027842127690636256"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.02564102564102564" reward="-0.0027842127690636256"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.05128205128205128" reward="-0.0027842127690636256"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.15384615384615385" reward="-0.0027842127690636256"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.02564102564102564" reward="-0.0027842127690636256"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.Corner.Theirs" probability="0.02564102564102564" reward="-0.0027842127690636256"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.6896551724137931" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.017241379310344827" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.034482758620689655" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.1896551724137931" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.017241379310344827" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.017241379310344827" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.Corner.Theirs" probability="0.017241379310344827" reward="-0.003908093126467739"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="MatchEnd" probability="0.017241379310344827" reward="-0.003908093126467739"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.007462686567164179" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7164179104477612" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Side" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.05223880597014925" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.009950248756218905" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.01990049751243781" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.007462686567164179" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.15671641791044777" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Side" probability="0.004975124378109453" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.KickOff.Ours" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.004975124378109453" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.0024875621890547263" reward="0.0011170475525036558"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.6" reward="-0.0004643285362052959"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.12" reward="-0.0004643285362052959"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.08" reward="-0.0004643285362052959"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.12" reward="-0.0004643285362052959"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.04" reward="-0.0004643285362052959"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.04" reward="-0.0004643285362052959"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.02631578947368421" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.013157894736842105" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7105263157894737" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Attack/At/Side" probability="0.013157894736842105" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.039473684210526314" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.039473684210526314" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Side" probability="0.013157894736842105" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.05263157894736842" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.KickOff.Ours" probability="0.013157894736842105" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.07894736842105263" reward="-0.000750893656952464"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.058823529411764705" reward="-0.010957069639321701"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6470588235294118" reward="-0.010957069639321701"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.11764705882352941" reward="-0.010957069639321701"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.11764705882352941" reward="-0.010957069639321701"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Ours" probability="0.058823529411764705" reward="-0.010957069639321701"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.021739130434782608" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.3695652173913043" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.10869565217391304" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.2608695652173913" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.13043478260869565" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.021739130434782608" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.043478260869565216" reward="0.0002488854716714124"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.2" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.3333333333333333" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.13333333333333333" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.06666666666666667" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06666666666666667" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.06666666666666667" reward="0.002489731201440783"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.01680672268907563" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5546218487394958" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.04201680672268908" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.008403361344537815" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06722689075630252" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.01680672268907563" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2184873949579832" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.008403361344537815" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.008403361344537815" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.01680672268907563" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.01680672268907563" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.01680672268907563" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.008403361344537815" reward="0.00026781404928053056"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.15" reward="0.0053311755550726515"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.6" reward="0.0053311755550726515"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.15" reward="0.0053311755550726515"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.05" reward="0.0053311755550726515"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.05" reward="0.0053311755550726515"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.3564356435643564" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.21782178217821782" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.18811881188118812" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.0297029702970297" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.07920792079207921" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0297029702970297" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.019801980198019802" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.009900990099009901" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.019801980198019802" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.009900990099009901" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.019801980198019802" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.009900990099009901" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.009900990099009901" reward="-0.004166997098616539"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.36363636363636365" reward="0.00014175489212192775"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.2727272727272727" reward="0.00014175489212192775"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.18181818181818182" reward="0.00014175489212192775"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09090909090909091" reward="0.00014175489212192775"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.09090909090909091" reward="0.00014175489212192775"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.22641509433962265" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Side" probability="0.018867924528301886" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.11320754716981132" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.2830188679245283" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Behind" probability="0.09433962264150944" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.1509433962264151" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.07547169811320754" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.018867924528301886" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.018867924528301886" reward="0.0016487108010493031"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.034482758620689655" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.13793103448275862" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.034482758620689655" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.4482758620689655" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.13793103448275862" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.034482758620689655" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.034482758620689655" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.13793103448275862" reward="-0.0026881698627957366"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.14285714285714285" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.3333333333333333" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.09523809523809523" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.19047619047619047" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.047619047619047616" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.047619047619047616" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Opponent/Defence/Near/Ahead" probability="0.047619047619047616" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.047619047619047616" reward="-0.0009539452802867016"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.002881844380403458" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.023054755043227664" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.020172910662824207" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4755043227665706" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.11815561959654179" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.002881844380403458" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.21613832853025935" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.01440922190201729" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.002881844380403458" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.023054755043227664" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.005763688760806916" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.020172910662824207" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.005763688760806916" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.03170028818443804" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.008645533141210375" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.011527377521613832" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005763688760806916" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.002881844380403458" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.005763688760806916" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.002881844380403458" reward="0.0004182253734291608"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.014492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.043478260869565216" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.028985507246376812" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.4492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.07246376811594203" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2753623188405797" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.014492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.014492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.014492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.043478260869565216" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.014492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.014492753623188406" reward="0.0005284960514426568"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.01639344262295082" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.01639344262295082" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.20491803278688525" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.319672131147541" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.01639344262295082" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.20491803278688525" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.10655737704918032" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.00819672131147541" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02459016393442623" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.03278688524590164" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.00819672131147541" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Behind" probability="0.00819672131147541" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.00819672131147541" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.01639344262295082" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.Corner.Theirs" probability="0.00819672131147541" reward="0.0010233379433450304"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Near/Side" probability="0.16666666666666666" reward="0.0009161623765868218"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Near/Behind" probability="0.3333333333333333" reward="0.0009161623765868218"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.08333333333333333" reward="0.0009161623765868218"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.16666666666666666" reward="0.0009161623765868218"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Midfield/Near/Side" probability="0.08333333333333333" reward="0.0009161623765868218"/>
  <transition from="Teammate/Defence/Near/Behind" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16666666666666666" reward="0.0009161623765868218"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.1652892561983471" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6694214876033058" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.01652892561983471" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Behind" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.03305785123966942" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Behind" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.024793388429752067" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Side" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.03305785123966942" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.008264462809917356" reward="-0.0035843207274287884"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.001652892561983471" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.003305785123966942" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.1487603305785124" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.008264462809917356" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.001652892561983471" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6413223140495867" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.024793388429752067" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.01487603305785124" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.01652892561983471" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.024793388429752067" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.001652892561983471" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.001652892561983471" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.07603305785123966" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.006611570247933884" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.003305785123966942" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.001652892561983471" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.006611570247933884" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.006611570247933884" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Theirs" probability="0.0049586776859504135" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.0049586776859504135" reward="0.0005498576825377939"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01092896174863388" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.01092896174863388" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7868852459016393" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.00546448087431694" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.03825136612021858" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.00546448087431694" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03278688524590164" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.00546448087431694" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.00546448087431694" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03278688524590164" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03278688524590164" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.01092896174863388" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.01639344262295082" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.00546448087431694" reward="-0.00018648623076634126"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.053763440860215055" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.010752688172043012" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7741935483870968" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.021505376344086023" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.021505376344086023" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.053763440860215055" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.010752688172043012" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.053763440860215055" reward="-0.0018856392288705295"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0136986301369863" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.0273972602739726" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.0136986301369863" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.5205479452054794" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.2876712328767123" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0136986301369863" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.0136986301369863" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0547945205479452" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.0273972602739726" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0136986301369863" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0136986301369863" reward="0.0008893726739031041"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.045454545454545456" reward="0.0013559956469140653"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.5454545454545454" reward="0.0013559956469140653"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.2727272727272727" reward="0.0013559956469140653"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.045454545454545456" reward="0.0013559956469140653"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.045454545454545456" reward="0.0013559956469140653"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.045454545454545456" reward="0.0013559956469140653"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.15789473684210525" reward="-0.0015197421874087037"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7368421052631579" reward="-0.0015197421874087037"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.10526315789473684" reward="-0.0015197421874087037"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03248259860788863" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.002320185614849188" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.7517401392111369" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.002320185614849188" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.002320185614849188" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.004640371229698376" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.14385150812064965" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03480278422273782" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.004640371229698376" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.002320185614849188" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.002320185614849188" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0069605568445475635" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0069605568445475635" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.002320185614849188" reward="0.0004127299608795722"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.1111111111111111" reward="0.00030998900629121743"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.5555555555555556" reward="0.00030998900629121743"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.037037037037037035" reward="0.00030998900629121743"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.18518518518518517" reward="0.00030998900629121743"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.07407407407407407" reward="0.00030998900629121743"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.037037037037037035" reward="0.00030998900629121743"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.5" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.038461538461538464" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.15384615384615385" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.038461538461538464" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.038461538461538464" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.038461538461538464" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.11538461538461539" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.038461538461538464" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.038461538461538464" reward="8.349907493500392e-05"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.36363636363636365" reward="-0.009178977864017524"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.2727272727272727" reward="-0.009178977864017524"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.18181818181818182" reward="-0.009178977864017524"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.09090909090909091" reward="-0.009178977864017524"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Opponent/Midfield/At/Side" probability="0.09090909090909091" reward="-0.009178977864017524"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.05263157894736842" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.2631578947368421" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2631578947368421" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.2631578947368421" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Opponent/Midfield/At/Side" probability="0.05263157894736842" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.05263157894736842" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.05263157894736842" reward="0.003618597848619537"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.375" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.125" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.125" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="-0.001444774847040545"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.09090909090909091" reward="-0.0005250011085052513"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.36363636363636365" reward="-0.0005250011085052513"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.36363636363636365" reward="-0.0005250011085052513"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.18181818181818182" reward="-0.0005250011085052513"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.014285714285714285" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.014285714285714285" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.014285714285714285" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.023809523809523808" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Behind" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4142857142857143" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.07142857142857142" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.009523809523809525" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2571428571428571" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.009523809523809525" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.06666666666666667" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.01904761904761905" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.004761904761904762" reward="7.536995489648814e-05"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/At/Side" probability="0.07142857142857142" reward="-0.005899161082664357"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.07142857142857142" reward="-0.005899161082664357"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.5714285714285714" reward="-0.005899161082664357"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.21428571428571427" reward="-0.005899161082664357"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.005899161082664357"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.018867924528301886" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.018867924528301886" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.22641509433962265" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.22641509433962265" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.018867924528301886" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3018867924528302" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.07547169811320754" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.018867924528301886" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.018867924528301886" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.07547169811320754" reward="-0.00031512597665058406"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.041666666666666664" reward="-0.0005580211126183637"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.125" reward="-0.0005580211126183637"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6666666666666666" reward="-0.0005580211126183637"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.0005580211126183637"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.041666666666666664" reward="-0.0005580211126183637"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.041666666666666664" reward="-0.0005580211126183637"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.005128205128205128" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.01282051282051282" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.03076923076923077" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Behind" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.1564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.010256410256410256" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Behind" probability="0.005128205128205128" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.5564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.020512820512820513" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.005128205128205128" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.007692307692307693" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.010256410256410256" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.12307692307692308" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.007692307692307693" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.005128205128205128" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.01282051282051282" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.007692307692307693" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Theirs" probability="0.002564102564102564" reward="0.00017168968637962687"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.003745318352059925" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.00749063670411985" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.003745318352059925" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.003745318352059925" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8764044943820225" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.018726591760299626" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.04119850187265917" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.003745318352059925" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0149812734082397" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.018726591760299626" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.003745318352059925" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.003745318352059925" reward="-0.0014389086295537312"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.014084507042253521" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.04225352112676056" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.014084507042253521" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7887323943661971" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.014084507042253521" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.028169014084507043" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.04225352112676056" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.056338028169014086" reward="-0.0006634893229958043"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.03333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.06666666666666667" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.03333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Side" probability="0.03333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.03333333333333333" reward="0.0005561268134648961"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.09090909090909091" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.030303030303030304" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.15151515151515152" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.6060606060606061" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.06060606060606061" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.030303030303030304" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.030303030303030304" reward="0.0018815135175684085"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.015384615384615385" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.9179487179487179" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03076923076923077" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.005128205128205128" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.005128205128205128" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.020512820512820513" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.005128205128205128" reward="-0.0008492220261215057"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.10344827586206896" reward="0.0002063308161870514"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.7241379310344828" reward="0.0002063308161870514"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.034482758620689655" reward="0.0002063308161870514"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.10344827586206896" reward="0.0002063308161870514"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Theirs" probability="0.034482758620689655" reward="0.0002063308161870514"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.3333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.16666666666666666" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.08333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.08333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.08333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.08333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.08333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.08333333333333333" reward="-0.009430219740177893"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.2608695652173913" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.043478260869565216" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.2608695652173913" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.043478260869565216" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Side" probability="0.043478260869565216" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.2608695652173913" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.043478260869565216" reward="-0.00033602636307450374"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.13043478260869565" reward="-0.006403585018351059"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="-0.006403585018351059"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.8260869565217391" reward="-0.006403585018351059"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.26666666666666666" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.02666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.013333333333333334" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.02666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.30666666666666664" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.04" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.14666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.013333333333333334" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.02666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.013333333333333334" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.06666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.02666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.02666666666666667" reward="-3.3511475632477426e-05"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.09090909090909091" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.09090909090909091" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.18181818181818182" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.09090909090909091" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.18181818181818182" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.045454545454545456" reward="0.0016286827806136868"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.023622047244094488" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.023622047244094488" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.06299212598425197" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.06299212598425197" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.5039370078740157" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.031496062992125984" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.023622047244094488" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.07874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.023622047244094488" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.015748031496062992" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.031496062992125984" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.047244094488188976" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.015748031496062992" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.007874015748031496" reward="-0.0023409142240582146"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.037037037037037035" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.018518518518518517" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.018518518518518517" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.48148148148148145" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.07407407407407407" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.24074074074074073" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.018518518518518517" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.037037037037037035" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.018518518518518517" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.037037037037037035" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.018518518518518517" reward="-0.0003773670929707135"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="-0.006514712194782819"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/At/Ahead" probability="0.1" reward="-0.006514712194782819"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.4" reward="-0.006514712194782819"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.1" reward="-0.006514712194782819"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="-0.006514712194782819"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.1" reward="-0.006514712194782819"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.02040816326530612" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.02040816326530612" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.04081632653061224" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.08163265306122448" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.16326530612244897" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.1836734693877551" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.02040816326530612" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.061224489795918366" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.1836734693877551" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.02040816326530612" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.061224489795918366" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.02040816326530612" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.04081632653061224" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.08163265306122448" reward="-0.0067656589024824255"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.05263157894736842" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.21052631578947367" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.21052631578947367" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.2631578947368421" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.10526315789473684" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.05263157894736842" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.10526315789473684" reward="-0.01625026677740924"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.21052631578947367" reward="-0.006709731111628895"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.10526315789473684" reward="-0.006709731111628895"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.10526315789473684" reward="-0.006709731111628895"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.3684210526315789" reward="-0.006709731111628895"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.10526315789473684" reward="-0.006709731111628895"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.10526315789473684" reward="-0.006709731111628895"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.07216494845360824" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.010309278350515464" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.020618556701030927" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.010309278350515464" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.08247422680412371" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.020618556701030927" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.041237113402061855" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.4742268041237113" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.09278350515463918" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.020618556701030927" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.010309278350515464" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.020618556701030927" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.030927835051546393" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.041237113402061855" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.010309278350515464" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.041237113402061855" reward="-0.004276174046918286"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.0045662100456621" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0502283105022831" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.0136986301369863" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.0045662100456621" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.0045662100456621" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.0730593607305936" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.0182648401826484" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.0136986301369863" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5388127853881278" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.0365296803652968" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0502283105022831" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Side" probability="0.0045662100456621" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.0091324200913242" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0091324200913242" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0365296803652968" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0045662100456621" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0091324200913242" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0273972602739726" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.0547945205479452" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0228310502283105" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.0091324200913242" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0045662100456621" reward="-0.0026127304796352887"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.024096385542168676" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.060240963855421686" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.8072289156626506" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.012048192771084338" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.03614457831325301" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.012048192771084338" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.024096385542168676" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.012048192771084338" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.012048192771084338" reward="-0.0011382791570079928"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="-0.0016711942912389418"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.1" reward="-0.0016711942912389418"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.1" reward="-0.0016711942912389418"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.6" reward="-0.0016711942912389418"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.03508771929824561" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.03508771929824561" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.03508771929824561" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.017543859649122806" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2631578947368421" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.17543859649122806" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.03508771929824561" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03508771929824561" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.017543859649122806" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.03508771929824561" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.2982456140350877" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.017543859649122806" reward="-0.005486577747389108"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.034482758620689655" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.034482758620689655" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Opponent/Attack/Far/Ahead" probability="0.034482758620689655" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.3448275862068966" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.034482758620689655" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.034482758620689655" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.20689655172413793" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.1724137931034483" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.06896551724137931" reward="-0.0011475221314256685"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.034482758620689655" reward="-0.0011475221314256685"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4298245614035088" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.008771929824561403" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.08771929824561403" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.017543859649122806" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.043859649122807015" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.017543859649122806" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.05263157894736842" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.008771929824561403" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.18421052631578946" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.017543859649122806" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.008771929824561403" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.07017543859649122" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.043859649122807015" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.008771929824561403" reward="-0.0009541719985398433"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.1958762886597938" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.010309278350515464" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.3917525773195876" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.3402061855670103" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.010309278350515464" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.030927835051546393" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.010309278350515464" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.010309278350515464" reward="0.01047686114948941"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.11538461538461539" reward="0.0029061902441571653"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.6153846153846154" reward="0.0029061902441571653"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.15384615384615385" reward="0.0029061902441571653"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.038461538461538464" reward="0.0029061902441571653"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.038461538461538464" reward="0.0029061902441571653"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.038461538461538464" reward="0.0029061902441571653"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.007751937984496124" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.16279069767441862" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.015503875968992248" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.007751937984496124" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.4186046511627907" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.2558139534883721" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.007751937984496124" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.03875968992248062" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.007751937984496124" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.023255813953488372" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03875968992248062" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.015503875968992248" reward="0.006879728364280157"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2" reward="0.003985671303004225"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.6" reward="0.003985671303004225"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1" reward="0.003985671303004225"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.1" reward="0.003985671303004225"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.008064516129032258" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.08064516129032258" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.016129032258064516" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.04838709677419355" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6693548387096774" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.03225806451612903" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.008064516129032258" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.024193548387096774" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.008064516129032258" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.04032258064516129" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.06451612903225806" reward="0.00140853538168816"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.05263157894736842" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.10526315789473684" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.631578947368421" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.02631578947368421" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.02631578947368421" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.07894736842105263" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.02631578947368421" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.05263157894736842" reward="0.0011279084203249666"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.056672760511883" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.04570383912248629" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.720292504570384" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.027422303473491772" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0018281535648994515" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.003656307129798903" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.003656307129798903" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.003656307129798903" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.04570383912248629" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.04753199268738574" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.025594149908592323" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.007312614259597806" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.003656307129798903" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.007312614259597806" reward="0.0020221205929186565"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.003484320557491289" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.08013937282229965" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.003484320557491289" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.013937282229965157" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.059233449477351915" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.6759581881533101" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0313588850174216" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.006968641114982578" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.003484320557491289" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.020905923344947737" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.04878048780487805" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.0313588850174216" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.020905923344947737" reward="-0.0018253565496548418"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.03125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Behind" probability="0.03125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.59375" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.09375" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.03125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.03125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.Corner.Ours" probability="0.03125" reward="0.001303187019039694"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="-0.001298217947852239"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Side" probability="0.1" reward="-0.001298217947852239"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.7" reward="-0.001298217947852239"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.1" reward="-0.001298217947852239"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.09523809523809523" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.047619047619047616" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.2857142857142857" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.047619047619047616" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.047619047619047616" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.09523809523809523" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.09523809523809523" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.23809523809523808" reward="-0.0053188200210866465"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.047619047619047616" reward="-0.0053188200210866465"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.3373493975903614" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.012048192771084338" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.012048192771084338" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.012048192771084338" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.012048192771084338" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.04819277108433735" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.024096385542168676" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.1927710843373494" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.1927710843373494" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.03614457831325301" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.03614457831325301" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.08433734939759036" reward="0.006401042602530634"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.1" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.05" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.05" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.1" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.05" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.15" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.15" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.1" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.1" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.05" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.05" reward="0.0032580307309969525"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.017341040462427744" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.011560693641618497" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.04046242774566474" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Side" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06358381502890173" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.023121387283236993" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.023121387283236993" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.44508670520231214" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.028901734104046242" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.1791907514450867" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.011560693641618497" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.023121387283236993" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.005780346820809248" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.023121387283236993" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.023121387283236993" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.017341040462427744" reward="0.009184146248043633"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.10810810810810811" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.05405405405405406" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.013513513513513514" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.013513513513513514" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.013513513513513514" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.527027027027027" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.013513513513513514" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.14864864864864866" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.013513513513513514" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.02702702702702703" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.DroppedBall" probability="0.013513513513513514" reward="0.00747301491977952"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.09090909090909091" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Behind" probability="0.09090909090909091" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.45454545454545453" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.09090909090909091" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.09090909090909091" reward="-0.00027118651549575196"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06896551724137931" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Behind" probability="0.034482758620689655" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.034482758620689655" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.034482758620689655" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.06896551724137931" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.034482758620689655" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.27586206896551724" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.20689655172413793" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.06896551724137931" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.06896551724137931" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.10344827586206896" reward="0.004620534606267168"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.08333333333333333" reward="0.0021964085609285804"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.3333333333333333" reward="0.0021964085609285804"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.3333333333333333" reward="0.0021964085609285804"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.08333333333333333" reward="0.0021964085609285804"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.16666666666666666" reward="0.0021964085609285804"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.0012349819525042797"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.041666666666666664" reward="-0.0012349819525042797"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.10416666666666667" reward="-0.0012349819525042797"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.020833333333333332" reward="-0.0012349819525042797"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.6458333333333334" reward="-0.0012349819525042797"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.14583333333333334" reward="-0.0012349819525042797"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.011976047904191617" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.05389221556886228" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.023952095808383235" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.041916167664670656" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.011976047904191617" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.05389221556886228" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.592814371257485" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.005988023952095809" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.11377245508982035" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.011976047904191617" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.011976047904191617" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.029940119760479042" reward="0.002114423887150334"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07749077490774908" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0036900369003690036" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.012915129151291513" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.005535055350553505" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.007380073800738007" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.00922509225092251" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.005535055350553505" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.04797047970479705" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.01107011070110701" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.6254612546125461" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.016605166051660517" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.1014760147601476" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0036900369003690036" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.00922509225092251" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.027675276752767528" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.012915129151291513" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.0036900369003690036" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.0018450184501845018" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.005535055350553505" reward="0.0005865827562561721"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.00539572382911914"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.045454545454545456" reward="0.00539572382911914"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.045454545454545456" reward="0.00539572382911914"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5454545454545454" reward="0.00539572382911914"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.22727272727272727" reward="0.00539572382911914"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.045454545454545456" reward="0.00539572382911914"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.3125" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.25" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.0625" reward="0.005116132534421084"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03225806451612903" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.03225806451612903" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Side" probability="0.03225806451612903" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.03225806451612903" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.03225806451612903" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5161290322580645" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.16129032258064516" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.12903225806451613" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.03225806451612903" reward="0.0025261471739281755"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.03225806451612903" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.16129032258064516" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.03225806451612903" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.0967741935483871" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.03225806451612903" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.3225806451612903" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.03225806451612903" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0967741935483871" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.06451612903225806" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0967741935483871" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.03225806451612903" reward="-0.014232596428757646"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.007434944237918215" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.007434944237918215" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.06691449814126393" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.0037174721189591076" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0037174721189591076" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.11524163568773234" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.007434944237918215" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6319702602230484" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.022304832713754646" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.040892193308550186" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.03717472118959108" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02973977695167286" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.01858736059479554" reward="-0.007740690810406062"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.007434944237918215" reward="-0.007740690810406062"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.027777777777777776" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.39814814814814814" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.027777777777777776" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.2222222222222222" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.1388888888888889" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.009259259259259259" reward="0.06762239849778401"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.013157894736842105" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.14473684210526316" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.14473684210526316" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.05263157894736842" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.27631578947368424" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.02631578947368421" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.013157894736842105" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.013157894736842105" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.2631578947368421" reward="-0.08515792737381948"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.05263157894736842" reward="-0.08515792737381948"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.014925373134328358" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.011194029850746268" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.011194029850746268" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.048507462686567165" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.08208955223880597" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.011194029850746268" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Behind" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.018656716417910446" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Behind" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.055970149253731345" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.011194029850746268" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.033582089552238806" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.07462686567164178" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.026119402985074626" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.09328358208955224" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.09328358208955224" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.018656716417910446" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.08955223880597014" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.03731343283582089" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.0037313432835820895" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.06343283582089553" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.026119402985074626" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.018656716417910446" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.018656716417910446" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.018656716417910446" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.007462686567164179" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.014925373134328358" reward="0.05117914513531938"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.027472527472527472" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.01098901098901099" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.019230769230769232" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.038461538461538464" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.03571428571428571" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.008241758241758242" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.11263736263736264" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.0521978021978022" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.03296703296703297" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.03571428571428571" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.02197802197802198" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.008241758241758242" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.008241758241758242" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Near/Ahead" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.013736263736263736" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.005494505494505495" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.005494505494505495" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Side" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Behind" probability="0.0027472527472527475" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.04395604395604396" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.005494505494505495" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.005494505494505495" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.013736263736263736" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.13186813186813187" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.008241758241758242" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.07142857142857142" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.04395604395604396" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.10714285714285714" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.019230769230769232" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.01098901098901099" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.04395604395604396" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.01098901098901099" reward="-0.10340855133395833"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.019230769230769232" reward="-0.10340855133395833"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.007352941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.03676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.022058823529411766" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.007352941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.4227941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.07352941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Behind" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.07720588235294118" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.014705882352941176" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.011029411764705883" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.01838235294117647" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.01838235294117647" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.011029411764705883" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.007352941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.007352941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.007352941176470588" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.003676470588235294" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.01838235294117647" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.029411764705882353" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.058823529411764705" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.01838235294117647" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.08455882352941177" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.01838235294117647" reward="0.03921230334202962"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.008064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.008064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03225806451612903" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.016129032258064516" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Behind" probability="0.008064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.33064516129032256" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.056451612903225805" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.008064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.008064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.04032258064516129" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.016129032258064516" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.08064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.03225806451612903" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.008064516129032258" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0967741935483871" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.14516129032258066" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.016129032258064516" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.07258064516129033" reward="-0.04380985030490792"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.016129032258064516" reward="-0.04380985030490792"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.004761904761904762" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.03333333333333333" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.011904761904761904" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.009523809523809525" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.016666666666666666" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.03333333333333333" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.011904761904761904" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05952380952380952" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.009523809523809525" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.02142857142857143" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.009523809523809525" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.011904761904761904" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.02619047619047619" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.05476190476190476" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.04047619047619048" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.07380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.007142857142857143" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.05714285714285714" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.023809523809523808" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.011904761904761904" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.009523809523809525" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.009523809523809525" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.05476190476190476" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.06666666666666667" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.01904761904761905" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.002380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.20238095238095238" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.007142857142857143" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.0380952380952381" reward="0.06340283975115511"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03773584905660377" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.007861635220125786" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0047169811320754715" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.025157232704402517" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.007861635220125786" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.04874213836477988" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.04716981132075472" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.018867924528301886" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05345911949685535" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.0330188679245283" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.014150943396226415" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Behind" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/At/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.018867924528301886" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0047169811320754715" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.0110062893081761" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.0047169811320754715" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.014150943396226415" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Side" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Behind" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.0047169811320754715" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.14622641509433962" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.012578616352201259" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.0110062893081761" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0047169811320754715" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.0015723270440251573" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.012578616352201259" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.01729559748427673" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0330188679245283" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.09119496855345911" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.0959119496855346" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.10534591194968554" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.009433962264150943" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.006289308176100629" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.DroppedBall" probability="0.012578616352201259" reward="-0.04060594378909242"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.018867924528301886" reward="-0.04060594378909242"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.019230769230769232" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.019230769230769232" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.019230769230769232" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.038461538461538464" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.019230769230769232" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.19230769230769232" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.15384615384615385" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.23076923076923078" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.07692307692307693" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.07692307692307693" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.11538461538461539" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.038461538461538464" reward="0.031833265923662195"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.05851063829787234" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.015957446808510637" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.06382978723404255" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.0425531914893617" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.031914893617021274" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.005319148936170213" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.0425531914893617" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0425531914893617" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.14893617021276595" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.48936170212765956" reward="-0.03063295192145734"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.02127659574468085" reward="-0.03063295192145734"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Me/Defence/At/Ahead" probability="0.10714285714285714" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.03571428571428571" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/At/Side" probability="0.03571428571428571" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.10714285714285714" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.03571428571428571" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Opponent/Defence/Mid/Side" probability="0.03571428571428571" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03571428571428571" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Attack/Near/Side" probability="0.03571428571428571" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.10714285714285714" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.07142857142857142" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.10714285714285714" reward="-0.01787449487976839"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.14285714285714285" reward="-0.01787449487976839"/>
</coulomb-mdp>
