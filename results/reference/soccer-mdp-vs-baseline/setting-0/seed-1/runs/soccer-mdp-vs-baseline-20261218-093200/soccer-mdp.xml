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
  <state name="Loose/Attack/Mid/Behind"/>
  <state name="Loose/Attack/Far/Ahead"/>
  <state name="Loose/Attack/Far/Side"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6650485436893204" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.019417475728155338" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.02912621359223301" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.009708737864077669" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.043689320388349516" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.0048543689320388345" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.1941747572815534" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.014563106796116505" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.KickOff.Ours" probability="0.0048543689320388345" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.KickOff.Theirs" probability="0.0048543689320388345" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.0048543689320388345" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Stoppage.GoalKick.Theirs" probability="0.0048543689320388345" reward="0.0019913262841540283"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.7411764705882353" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.0058823529411764705" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.023529411764705882" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Side" probability="0.0058823529411764705" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.03529411764705882" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.1588235294117647" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.0058823529411764705" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Stoppage.GoalKick.Theirs" probability="0.011764705882352941" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Stoppage.ThrowIn.Theirs" probability="0.0058823529411764705" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="MatchEnd" probability="0.0058823529411764705" reward="0.0002967003149942458"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.8181818181818182" reward="-0.0009796461564806744"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.0009796461564806744"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Opponent/Attack/At/Ahead" probability="0.09090909090909091" reward="-0.0009796461564806744"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.9047619047619048" reward="0.0031224733295725266"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.047619047619047616" reward="0.0031224733295725266"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.047619047619047616" reward="0.0031224733295725266"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.6666666666666666" reward="-0.0010720155066611568"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.010416666666666666" reward="-0.0010720155066611568"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.010416666666666666" reward="-0.0010720155066611568"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.0010720155066611568"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.20833333333333334" reward="-0.0010720155066611568"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/Near/Ahead" probability="0.020833333333333332" reward="-0.0010720155066611568"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.8517482517482518" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.008391608391608392" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.022377622377622378" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Side" probability="0.0013986013986013986" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.027972027972027972" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.004195804195804196" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.06713286713286713" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/Near/Ahead" probability="0.0013986013986013986" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.KickOff.Theirs" probability="0.002797202797202797" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.0013986013986013986" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.FreeKick.Theirs" probability="0.002797202797202797" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.ThrowIn.Theirs" probability="0.0013986013986013986" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.Penalty.Theirs" probability="0.0013986013986013986" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Stoppage.DroppedBall" probability="0.005594405594405594" reward="-0.0010252398334589516"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.7121212121212122" reward="-0.0013939395737300106"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.045454545454545456" reward="-0.0013939395737300106"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.045454545454545456" reward="-0.0013939395737300106"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.13636363636363635" reward="-0.0013939395737300106"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.045454545454545456" reward="-0.0013939395737300106"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.015151515151515152" reward="-0.0013939395737300106"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.75" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.025510204081632654" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.030612244897959183" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Side" probability="0.00510204081632653" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.08163265306122448" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.00510204081632653" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.03571428571428571" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.061224489795918366" reward="-0.0015900190754872775"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Stoppage.DroppedBall" probability="0.00510204081632653" reward="-0.0015900190754872775"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.0027472527472527475" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.01098901098901099" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.728021978021978" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.03296703296703297" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.0027472527472527475" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.03021978021978022" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.005494505494505495" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.0027472527472527475" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.15934065934065933" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Side" probability="0.005494505494505495" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Ours" probability="0.0027472527472527475" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Stoppage.FreeKick.Theirs" probability="0.013736263736263736" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.0027472527472527475" reward="0.0008095278579304877"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.006289308176100629" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7515723270440252" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.040880503144654086" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/Near/Ahead" probability="0.0031446540880503146" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.0031446540880503146" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.03459119496855346" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Side" probability="0.0031446540880503146" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.13836477987421383" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.KickOff.Ours" probability="0.0031446540880503146" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.KickOff.Theirs" probability="0.0031446540880503146" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Stoppage.FreeKick.Ours" probability="0.012578616352201259" reward="0.0004993205228433291"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.03389830508474576" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.01694915254237288" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.6440677966101694" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.03389830508474576" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.11864406779661017" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.01694915254237288" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/Mid/Side" probability="0.01694915254237288" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.KickOff.Theirs" probability="0.01694915254237288" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Stoppage.FreeKick.Theirs" probability="0.1016949152542373" reward="-0.0016119211972510188"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7586206896551724" reward="-0.0031200566671016877"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.034482758620689655" reward="-0.0031200566671016877"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.06896551724137931" reward="-0.0031200566671016877"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.06896551724137931" reward="-0.0031200566671016877"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Side" probability="0.034482758620689655" reward="-0.0031200566671016877"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Stoppage.FreeKick.Theirs" probability="0.034482758620689655" reward="-0.0031200566671016877"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.23809523809523808" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.19047619047619047" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.047619047619047616" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.19047619047619047" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.047619047619047616" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.23809523809523808" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.047619047619047616" reward="-0.0003358153870327305"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.05555555555555555" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.05555555555555555" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.2222222222222222" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.05555555555555555" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.05555555555555555" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.5" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.05555555555555555" reward="-0.0009218036203999475"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.04" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.26666666666666666" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.02666666666666667" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.22666666666666666" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.013333333333333334" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.013333333333333334" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.02666666666666667" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.013333333333333334" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.30666666666666664" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02666666666666667" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.013333333333333334" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.013333333333333334" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.013333333333333334" reward="0.0006148545178117921"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.19047619047619047" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.23809523809523808" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.09523809523809523" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.14285714285714285" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.09523809523809523" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/At/Side" probability="0.047619047619047616" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.19047619047619047" reward="0.000472955396323553"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.07692307692307693" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.07692307692307693" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.38461538461538464" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.07692307692307693" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.23076923076923078" reward="0.0006353699783378994"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.012195121951219513" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.5975609756097561" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.008130081300813009" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.016260162601626018" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06097560975609756" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.21951219512195122" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.016260162601626018" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.008130081300813009" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.02032520325203252" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0040650406504065045" reward="-7.637483460051596e-06"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.40625" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Side" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.21875" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.0625" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.03125" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0625" reward="-0.0005813705541396881"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.25396825396825395" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.1111111111111111" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.1111111111111111" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.25396825396825395" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.12698412698412698" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.015873015873015872" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.015873015873015872" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.031746031746031744" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.015873015873015872" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.015873015873015872" reward="-0.0003988100017338361"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Me/Defence/At/Ahead" probability="0.1111111111111111" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.1111111111111111" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.16666666666666666" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.16666666666666666" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.3333333333333333" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05555555555555555" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.05555555555555555" reward="0.000643745601458179"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.000977860014446973"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.7142857142857143" reward="-0.000977860014446973"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.09523809523809523" reward="-0.000977860014446973"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.047619047619047616" reward="-0.000977860014446973"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.09523809523809523" reward="-0.000977860014446973"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.058823529411764705" reward="0.0026649453475543795"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.7058823529411765" reward="0.0026649453475543795"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.058823529411764705" reward="0.0026649453475543795"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.058823529411764705" reward="0.0026649453475543795"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.058823529411764705" reward="0.0026649453475543795"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.058823529411764705" reward="0.0026649453475543795"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.03333333333333333" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.004761904761904762" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Behind" probability="0.004761904761904762" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.49523809523809526" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.047619047619047616" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2523809523809524" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.009523809523809525" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.047619047619047616" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.004761904761904762" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.047619047619047616" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.009523809523809525" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.04285714285714286" reward="0.0007200333039611226"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Me/Defence/At/Ahead" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Ahead" probability="0.02074688796680498" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/At/Side" probability="0.012448132780082987" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.5352697095435685" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.024896265560165973" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Behind" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.2821576763485477" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.008298755186721992" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Behind" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.03319502074688797" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.03734439834024896" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Behind" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Opponent/Defence/Near/Ahead" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Near/Ahead" probability="0.008298755186721992" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Side" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.Corner.Theirs" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.004149377593360996" reward="-0.00022531541513071878"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.02702702702702703" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.25675675675675674" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.28378378378378377" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.20270270270270271" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.10810810810810811" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.013513513513513514" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.02702702702702703" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05405405405405406" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.013513513513513514" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Stoppage.KickOff.Theirs" probability="0.013513513513513514" reward="0.00013768833240156015"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.005208333333333333" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.19270833333333334" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.65625" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.020833333333333332" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.010416666666666666" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.005208333333333333" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.036458333333333336" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.036458333333333336" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.03125" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.005208333333333333" reward="-0.0003666333579615711"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.16129032258064516" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.0064516129032258064" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.6580645161290323" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.01935483870967742" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.0064516129032258064" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.012903225806451613" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.012903225806451613" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.01935483870967742" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.0064516129032258064" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.012903225806451613" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.012903225806451613" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.05806451612903226" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.0064516129032258064" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.0064516129032258064" reward="-0.0005174452646649899"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.04182509505703422" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0038022813688212928" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.7566539923954373" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.011406844106463879" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.026615969581749048" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.034220532319391636" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.022813688212927757" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.011406844106463879" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0076045627376425855" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.07224334600760456" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.011406844106463879" reward="0.000928165372436438"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.019938650306748466" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Side" probability="0.0015337423312883436" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8420245398773006" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.003834355828220859" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.02147239263803681" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Behind" probability="0.0007668711656441718" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06058282208588957" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0007668711656441718" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.0015337423312883436" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.02223926380368098" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.0015337423312883436" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.003067484662576687" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Ours" probability="0.0015337423312883436" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.0015337423312883436" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.003834355828220859" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.0015337423312883436" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.007668711656441718" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.Penalty.Theirs" probability="0.0007668711656441718" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.003067484662576687" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0007668711656441718" reward="-0.0001475059211439364"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02631578947368421" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.013157894736842105" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.42105263157894735" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.3026315789473684" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.013157894736842105" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.02631578947368421" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.039473684210526314" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.039473684210526314" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.013157894736842105" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.013157894736842105" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.02631578947368421" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.02631578947368421" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.Corner.Theirs" probability="0.02631578947368421" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Stoppage.Penalty.Theirs" probability="0.013157894736842105" reward="0.000556187915001098"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.025" reward="-0.0002536994640153164"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.025" reward="-0.0002536994640153164"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.675" reward="-0.0002536994640153164"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.125" reward="-0.0002536994640153164"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.125" reward="-0.0002536994640153164"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.025" reward="-0.0002536994640153164"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.08823529411764706" reward="0.0034419534714119015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.5882352941176471" reward="0.0034419534714119015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.14705882352941177" reward="0.0034419534714119015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.08823529411764706" reward="0.0034419534714119015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.058823529411764705" reward="0.0034419534714119015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.029411764705882353" reward="0.0034419534714119015"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03556187766714083" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6984352773826458" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.012802275960170697" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.12944523470839261" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.09246088193456614" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.001422475106685633" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.002844950213371266" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005689900426742532" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.004267425320056899" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.007112375533428165" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.005689900426742532" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.001422475106685633" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.002844950213371266" reward="0.000774978030836141"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.6379310344827587" reward="-0.0011757751294204364"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.017241379310344827" reward="-0.0011757751294204364"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.1724137931034483" reward="-0.0011757751294204364"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.13793103448275862" reward="-0.0011757751294204364"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.017241379310344827" reward="-0.0011757751294204364"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.017241379310344827" reward="-0.0011757751294204364"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.16981132075471697" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.018867924528301886" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.16981132075471697" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.1509433962264151" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.18867924528301888" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16981132075471697" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.07547169811320754" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.05660377358490566" reward="-0.0003527955807200895"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Me/Midfield/At/Ahead" probability="0.2" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.1" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.15" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.3" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.15" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Ahead" probability="0.05" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/At/Side" action="Support" to="Loose/Midfield/At/Side" probability="0.05" reward="0.004751393964672316"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.0009378272466937982"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.18181818181818182" reward="-0.0009378272466937982"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.09090909090909091" reward="-0.0009378272466937982"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.09090909090909091" reward="-0.0009378272466937982"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.45454545454545453" reward="-0.0009378272466937982"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.0009378272466937982"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.018867924528301886" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.018867924528301886" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.02830188679245283" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.04716981132075472" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.03773584905660377" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.03773584905660377" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.4811320754716981" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.08490566037735849" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.0660377358490566" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.02830188679245283" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0660377358490566" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.018867924528301886" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Stoppage.DroppedBall" probability="0.009433962264150943" reward="-0.0010219963782973525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0425531914893617" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.015957446808510637" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.02127659574468085" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.42021276595744683" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.09574468085106383" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.26595744680851063" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/At/Behind" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0425531914893617" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02127659574468085" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.010638297872340425" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.010638297872340425" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="MatchEnd" probability="0.005319148936170213" reward="0.00038548185145859457"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Ahead" probability="0.030303030303030304" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/At/Side" probability="0.030303030303030304" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.42424242424242425" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.21212121212121213" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.030303030303030304" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.15151515151515152" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.030303030303030304" reward="0.0004618876058065243"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.028169014084507043" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.028169014084507043" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.028169014084507043" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.23943661971830985" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.15492957746478872" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.028169014084507043" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.2676056338028169" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.07042253521126761" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.028169014084507043" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.028169014084507043" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Behind" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.014084507042253521" reward="-0.0009163992481930485"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.003952569169960474" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.007905138339920948" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.007905138339920948" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05928853754940711" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.1067193675889328" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.09881422924901186" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.011857707509881422" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.5849802371541502" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.011857707509881422" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.007905138339920948" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.011857707509881422" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05138339920948617" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.007905138339920948" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.003952569169960474" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.019762845849802372" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.003952569169960474" reward="-0.0005973345195596525"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.004545454545454545" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.022727272727272728" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.022727272727272728" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.12954545454545455" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.12045454545454545" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.013636363636363636" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.5340909090909091" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.00909090909090909" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.015909090909090907" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.006818181818181818" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.08181818181818182" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.006818181818181818" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.006818181818181818" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.006818181818181818" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.DroppedBall" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.0022727272727272726" reward="-4.1260682242167745e-06"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.010362694300518135" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.025906735751295335" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7668393782383419" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0051813471502590676" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.025906735751295335" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.08290155440414508" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.0051813471502590676" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.06735751295336788" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.010362694300518135" reward="0.0012741217148342769"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.01" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.03" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.76" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.02" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.11" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.01" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.03" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.01" reward="0.000693409986185442"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.023255813953488372" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.023255813953488372" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.023255813953488372" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.06976744186046512" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.6046511627906976" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.16279069767441862" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.046511627906976744" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.023255813953488372" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.023255813953488372" reward="0.00016001604672675552"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Attack/Far/Ahead" probability="0.07692307692307693" reward="-0.0007521521449584858"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.7692307692307693" reward="-0.0007521521449584858"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.07692307692307693" reward="-0.0007521521449584858"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.07692307692307693" reward="-0.0007521521449584858"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.1" reward="-0.10038658685496578"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="-0.10038658685496578"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.5" reward="-0.10038658685496578"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.1" reward="-0.10038658685496578"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Stoppage.KickOff.Ours" probability="0.1" reward="-0.10038658685496578"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.013333333333333334" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.013333333333333334" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8466666666666667" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.06666666666666667" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.02666666666666667" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.KickOff.Ours" probability="0.006666666666666667" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.006666666666666667" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.Corner.Theirs" probability="0.006666666666666667" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Stoppage.DroppedBall" probability="0.013333333333333334" reward="-0.006482100343814446"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Attack/Far/Ahead" probability="0.02631578947368421" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.010526315789473684" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.021052631578947368" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.05263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.7263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Side" probability="0.005263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.005263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.05789473684210526" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.05263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.KickOff.Theirs" probability="0.005263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Ours" probability="0.005263157894736842" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.015789473684210527" reward="0.00015564155804824806"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.DroppedBall" probability="0.015789473684210527" reward="0.00015564155804824806"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.2608695652173913" reward="-0.003980418134130381"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.13043478260869565" reward="-0.003980418134130381"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.391304347826087" reward="-0.003980418134130381"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.21739130434782608" reward="-0.003980418134130381"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.2972972972972973" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Side" probability="0.02702702702702703" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.10810810810810811" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.02702702702702703" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.24324324324324326" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.02702702702702703" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.21621621621621623" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.02702702702702703" reward="-0.005496544204153743"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.02702702702702703" reward="-0.005496544204153743"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.05263157894736842" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.21052631578947367" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.21052631578947367" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.3157894736842105" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.10526315789473684" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.05263157894736842" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.05263157894736842" reward="0.00037323921978199104"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.0020072175698791976"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.18181818181818182" reward="-0.0020072175698791976"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2727272727272727" reward="-0.0020072175698791976"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.45454545454545453" reward="-0.0020072175698791976"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3277310924369748" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.058823529411764705" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.025210084033613446" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.01680672268907563" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.008403361344537815" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.08403361344537816" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.21008403361344538" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.01680672268907563" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.08403361344537816" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.008403361344537815" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04201680672268908" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.008403361344537815" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.025210084033613446" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.008403361344537815" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.025210084033613446" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.025210084033613446" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.008403361344537815" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.01680672268907563" reward="0.003450150639497722"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.058823529411764705" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.20588235294117646" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.058823529411764705" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.20588235294117646" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.17647058823529413" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.08823529411764706" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.029411764705882353" reward="0.0033032335421353566"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.0375" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.01875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.00625" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.11875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Behind" probability="0.00625" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.00625" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.01875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.06875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.025" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.3625" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04375" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.0875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.00625" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.025" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.01875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.00625" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.025" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.01875" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.0125" reward="0.01856326614508432"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.07142857142857142" reward="0.002253809808927714"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.07142857142857142" reward="0.002253809808927714"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.07142857142857142" reward="0.002253809808927714"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.14285714285714285" reward="0.002253809808927714"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.5714285714285714" reward="0.002253809808927714"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.07142857142857142" reward="0.002253809808927714"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.15384615384615385" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.07692307692307693" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.07692307692307693" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.15384615384615385" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.15384615384615385" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.07692307692307693" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.07692307692307693" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.15384615384615385" reward="0.006060225909434073"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.041666666666666664" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.041666666666666664" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.16666666666666666" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.10416666666666667" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.0625" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.041666666666666664" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.14583333333333334" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.10416666666666667" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.020833333333333332" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.020833333333333332" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.020833333333333332" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.041666666666666664" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.0625" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.0625" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.041666666666666664" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.020833333333333332" reward="0.009117346482609623"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.045454545454545456" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.045454545454545456" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Behind" probability="0.045454545454545456" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.13636363636363635" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.22727272727272727" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.09090909090909091" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.13636363636363635" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.045454545454545456" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.09090909090909091" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.09090909090909091" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.045454545454545456" reward="-0.008422067278543359"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.11666666666666667" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06666666666666667" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.08333333333333333" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.45" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.03333333333333333" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Behind" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.05" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.05" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.016666666666666666" reward="0.012417294700096988"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.17857142857142858" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.03571428571428571" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.03571428571428571" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.5714285714285714" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.07142857142857142" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.03571428571428571" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.GoalKick.Theirs" probability="0.03571428571428571" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.03571428571428571" reward="0.0008886055688181514"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.008849557522123894" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12979351032448377" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.014749262536873156" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Side" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.061946902654867256" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02359882005899705" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.011799410029498525" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.44837758112094395" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.08259587020648967" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.02359882005899705" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Side" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0058997050147492625" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.038348082595870206" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0058997050147492625" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.017699115044247787" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.014749262536873156" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.0029498525073746312" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.014749262536873156" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.038348082595870206" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02654867256637168" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.011799410029498525" reward="0.007478225460633617"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Me/Attack/At/Ahead" probability="0.05263157894736842" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.10526315789473684" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.10526315789473684" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/At/Ahead" probability="0.05263157894736842" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.10526315789473684" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.3684210526315789" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.10526315789473684" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.10526315789473684" reward="-0.007015022429683407"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.037037037037037035" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Mid/Side" probability="0.018518518518518517" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.05555555555555555" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.037037037037037035" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.2962962962962963" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.14814814814814814" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.018518518518518517" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.018518518518518517" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.037037037037037035" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.037037037037037035" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.2037037037037037" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.05555555555555555" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.037037037037037035" reward="0.015419589203045354"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.3" reward="-0.012723674312411707"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.2" reward="-0.012723674312411707"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.012723674312411707"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.2" reward="-0.012723674312411707"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.1" reward="-0.012723674312411707"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.1" reward="-0.012723674312411707"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Side" probability="0.15384615384615385" reward="-0.01102376697982166"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Mid/Behind" probability="0.3076923076923077" reward="-0.01102376697982166"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Attack/Far/Side" probability="0.23076923076923078" reward="-0.01102376697982166"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Loose/Midfield/Mid/Side" probability="0.07692307692307693" reward="-0.01102376697982166"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.FreeKick.Ours" probability="0.07692307692307693" reward="-0.01102376697982166"/>
  <transition from="Loose/Attack/Mid/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.15384615384615385" reward="-0.01102376697982166"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.0784313725490196" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.0392156862745098" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.0196078431372549" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.6274509803921569" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Side" probability="0.0196078431372549" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.058823529411764705" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0196078431372549" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.0392156862745098" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.058823529411764705" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.0392156862745098" reward="0.00020867929691406901"/>
  <transition from="Loose/Attack/Far/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1" reward="-0.004320179860561394"/>
  <transition from="Loose/Attack/Far/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.1" reward="-0.004320179860561394"/>
  <transition from="Loose/Attack/Far/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.1" reward="-0.004320179860561394"/>
  <transition from="Loose/Attack/Far/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.2" reward="-0.004320179860561394"/>
  <transition from="Loose/Attack/Far/Side" action="Support" to="Stoppage.FreeKick.Ours" probability="0.1" reward="-0.004320179860561394"/>
  <transition from="Loose/Attack/Far/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.4" reward="-0.004320179860561394"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.3958333333333333" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.0625" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.020833333333333332" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.020833333333333332" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.125" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.020833333333333332" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.16666666666666666" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.0625" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.KickOff.Ours" probability="0.020833333333333332" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.041666666666666664" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.0625" reward="-0.0021023445055753016"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.125" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.011363636363636364" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.005681818181818182" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.4375" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.32954545454545453" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.005681818181818182" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.005681818181818182" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.017045454545454544" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.KickOff.Theirs" probability="0.011363636363636364" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.03977272727272727" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.011363636363636364" reward="0.008337806728052254"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.22857142857142856" reward="0.008633870080672273"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.3142857142857143" reward="0.008633870080672273"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.34285714285714286" reward="0.008633870080672273"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02857142857142857" reward="0.008633870080672273"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.02857142857142857" reward="0.008633870080672273"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.05714285714285714" reward="0.008633870080672273"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.07894736842105263" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.02631578947368421" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.07894736842105263" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6052631578947368" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.02631578947368421" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.02631578947368421" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.02631578947368421" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.02631578947368421" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.05263157894736842" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.05263157894736842" reward="-0.0040992714828528495"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.15151515151515152" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.06060606060606061" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.06060606060606061" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.5757575757575758" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.030303030303030304" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.06060606060606061" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.06060606060606061" reward="-5.229796325650946e-06"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.004267425320056899" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.112375533428165" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.007112375533428165" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.001422475106685633" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03840682788051209" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6287339971550497" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.02702702702702703" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.011379800853485065" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.KickOff.Theirs" probability="0.004267425320056899" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.008534850640113799" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.005689900426742532" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.01991465149359886" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.034139402560455195" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.06116642958748222" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Stoppage.Corner.Ours" probability="0.03556187766714083" reward="0.0073499834941551205"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.025" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.125" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.125" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.55" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.025" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.FreeKick.Theirs" probability="0.025" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.025" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.05" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.05" reward="0.006670505290451994"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.045454545454545456" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.2727272727272727" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.09090909090909091" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.045454545454545456" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.045454545454545456" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.45454545454545453" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.045454545454545456" reward="-0.0019330799288959004"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.21428571428571427" reward="-0.012800973307281454"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Mid/Side" probability="0.14285714285714285" reward="-0.012800973307281454"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.6428571428571429" reward="-0.012800973307281454"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.014563106796116505" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.21359223300970873" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.0048543689320388345" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Ahead" probability="0.024271844660194174" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Side" probability="0.038834951456310676" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.6504854368932039" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.014563106796116505" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.0048543689320388345" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.0048543689320388345" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.0048543689320388345" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.Corner.Ours" probability="0.0048543689320388345" reward="-0.000765530439705558"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Stoppage.DroppedBall" probability="0.019417475728155338" reward="-0.000765530439705558"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.42735042735042733" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Side" probability="0.008547008547008548" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05128205128205128" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.042735042735042736" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.008547008547008548" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.008547008547008548" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.008547008547008548" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.23931623931623933" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.008547008547008548" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.09401709401709402" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02564102564102564" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.017094017094017096" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.008547008547008548" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.05128205128205128" reward="0.003787236986030317"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.13043478260869565" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.08695652173913043" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.30434782608695654" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Behind" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.08695652173913043" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.08695652173913043" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.043478260869565216" reward="0.00800044296440341"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.004291845493562232" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.030042918454935622" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.012875536480686695" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.008583690987124463" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.10300429184549356" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.004291845493562232" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.008583690987124463" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.008583690987124463" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.055793991416309016" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.004291845493562232" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.02145922746781116" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.02575107296137339" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.017167381974248927" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.008583690987124463" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.4206008583690987" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02575107296137339" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.008583690987124463" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.14163090128755365" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.004291845493562232" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.KickOff.Theirs" probability="0.004291845493562232" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.034334763948497854" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.008583690987124463" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.012875536480686695" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.02575107296137339" reward="0.008627200481485258"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.058823529411764705" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.11764705882352941" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.11764705882352941" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.35294117647058826" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.058823529411764705" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.11764705882352941" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.058823529411764705" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.058823529411764705" reward="-0.004820519226260211"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05" reward="0.00499664193960196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.4" reward="0.00499664193960196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.05" reward="0.00499664193960196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.05" reward="0.00499664193960196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.25" reward="0.00499664193960196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.2" reward="0.00499664193960196"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Me/Midfield/At/Ahead" probability="0.1" reward="0.00532330857389269"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="0.00532330857389269"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.1" reward="0.00532330857389269"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/At/Ahead" probability="0.1" reward="0.00532330857389269"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.4" reward="0.00532330857389269"/>
  <transition from="Loose/Midfield/Near/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="0.00532330857389269"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.02702702702702703" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.02702702702702703" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/Near/Side" probability="0.02702702702702703" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.08108108108108109" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.02702702702702703" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.1891891891891892" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.1891891891891892" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.05405405405405406" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.05405405405405406" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.05405405405405406" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.02702702702702703" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.05405405405405406" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.16216216216216217" reward="0.0017758277515694239"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.08333333333333333" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.08333333333333333" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.08333333333333333" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.3333333333333333" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.16666666666666666" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.08333333333333333" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Near/Behind" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.16666666666666666" reward="-0.0020510172917563383"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.1111111111111111" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.05555555555555555" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5277777777777778" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.1111111111111111" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.027777777777777776" reward="0.004609213138036295"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.12149532710280374" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.014018691588785047" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.02102803738317757" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.007009345794392523" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.004672897196261682" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.004672897196261682" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.004672897196261682" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.08177570093457943" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.009345794392523364" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.5163551401869159" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.11682242990654206" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.004672897196261682" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Ours" probability="0.018691588785046728" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.FreeKick.Theirs" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Ours" probability="0.02336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.ThrowIn.Theirs" probability="0.016355140186915886" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Stoppage.Corner.Ours" probability="0.002336448598130841" reward="0.004242441248221488"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0975609756097561" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.012195121951219513" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.012195121951219513" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.018292682926829267" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.012195121951219513" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.042682926829268296" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.6219512195121951" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0975609756097561" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Ours" probability="0.012195121951219513" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.FreeKick.Theirs" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.006097560975609756" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.018292682926829267" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.012195121951219513" reward="0.0007539689471057399"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.058823529411764705" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.0392156862745098" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.0196078431372549" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Side" probability="0.0196078431372549" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.7254901960784313" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.11764705882352941" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.0196078431372549" reward="0.003313331046172075"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.10256410256410256" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.05128205128205128" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.02564102564102564" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.02564102564102564" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5128205128205128" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.1282051282051282" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.05128205128205128" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.05128205128205128" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.ThrowIn.Theirs" probability="0.02564102564102564" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Stoppage.Corner.Ours" probability="0.02564102564102564" reward="0.005936518769347569"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0913978494623656" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.053763440860215055" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.016129032258064516" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.10752688172043011" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.010752688172043012" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.42473118279569894" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Behind" probability="0.026881720430107527" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Ours" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.FreeKick.Theirs" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.GoalKick.Theirs" probability="0.053763440860215055" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Ours" probability="0.021505376344086023" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.ThrowIn.Theirs" probability="0.06451612903225806" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Ours" probability="0.0913978494623656" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Stoppage.Corner.Theirs" probability="0.005376344086021506" reward="-0.0020756486184461756"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.034482758620689655" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.06896551724137931" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.034482758620689655" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.034482758620689655" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.7586206896551724" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.GoalKick.Theirs" probability="0.034482758620689655" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Stoppage.ThrowIn.Ours" probability="0.034482758620689655" reward="-0.004911823875951852"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.03125" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Opponent/Midfield/Far/Ahead" probability="0.03125" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.09375" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.5625" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.03125" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.GoalKick.Theirs" probability="0.09375" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Ours" probability="0.0625" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.ThrowIn.Theirs" probability="0.03125" reward="0.0018989609535383935"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Stoppage.Corner.Ours" probability="0.0625" reward="0.0018989609535383935"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.010416666666666666" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.010416666666666666" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.4479166666666667" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.03125" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.23958333333333334" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.15625" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.020833333333333332" reward="0.03379575372636796"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.2" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.2" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.04" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.01" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.35" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.01" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08" reward="-0.06342842747188039"/>
  <transition from="Stoppage.KickOff.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.11" reward="-0.06342842747188039"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.007575757575757576" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.01893939393939394" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.015151515151515152" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.011363636363636364" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Side" probability="0.007575757575757576" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Attack/Mid/Behind" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.007575757575757576" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.011363636363636364" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.056818181818181816" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.026515151515151516" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/At/Behind" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.011363636363636364" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Defence/Mid/Ahead" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Opponent/Midfield/Near/Ahead" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.007575757575757576" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.05303030303030303" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Near/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.0946969696969697" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.007575757575757576" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.125" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.04924242424242424" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.007575757575757576" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/At/Behind" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.125" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.026515151515151516" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Far/Side" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.01893939393939394" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.15151515151515152" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.015151515151515152" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.011363636363636364" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.011363636363636364" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.015151515151515152" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.003787878787878788" reward="0.06949031406014228"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03125" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Defence/At/Side" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.018229166666666668" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.0078125" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.036458333333333336" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.046875" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.018229166666666668" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.15364583333333334" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.052083333333333336" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.0078125" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.03125" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Side" probability="0.0078125" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.026041666666666668" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Ahead" probability="0.010416666666666666" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/At/Side" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Near/Ahead" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Defence/Mid/Side" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.013020833333333334" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Ahead" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.044270833333333336" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/At/Side" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.013020833333333334" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.12239583333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.005208333333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.03125" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.010416666666666666" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.09895833333333333" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.08072916666666667" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.0390625" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.020833333333333332" reward="-0.07931770817314171"/>
  <transition from="Stoppage.FreeKick.Theirs" action="Restart" to="MatchEnd" probability="0.0026041666666666665" reward="-0.07931770817314171"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.010869565217391304" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Me/Defence/At/Side" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.036231884057971016" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.03260869565217391" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.3188405797101449" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.07608695652173914" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.014492753623188406" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Ahead" probability="0.007246376811594203" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Near/Ahead" probability="0.07246376811594203" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.018115942028985508" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Side" probability="0.028985507246376812" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.018115942028985508" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.010869565217391304" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Side" probability="0.018115942028985508" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.007246376811594203" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0036231884057971015" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.014492753623188406" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.050724637681159424" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.08333333333333333" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.014492753623188406" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.07971014492753623" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.036231884057971016" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Ours" action="Restart" to="MatchEnd" probability="0.014492753623188406" reward="0.051794347767881235"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.0078125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Opponent/Attack/Mid/Ahead" probability="0.0078125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.03125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.03125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.3984375" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.0546875" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.015625" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.015625" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.0078125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.0546875" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.015625" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.0703125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.046875" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.0078125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.03125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.0078125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.09375" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.0625" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="Stoppage.Corner.Ours" probability="0.0078125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.GoalKick.Theirs" action="Restart" to="MatchEnd" probability="0.03125" reward="-0.029074969836133578"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.004672897196261682" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Ahead" probability="0.03271028037383177" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Defence/At/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Me/Midfield/At/Ahead" probability="0.02570093457943925" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Near/Ahead" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.007009345794392523" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.011682242990654205" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/At/Side" probability="0.009345794392523364" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.0397196261682243" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.11682242990654206" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.007009345794392523" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.014018691588785047" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Ahead" probability="0.009345794392523364" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/At/Side" probability="0.007009345794392523" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.02570093457943925" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.0630841121495327" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Opponent/Midfield/At/Ahead" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.004672897196261682" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.02570093457943925" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.0630841121495327" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Mid/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Attack/Far/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/At/Behind" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.02102803738317757" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.0514018691588785" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.009345794392523364" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/At/Ahead" probability="0.004672897196261682" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.056074766355140186" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Near/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.011682242990654205" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Side" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.002336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Ours" probability="0.009345794392523364" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.KickOff.Theirs" probability="0.011682242990654205" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.06074766355140187" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.037383177570093455" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.009345794392523364" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.03271028037383177" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.02102803738317757" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.12149532710280374" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Ours" probability="0.004672897196261682" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="Stoppage.Corner.Theirs" probability="0.014018691588785047" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Ours" action="Restart" to="MatchEnd" probability="0.02336448598130841" reward="0.06172112109743297"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.03875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Me/Midfield/At/Ahead" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.005813953488372093" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Side" probability="0.013565891472868217" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/At/Behind" probability="0.009689922480620155" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.040697674418604654" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Side" probability="0.05426356589147287" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.013565891472868217" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.05813953488372093" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.01744186046511628" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Defence/Mid/Behind" probability="0.01744186046511628" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/At/Side" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Near/Side" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.013565891472868217" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Mid/Behind" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Teammate/Midfield/Far/Side" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Near/Ahead" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Opponent/Midfield/Mid/Ahead" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Near/Side" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.031007751937984496" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Side" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Mid/Behind" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Attack/Far/Side" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Side" probability="0.007751937984496124" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/At/Behind" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Ahead" probability="0.007751937984496124" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Side" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Mid/Behind" probability="0.009689922480620155" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.007751937984496124" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Side" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Near/Behind" probability="0.001937984496124031" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Ahead" probability="0.16279069767441862" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Side" probability="0.015503875968992248" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Mid/Behind" probability="0.013565891472868217" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.015503875968992248" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Side" probability="0.003875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.015503875968992248" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.KickOff.Ours" probability="0.007751937984496124" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.031007751937984496" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.06201550387596899" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.07945736434108527" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Ours" probability="0.12015503875968993" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.ThrowIn.Theirs" probability="0.007751937984496124" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Corner.Theirs" probability="0.007751937984496124" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="Stoppage.Penalty.Theirs" probability="0.015503875968992248" reward="-0.05014351013911781"/>
  <transition from="Stoppage.ThrowIn.Theirs" action="Restart" to="MatchEnd" probability="0.03875968992248062" reward="-0.05014351013911781"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Me/Attack/At/Ahead" probability="0.022727272727272728" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Attack/Mid/Ahead" probability="0.011363636363636364" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Teammate/Defence/Far/Ahead" probability="0.022727272727272728" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/At/Ahead" probability="0.011363636363636364" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Near/Ahead" probability="0.09090909090909091" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Mid/Ahead" probability="0.125" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Attack/Far/Ahead" probability="0.011363636363636364" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Ahead" probability="0.19318181818181818" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Defence/Far/Behind" probability="0.07954545454545454" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Near/Ahead" probability="0.011363636363636364" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Ahead" probability="0.011363636363636364" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Loose/Midfield/Far/Behind" probability="0.056818181818181816" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.045454545454545456" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.045454545454545456" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="Stoppage.GoalKick.Theirs" probability="0.2159090909090909" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Ours" action="Restart" to="MatchEnd" probability="0.045454545454545456" reward="0.0338506588790821"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Me/Defence/At/Ahead" probability="0.0234375" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Attack/Far/Ahead" probability="0.0078125" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.046875" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Teammate/Midfield/Near/Ahead" probability="0.015625" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Ours" probability="0.03125" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.FreeKick.Theirs" probability="0.1875" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="Stoppage.GoalKick.Ours" probability="0.65625" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Corner.Theirs" action="Restart" to="MatchEnd" probability="0.03125" reward="-0.06172934189628432"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Near/Behind" probability="0.08333333333333333" reward="-0.016221767136866107"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.4166666666666667" reward="-0.016221767136866107"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Defence/Mid/Side" probability="0.3333333333333333" reward="-0.016221767136866107"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.08333333333333333" reward="-0.016221767136866107"/>
  <transition from="Stoppage.Penalty.Theirs" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.016221767136866107"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Me/Defence/At/Ahead" probability="0.25" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/At/Ahead" probability="0.08333333333333333" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Near/Ahead" probability="0.16666666666666666" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Defence/Mid/Ahead" probability="0.041666666666666664" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Mid/Ahead" probability="0.16666666666666666" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Teammate/Midfield/Far/Ahead" probability="0.08333333333333333" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Opponent/Defence/Near/Ahead" probability="0.041666666666666664" reward="-0.017512522187011468"/>
  <transition from="Stoppage.DroppedBall" action="Restart" to="Loose/Defence/Far/Behind" probability="0.16666666666666666" reward="-0.017512522187011468"/>
</coulomb-mdp>
