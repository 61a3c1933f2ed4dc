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
  <state name="Teammate/Attack/Near/Behind" terminal="true"/>
  <state name="Teammate/Attack/Mid/Ahead"/>
  <state name="Teammate/Attack/Mid/Side"/>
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
  <state name="Opponent/Midfield/Mid/Ahead"/>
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
  <state name="Stoppage.Penalty.Theirs"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6866840731070496" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.015665796344647518" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.0391644908616188" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.010443864229765013" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.03655352480417755" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.013054830287206266" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.0026109660574412533" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.17232375979112272" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.007832898172323759" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.KickOff.Theirs" probability="0.0026109660574412533" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.005221932114882507" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.005221932114882507" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.0026109660574412533" reward="0.0030472437423990544"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.75" reward="0.0006351158443695543"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.08333333333333333" reward="0.0006351158443695543"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.16666666666666666" reward="0.0006351158443695543"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.8" reward="-0.006634976802110146"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Teammate/Attack/At/Ahead" probability="0.06666666666666667" reward="-0.006634976802110146"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.13333333333333333" reward="-0.006634976802110146"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.72" reward="0.002086151635887586"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Teammate/Attack/At/Ahead" probability="0.04" reward="0.002086151635887586"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.16" reward="0.002086151635887586"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.04" reward="0.002086151635887586"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.04" reward="0.002086151635887586"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7457627118644068" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.003389830508474576" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.015254237288135594" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.003389830508474576" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.03220338983050847" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.005084745762711864" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.18135593220338983" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.005084745762711864" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Ours" probability="0.001694915254237288" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Stoppage.Corner.Theirs" probability="0.003389830508474576" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.003389830508474576" reward="-0.0012332685026009674"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7222222222222222" reward="-0.0022730466318370327"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.037037037037037035" reward="-0.0022730466318370327"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.037037037037037035" reward="-0.0022730466318370327"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.037037037037037035" reward="-0.0022730466318370327"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.16666666666666666" reward="-0.0022730466318370327"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7948717948717948" reward="-0.002890725420488633"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.02564102564102564" reward="-0.002890725420488633"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.1282051282051282" reward="-0.002890725420488633"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.05128205128205128" reward="-0.002890725420488633"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.7432432432432432" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.02702702702702703" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.02702702702702703" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.08108108108108109" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.013513513513513514" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.02702702702702703" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Ours" probability="0.013513513513513514" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.05405405405405406" reward="-0.0020138258639812254"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.Corner.Theirs" probability="0.013513513513513514" reward="-0.0020138258639812254"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.008445903598491202"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7391304347826086" reward="-0.008445903598491202"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.043478260869565216" reward="-0.008445903598491202"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.08695652173913043" reward="-0.008445903598491202"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.043478260869565216" reward="-0.008445903598491202"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.ThrowIn.Theirs" probability="0.043478260869565216" reward="-0.008445903598491202"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.021447721179624665" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.00804289544235925" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7613941018766756" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.021447721179624665" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.002680965147453083" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.032171581769437" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.005361930294906166" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.005361930294906166" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.12332439678284182" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.KickOff.Ours" probability="0.005361930294906166" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.00804289544235925" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.002680965147453083" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.002680965147453083" reward="-0.0010964207895668833"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.030927835051546393" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.020618556701030927" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6391752577319587" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.030927835051546393" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.13402061855670103" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Attack/At/Side" probability="0.010309278350515464" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.041237113402061855" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Ours" probability="0.010309278350515464" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.08247422680412371" reward="-0.004702700976514012"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.0379746835443038" reward="0.0013646622644673794"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6835443037974683" reward="0.0013646622644673794"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.06329113924050633" reward="0.0013646622644673794"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.05063291139240506" reward="0.0013646622644673794"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.05063291139240506" reward="0.0013646622644673794"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Ours" probability="0.02531645569620253" reward="0.0013646622644673794"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.08860759493670886" reward="0.0013646622644673794"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.3225806451612903" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.22580645161290322" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.12903225806451613" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.0967741935483871" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.03225806451612903" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Opponent/Attack/At/Side" probability="0.03225806451612903" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.12903225806451613" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.03225806451612903" reward="-0.0028166817775614438"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Me/Attack/At/Ahead" probability="0.15789473684210525" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Side" probability="0.15789473684210525" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.10526315789473684" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.10526315789473684" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Behind" probability="0.05263157894736842" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05263157894736842" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.05263157894736842" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Opponent/Attack/At/Side" probability="0.05263157894736842" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Side" probability="0.21052631578947367" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.05263157894736842" reward="-0.007007771513689441"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.018018018018018018" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.36036036036036034" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.05405405405405406" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Behind" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.17117117117117117" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02702702702702703" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04504504504504504" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.18018018018018017" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.036036036036036036" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.009009009009009009" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.018018018018018018" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.018018018018018018" reward="0.00046302163700571866"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.21052631578947367" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.10526315789473684" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.10526315789473684" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.05263157894736842" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.10526315789473684" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.05263157894736842" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.05263157894736842" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.05263157894736842" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.15789473684210525" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.05263157894736842" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.05263157894736842" reward="-0.00029593634406968535"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.18181818181818182" reward="-0.00042942627786197394"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.45454545454545453" reward="-0.00042942627786197394"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.2727272727272727" reward="-0.00042942627786197394"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.09090909090909091" reward="-0.00042942627786197394"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.5454545454545454" reward="0.00043820746573506095"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.00043820746573506095"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.18181818181818182" reward="0.00043820746573506095"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.18181818181818182" reward="0.00043820746573506095"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.022813688212927757" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6273764258555133" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.0076045627376425855" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08365019011406843" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.015209125475285171" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.17490494296577946" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.0038022813688212928" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0076045627376425855" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.019011406844106463" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0038022813688212928" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.0038022813688212928" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0038022813688212928" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0038022813688212928" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.019011406844106463" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0038022813688212928" reward="0.006117750580238974"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="0.0009940033582080759"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5" reward="0.0009940033582080759"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.1" reward="0.0009940033582080759"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.3" reward="0.0009940033582080759"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.06451612903225806" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.7419354838709677" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.06451612903225806" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.03225806451612903" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03225806451612903" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.03225806451612903" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03225806451612903" reward="-0.0007175544436238634"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.25" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.125" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.0625" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.1875" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.1875" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.0625" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.0625" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Stoppage.Penalty.Theirs" probability="0.0625" reward="-0.0063857670207110905"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.0625" reward="-0.00031222589291765655"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.6875" reward="-0.00031222589291765655"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0625" reward="-0.00031222589291765655"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.0625" reward="-0.00031222589291765655"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.0625" reward="-0.00031222589291765655"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Side" probability="0.0625" reward="-0.00031222589291765655"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.058823529411764705" reward="-0.00150508903824531"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Side" probability="0.11764705882352941" reward="-0.00150508903824531"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.6470588235294118" reward="-0.00150508903824531"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.058823529411764705" reward="-0.00150508903824531"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.058823529411764705" reward="-0.00150508903824531"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.058823529411764705" reward="-0.00150508903824531"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.023255813953488372" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.48172757475083056" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0664451827242525" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2857142857142857" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.013289036544850499" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.023255813953488372" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.019933554817275746" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Behind" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.03322259136212625" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Side" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.006644518272425249" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.009966777408637873" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.GoalKick.Ours" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.006644518272425249" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.Penalty.Theirs" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.0033222591362126247" reward="0.0006784036901668826"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Behind" probability="0.05263157894736842" reward="-0.005062396361662084"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.47368421052631576" reward="-0.005062396361662084"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.10526315789473684" reward="-0.005062396361662084"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2631578947368421" reward="-0.005062396361662084"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05263157894736842" reward="-0.005062396361662084"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.05263157894736842" reward="-0.005062396361662084"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.04225352112676056" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2112676056338028" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.2535211267605634" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22535211267605634" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.08450704225352113" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.014084507042253521" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.028169014084507043" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04225352112676056" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Ahead" probability="0.014084507042253521" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.056338028169014086" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.028169014084507043" reward="0.002712929905740102"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.14285714285714285" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.015873015873015872" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.7063492063492064" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.007936507936507936" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.023809523809523808" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.023809523809523808" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.007936507936507936" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.023809523809523808" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.031746031746031744" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.Penalty.Theirs" probability="0.007936507936507936" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.007936507936507936" reward="2.2811214321757582e-05"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.13402061855670103" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.010309278350515464" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6529209621993127" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.027491408934707903" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Behind" probability="0.003436426116838488" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.010309278350515464" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.003436426116838488" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.006872852233676976" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.027491408934707903" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.003436426116838488" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.003436426116838488" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.06872852233676977" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.006872852233676976" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.003436426116838488" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.01718213058419244" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.003436426116838488" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.010309278350515464" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Theirs" probability="0.006872852233676976" reward="-0.0016240331191209982"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.028708133971291867" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8325358851674641" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.004784688995215311" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.05263157894736842" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03827751196172249" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.019138755980861243" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.004784688995215311" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.009569377990430622" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.009569377990430622" reward="-0.004473736929810121"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.010638297872340425" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.0035460992907801418" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.7943262411347518" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.0035460992907801418" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.03368794326241135" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.0017730496453900709" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.03368794326241135" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.0017730496453900709" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.0017730496453900709" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.051418439716312055" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.0035460992907801418" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0070921985815602835" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.0035460992907801418" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.010638297872340425" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.03546099290780142" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Ours" probability="0.0017730496453900709" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.Corner.Theirs" probability="0.0017730496453900709" reward="0.000529175452393588"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02127659574468085" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.0425531914893617" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.46808510638297873" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.3404255319148936" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06382978723404255" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.02127659574468085" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.02127659574468085" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02127659574468085" reward="0.0011911805675571961"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06779661016949153" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6610169491525424" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.00847457627118644" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.1016949152542373" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.09322033898305085" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.05084745762711865" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.00847457627118644" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.00847457627118644" reward="0.0012830402371154822"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.041401273885350316" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.6592356687898089" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.0031847133757961785" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.009554140127388535" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.1305732484076433" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.12738853503184713" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.0031847133757961785" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.006369426751592357" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.009554140127388535" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.006369426751592357" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.0031847133757961785" reward="0.0025583412828404594"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.07246376811594203" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6666666666666666" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.014492753623188406" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.014492753623188406" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.11594202898550725" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.07246376811594203" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.014492753623188406" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.028985507246376812" reward="-0.00047823424315035983"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.03614457831325301" reward="0.001937926052596036"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6265060240963856" reward="0.001937926052596036"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.012048192771084338" reward="0.001937926052596036"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1566265060240964" reward="0.001937926052596036"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.10843373493975904" reward="0.001937926052596036"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.012048192771084338" reward="0.001937926052596036"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.04819277108433735" reward="0.001937926052596036"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.19230769230769232" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.019230769230769232" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.019230769230769232" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.17307692307692307" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.07692307692307693" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.21153846153846154" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.1346153846153846" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.11538461538461539" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.019230769230769232" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.038461538461538464" reward="-0.002113190048441708"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.045454545454545456" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.13636363636363635" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.045454545454545456" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.09090909090909091" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.4090909090909091" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.045454545454545456" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.045454545454545456" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.09090909090909091" reward="0.0005661128108501677"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.08333333333333333" reward="0.0017198730927308642"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.08333333333333333" reward="0.0017198730927308642"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.4166666666666667" reward="0.0017198730927308642"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.08333333333333333" reward="0.0017198730927308642"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.3333333333333333" reward="0.0017198730927308642"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.020080321285140562" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.012048192771084338" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.008032128514056224" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.004016064257028112" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.040160642570281124" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.004016064257028112" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.012048192771084338" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.012048192771084338" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.024096385542168676" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.357429718875502" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.060240963855421686" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.008032128514056224" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2971887550200803" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.004016064257028112" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.008032128514056224" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.07630522088353414" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.004016064257028112" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.020080321285140562" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.012048192771084338" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.004016064257028112" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.008032128514056224" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.004016064257028112" reward="-0.0006479051124086111"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.02" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.24" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.18" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.26" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.04" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Attack/Near/Ahead" probability="0.02" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.14" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.06" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="MatchEnd" probability="0.02" reward="-0.00014866830391078206"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.012102874432677761" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.0015128593040847202" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.02118003025718608" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.012102874432677761" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0015128593040847202" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.03177004538577912" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.0015128593040847202" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.0030257186081694403" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.11951588502269289" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.007564296520423601" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.6127080181543116" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.01361573373676248" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.006051437216338881" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0030257186081694403" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0030257186081694403" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.11195158850226929" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.0015128593040847202" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.0045385779122541605" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.0030257186081694403" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.0030257186081694403" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.01664145234493192" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0045385779122541605" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.Penalty.Theirs" probability="0.0015128593040847202" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.0030257186081694403" reward="0.0007644279438029484"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.02564102564102564" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.02564102564102564" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.15384615384615385" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6410256410256411" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.05128205128205128" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.02564102564102564" reward="-0.004883421397729332"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.003787878787878788" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.01893939393939394" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.003787878787878788" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.007575757575757576" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8295454545454546" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.007575757575757576" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03787878787878788" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.04924242424242424" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.022727272727272728" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.007575757575757576" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.011363636363636364" reward="-0.0016796598494637524"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.023809523809523808" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.07142857142857142" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7142857142857143" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.023809523809523808" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.09523809523809523" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.047619047619047616" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.023809523809523808" reward="0.000465776275217774"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.03125" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.03125" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03125" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.0625" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.5" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.21875" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03125" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.0625" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.03125" reward="-0.003917292682547388"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.08" reward="0.001908078379711718"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.08" reward="0.001908078379711718"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.68" reward="0.001908078379711718"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.16" reward="0.001908078379711718"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.016" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.08" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.008" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.752" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.008" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.08" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Side" probability="0.008" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.024" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.016" reward="0.0006499891178130501"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.Penalty.Theirs" probability="0.008" reward="0.0006499891178130501"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.23529411764705882" reward="-0.005667061166806132"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.058823529411764705" reward="-0.005667061166806132"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.11764705882352941" reward="-0.005667061166806132"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.4117647058823529" reward="-0.005667061166806132"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.11764705882352941" reward="-0.005667061166806132"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.058823529411764705" reward="-0.005667061166806132"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.2" reward="-0.005129822740972181"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.15" reward="-0.005129822740972181"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.2" reward="-0.005129822740972181"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.05" reward="-0.005129822740972181"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.3" reward="-0.005129822740972181"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.05" reward="-0.005129822740972181"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Stoppage.Penalty.Theirs" probability="0.05" reward="-0.005129822740972181"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.26666666666666666" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.13333333333333333" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.13333333333333333" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.2" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.06666666666666667" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.13333333333333333" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.06666666666666667" reward="0.00017493834560648012"/>
  <transition from="Opponent/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="1.1476677951997774e-06"/>
  <transition from="Opponent/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.1" reward="1.1476677951997774e-06"/>
  <transition from="Opponent/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="1.1476677951997774e-06"/>
  <transition from="Opponent/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.7" reward="1.1476677951997774e-06"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.17647058823529413" reward="-0.001075553868057506"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.17647058823529413" reward="-0.001075553868057506"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6470588235294118" reward="-0.001075553868057506"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.325" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.05" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.008333333333333333" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.008333333333333333" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.05" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.008333333333333333" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.24166666666666667" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.21666666666666667" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.016666666666666666" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.008333333333333333" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.008333333333333333" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.016666666666666666" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.016666666666666666" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.025" reward="0.002796168453435213"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.13333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.16666666666666666" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.06666666666666667" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.03333333333333333" reward="0.0031352469191786004"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.07142857142857142" reward="-0.007814064246843607"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.14285714285714285" reward="-0.007814064246843607"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.21428571428571427" reward="-0.007814064246843607"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.35714285714285715" reward="-0.007814064246843607"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.14285714285714285" reward="-0.007814064246843607"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.07142857142857142" reward="-0.007814064246843607"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.03496503496503497" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.013986013986013986" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.04895104895104895" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.04195804195804196" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.5454545454545454" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04195804195804196" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04895104895104895" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.013986013986013986" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.027972027972027972" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.013986013986013986" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.02097902097902098" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.03496503496503497" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.013986013986013986" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Penalty.Ours" probability="0.013986013986013986" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.DroppedBall" probability="0.006993006993006993" reward="0.002132596461425723"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.1" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.02" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.02" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.06" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.02" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.28" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.02" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.04" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.02" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.02" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.08" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.06" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.06" reward="0.00390612822262871"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.07758620689655173" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.017241379310344827" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.47413793103448276" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.07758620689655173" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1724137931034483" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0603448275862069" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.017241379310344827" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.017241379310344827" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.008620689655172414" reward="0.0002491565925805281"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Teammate/Attack/Near/Ahead" probability="0.2727272727272727" reward="-0.0019513472590170285"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/At/Side" probability="0.09090909090909091" reward="-0.0019513472590170285"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.5454545454545454" reward="-0.0019513472590170285"/>
  <transition from="Loose/Attack/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.09090909090909091" reward="-0.0019513472590170285"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Me/Attack/At/Side" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.06944444444444445" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.027777777777777776" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.1111111111111111" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.18055555555555555" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.027777777777777776" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.041666666666666664" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.1388888888888889" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.08333333333333333" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.041666666666666664" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.027777777777777776" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.06944444444444445" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.027777777777777776" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Penalty.Ours" probability="0.013888888888888888" reward="-0.003019954161937954"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.21212121212121213" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.18181818181818182" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.09090909090909091" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.2727272727272727" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.06060606060606061" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.030303030303030304" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.06060606060606061" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.030303030303030304" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.06060606060606061" reward="-0.009859585878570502"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.07428571428571429" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.02" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Far/Ahead" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.005714285714285714" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.005714285714285714" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06571428571428571" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.03142857142857143" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.008571428571428572" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5028571428571429" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.08571428571428572" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.037142857142857144" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.014285714285714285" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.011428571428571429" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.005714285714285714" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.002857142857142857" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.03142857142857143" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.04285714285714286" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.02" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.014285714285714285" reward="0.009616545434522327"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.056338028169014086" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.08450704225352113" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.014084507042253521" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.028169014084507043" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.6619718309859155" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.056338028169014086" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.014084507042253521" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.014084507042253521" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.04225352112676056" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.028169014084507043" reward="-0.002183357211393309"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.016666666666666666" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.008333333333333333" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.008333333333333333" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.10833333333333334" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.025" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.625" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.025" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.041666666666666664" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.008333333333333333" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.016666666666666666" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.025" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.025" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.008333333333333333" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.016666666666666666" reward="0.00015994752572250065"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.058823529411764705" reward="0.0074650704133825485"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.058823529411764705" reward="0.0074650704133825485"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.11764705882352941" reward="0.0074650704133825485"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.6470588235294118" reward="0.0074650704133825485"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.058823529411764705" reward="0.0074650704133825485"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.058823529411764705" reward="0.0074650704133825485"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.04225352112676056" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.028169014084507043" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.22535211267605634" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.2535211267605634" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.056338028169014086" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.2676056338028169" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.014084507042253521" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.028169014084507043" reward="-0.00802871792780247"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2857142857142857" reward="-0.004081574754158427"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.25" reward="-0.004081574754158427"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.07142857142857142" reward="-0.004081574754158427"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.35714285714285715" reward="-0.004081574754158427"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="MatchEnd" probability="0.03571428571428571" reward="-0.004081574754158427"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Teammate/Attack/Near/Side" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Teammate/Attack/Mid/Behind" probability="0.13636363636363635" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Side" probability="0.3181818181818182" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Behind" probability="0.09090909090909091" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Far/Ahead" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Far/Behind" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.FreeKick.Ours" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.13636363636363635" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.Penalty.Ours" probability="0.045454545454545456" reward="-0.008007774307881603"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Opponent/Attack/Far/Ahead" probability="0.03278688524590164" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.01639344262295082" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.5901639344262295" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.06557377049180328" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.01639344262295082" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03278688524590164" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.03278688524590164" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.16393442622950818" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.03278688524590164" reward="-0.0010777422548218832"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.01639344262295082" reward="-0.0010777422548218832"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4805194805194805" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.012987012987012988" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.012987012987012988" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.025974025974025976" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.012987012987012988" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.1038961038961039" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.025974025974025976" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.19480519480519481" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.03896103896103896" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03896103896103896" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.05194805194805195" reward="0.0006702878466539496"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.125" reward="0.0027128203765242067"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.5416666666666666" reward="0.0027128203765242067"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.20833333333333334" reward="0.0027128203765242067"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="0.0027128203765242067"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="0.0027128203765242067"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.20833333333333334" reward="0.004190749671089061"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.4166666666666667" reward="0.004190749671089061"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.2916666666666667" reward="0.004190749671089061"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="0.004190749671089061"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.041666666666666664" reward="0.004190749671089061"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01818181818181818" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22424242424242424" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.006060606060606061" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.3878787878787879" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.30303030303030304" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.006060606060606061" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.006060606060606061" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.006060606060606061" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.006060606060606061" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.012121212121212121" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.024242424242424242" reward="0.005565384817401347"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.07692307692307693" reward="-0.00044483923127432905"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.6923076923076923" reward="-0.00044483923127432905"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.15384615384615385" reward="-0.00044483923127432905"/>
  <transition from="Loose/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.07692307692307693" reward="-0.00044483923127432905"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.024390243902439025" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.04878048780487805" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6341463414634146" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.024390243902439025" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.024390243902439025" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.0975609756097561" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.024390243902439025" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0975609756097561" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.024390243902439025" reward="0.005458673709164682"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.003003003003003003" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.06306306306306306" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.0075075075075075074" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.04504504504504504" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6861861861861862" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.0015015015015015015" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.042042042042042045" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0015015015015015015" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.0075075075075075074" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.0075075075075075074" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.006006006006006006" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.036036036036036036" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.03903903903903904" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.028528528528528527" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.02252252252252252" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Penalty.Ours" probability="0.003003003003003003" reward="0.011250364293859927"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.075" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.005" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.65" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.005" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.05" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.07" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.05" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.045" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.015" reward="0.0044584771881310955"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.008928571428571428" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.08928571428571429" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.017857142857142856" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.026785714285714284" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.6160714285714286" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.07142857142857142" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.008928571428571428" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.008928571428571428" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.008928571428571428" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.008928571428571428" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.017857142857142856" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.05357142857142857" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.03571428571428571" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.026785714285714284" reward="0.010108158763842249"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Opponent/Defence/Far/Side" probability="0.041666666666666664" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.20833333333333334" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.375" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.08333333333333333" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.125" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.041666666666666664" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.08333333333333333" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.041666666666666664" reward="0.0073647636250229265"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.017045454545454544" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.14204545454545456" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.011363636363636364" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.011363636363636364" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.028409090909090908" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.022727272727272728" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.7329545454545454" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.005681818181818182" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.011363636363636364" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.005681818181818182" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.011363636363636364" reward="0.008567498414278953"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.015503875968992248" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.13178294573643412" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Opponent/Defence/Far/Behind" probability="0.015503875968992248" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.015503875968992248" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.046511627906976744" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Side" probability="0.015503875968992248" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.7131782945736435" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.007751937984496124" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.007751937984496124" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Stoppage.Corner.Ours" probability="0.031007751937984496" reward="-0.005207958372891035"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.006756756756756757" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.07432432432432433" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Side" probability="0.02027027027027027" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.006756756756756757" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.060810810810810814" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.02027027027027027" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.6824324324324325" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.006756756756756757" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.013513513513513514" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02027027027027027" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.02027027027027027" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.013513513513513514" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.013513513513513514" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.Corner.Ours" probability="0.04054054054054054" reward="-0.0027134043462634086"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.12" reward="-0.004099555949525424"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Side" probability="0.04" reward="-0.004099555949525424"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.04" reward="-0.004099555949525424"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.76" reward="-0.004099555949525424"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.04" reward="-0.004099555949525424"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.010752688172043012" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.41935483870967744" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.010752688172043012" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0967741935483871" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.010752688172043012" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.021505376344086023" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.010752688172043012" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.08602150537634409" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.010752688172043012" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.010752688172043012" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.16129032258064516" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.07526881720430108" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.021505376344086023" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.021505376344086023" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.03225806451612903" reward="0.0006447619111961359"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.17391304347826086" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.21739130434782608" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.21739130434782608" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.08695652173913043" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.043478260869565216" reward="-0.00015085326942261307"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0205761316872428" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.00823045267489712" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.06584362139917696" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.00823045267489712" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.0205761316872428" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.0411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.00823045267489712" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0205761316872428" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.00823045267489712" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.0411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3991769547325103" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.01646090534979424" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.16872427983539096" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.012345679012345678" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.00411522633744856" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.0205761316872428" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.012345679012345678" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.012345679012345678" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.024691358024691357" reward="0.0053936071014817535"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.03125" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.03125" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.03125" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.03125" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.03125" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.625" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.03125" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.1875" reward="-0.002039997090340018"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.09090909090909091" reward="-0.0001611572672071189"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.2727272727272727" reward="-0.0001611572672071189"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.6363636363636364" reward="-0.0001611572672071189"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.06060606060606061" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.06060606060606061" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.06060606060606061" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.24242424242424243" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.18181818181818182" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.06060606060606061" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.030303030303030304" reward="0.0009839310317022747"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.005964214711729622" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.10337972166998012" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.011928429423459244" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.003976143141153081" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.015904572564612324" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.003976143141153081" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.005964214711729622" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06560636182902585" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.019880715705765408" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5447316103379721" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.003976143141153081" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.1073558648111332" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.0019880715705765406" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.003976143141153081" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.011928429423459244" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.003976143141153081" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.005964214711729622" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.03180914512922465" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.02186878727634195" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.009940357852882704" reward="0.006951394092549682"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.014285714285714285" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.08571428571428572" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.55" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.02857142857142857" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.14285714285714285" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.014285714285714285" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.03571428571428571" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.007142857142857143" reward="0.0011492897957080615"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.10112359550561797" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.033707865168539325" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.6629213483146067" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.12359550561797752" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.011235955056179775" reward="-0.0001451146546289742"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.1891891891891892" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.02702702702702703" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.02702702702702703" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.05405405405405406" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5405405405405406" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.08108108108108109" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.05405405405405406" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.02702702702702703" reward="0.0065452323192635485"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.03125" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.03125" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.03125" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.375" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.125" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.21875" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Side" probability="0.03125" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.09375" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.0625" reward="0.012288105845921065"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.10526315789473684" reward="0.02005966680790378"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.05263157894736842" reward="0.02005966680790378"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.3684210526315789" reward="0.02005966680790378"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.15789473684210525" reward="0.02005966680790378"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.21052631578947367" reward="0.02005966680790378"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.10526315789473684" reward="0.02005966680790378"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.5" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.16666666666666666" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.041666666666666664" reward="-0.004890442624746448"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.03361344537815126" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.07563025210084033" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.008403361344537815" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.008403361344537815" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.01680672268907563" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.07563025210084033" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.008403361344537815" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.4789915966386555" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Side" probability="0.01680672268907563" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.03361344537815126" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.008403361344537815" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.04201680672268908" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.058823529411764705" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.06722689075630252" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.06722689075630252" reward="0.02895572706426013"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.02072538860103627" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.015544041450777202" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.05181347150259067" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0051813471502590676" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.0051813471502590676" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.06217616580310881" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6113989637305699" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.025906735751295335" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.07253886010362694" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.07253886010362694" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.025906735751295335" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.02072538860103627" reward="-0.0036205720168093003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.010362694300518135" reward="-0.0036205720168093003"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.052083333333333336" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.010416666666666666" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.14583333333333334" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.3854166666666667" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.052083333333333336" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.23958333333333334" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.11458333333333333" reward="0.03666885748402158"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05555555555555555" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.2037037037037037" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.16666666666666666" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.009259259259259259" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.06481481481481481" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.25925925925925924" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.009259259259259259" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.018518518518518517" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.018518518518518517" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.1111111111111111" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.037037037037037035" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.009259259259259259" reward="-0.0752577833269731"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="MatchEnd" probability="0.037037037037037035" reward="-0.0752577833269731"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.00949367088607595" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.03164556962025317" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Side" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.015822784810126583" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Behind" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.03164556962025317" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.0981012658227848" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.012658227848101266" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.00949367088607595" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.00949367088607595" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.015822784810126583" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.05063291139240506" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.05063291139240506" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Behind" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.06329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.012658227848101266" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.012658227848101266" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.08544303797468354" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.06962025316455696" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.015822784810126583" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.0949367088607595" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.04430379746835443" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0031645569620253164" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.028481012658227847" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.07278481012658228" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.012658227848101266" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.012658227848101266" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Penalty.Ours" probability="0.006329113924050633" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="MatchEnd" probability="0.012658227848101266" reward="0.07529170919694002"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.018292682926829267" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.01524390243902439" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.018292682926829267" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.006097560975609756" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.06402439024390244" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.042682926829268296" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.01524390243902439" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.11890243902439024" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.04878048780487805" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.024390243902439025" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.009146341463414634" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.021341463414634148" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.006097560975609756" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.021341463414634148" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Behind" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.006097560975609756" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Near/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Midfield/At/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.006097560975609756" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.03048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.006097560975609756" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Near/Behind" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.039634146341463415" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.009146341463414634" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.1798780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.01524390243902439" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.012195121951219513" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.051829268292682924" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.07621951219512195" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.024390243902439025" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.006097560975609756" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.003048780487804878" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.012195121951219513" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.012195121951219513" reward="-0.06000807078389354"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.024390243902439025" reward="-0.06000807078389354"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.007936507936507936" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.003968253968253968" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.023809523809523808" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.04365079365079365" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.011904761904761904" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.3492063492063492" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.06349206349206349" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.003968253968253968" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.011904761904761904" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.003968253968253968" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.007936507936507936" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.06746031746031746" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.003968253968253968" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.015873015873015872" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.011904761904761904" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.023809523809523808" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.007936507936507936" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.003968253968253968" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.007936507936507936" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.007936507936507936" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.003968253968253968" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0992063492063492" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.05952380952380952" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.023809523809523808" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.08333333333333333" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.031746031746031744" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.015873015873015872" reward="0.03950402353798854"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.005319148936170213" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.005319148936170213" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.026595744680851064" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.015957446808510637" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.3776595744680851" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.047872340425531915" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Far/Side" probability="0.005319148936170213" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.10106382978723404" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.010638297872340425" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.005319148936170213" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0797872340425532" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.0425531914893617" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.015957446808510637" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.0797872340425532" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.03723404255319149" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.06914893617021277" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.05319148936170213" reward="-0.036370503295829804"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="MatchEnd" probability="0.02127659574468085" reward="-0.036370503295829804"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.030973451327433628" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.030973451327433628" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.00663716814159292" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.017699115044247787" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Behind" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.033185840707964605" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.09955752212389381" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.017699115044247787" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.061946902654867256" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Defence/Far/Ahead" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.00663716814159292" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.035398230088495575" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Behind" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.07300884955752213" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.00663716814159292" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Far/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.07964601769911504" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.01327433628318584" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.004424778761061947" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Behind" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.061946902654867256" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.008849557522123894" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.00663716814159292" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.017699115044247787" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.01327433628318584" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.046460176991150445" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08849557522123894" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.02654867256637168" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.0022123893805309734" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.06415929203539823" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.011061946902654867" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.008849557522123894" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.DroppedBall" probability="0.008849557522123894" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.017699115044247787" reward="0.06784744252164253"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.020833333333333332" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.011574074074074073" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.011574074074074073" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.032407407407407406" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.016203703703703703" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05324074074074074" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.041666666666666664" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.013888888888888888" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Behind" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.016203703703703703" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.018518518518518517" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Attack/Mid/Side" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Defence/Mid/Behind" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Behind" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.006944444444444444" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.016203703703703703" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.006944444444444444" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Behind" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.006944444444444444" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Behind" probability="0.013888888888888888" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.0023148148148148147" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.13657407407407407" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.009259259259259259" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.018518518518518517" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.013888888888888888" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.004629629629629629" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.009259259259259259" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.02546296296296296" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.027777777777777776" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.0625" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.14814814814814814" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.1111111111111111" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.009259259259259259" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.009259259259259259" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.009259259259259259" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.DroppedBall" probability="0.009259259259259259" reward="-0.05527540171386264"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.020833333333333332" reward="-0.05527540171386264"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.007352941176470588" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.007352941176470588" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.029411764705882353" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.014705882352941176" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.022058823529411766" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.058823529411764705" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.007352941176470588" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.10294117647058823" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.022058823529411766" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Far/Behind" probability="0.007352941176470588" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.17647058823529413" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.007352941176470588" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.09558823529411764" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.022058823529411766" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.014705882352941176" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.04411764705882353" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.029411764705882353" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.10294117647058823" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.22794117647058823" reward="0.037571185475159474"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03125" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.04375" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.01875" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.06875" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.00625" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.00625" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.00625" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.00625" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.00625" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.00625" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.025" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.125" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.175" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.4" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.025" reward="-0.0566181612082899"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.0625" reward="-0.007443118529590532"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0625" reward="-0.007443118529590532"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.3125" reward="-0.007443118529590532"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.125" reward="-0.007443118529590532"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.1875" reward="-0.007443118529590532"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.1875" reward="-0.007443118529590532"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.0625" reward="-0.007443118529590532"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.08333333333333333" reward="-0.016685031576571887"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.08333333333333333" reward="-0.016685031576571887"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.08333333333333333" reward="-0.016685031576571887"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.08333333333333333" reward="-0.016685031576571887"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.16666666666666666" reward="-0.016685031576571887"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.16666666666666666" reward="-0.016685031576571887"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.3333333333333333" reward="-0.016685031576571887"/>
</coulomb-mdp>
