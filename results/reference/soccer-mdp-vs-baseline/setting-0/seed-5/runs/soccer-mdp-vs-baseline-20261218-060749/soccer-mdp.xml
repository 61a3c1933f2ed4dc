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
  <state name="Teammate/Midfield/At/Ahead" terminal="true"/>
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
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.7095435684647303" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.004149377593360996" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.004149377593360996" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.03319502074688797" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Side" probability="0.004149377593360996" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.23236514522821577" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.012448132780082987" reward="0.0012085585676256858"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.7368421052631579" reward="-0.005062329749856444"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.10526315789473684" reward="-0.005062329749856444"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.15789473684210525" reward="-0.005062329749856444"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.7" reward="-0.0004346691445801989"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Opponent/Attack/At/Ahead" probability="0.1" reward="-0.0004346691445801989"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Ahead" probability="0.1" reward="-0.0004346691445801989"/>
  <transition from="Me/Attack/At/Ahead" action="GotoGoal" to="Loose/Attack/At/Side" probability="0.1" reward="-0.0004346691445801989"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7708333333333334" reward="-0.0008209979329728717"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.020833333333333332" reward="-0.0008209979329728717"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.020833333333333332" reward="-0.0008209979329728717"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.020833333333333332" reward="-0.0008209979329728717"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.16666666666666666" reward="-0.0008209979329728717"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.5789473684210527" reward="-0.006873760789148894"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.05263157894736842" reward="-0.006873760789148894"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.05263157894736842" reward="-0.006873760789148894"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.3157894736842105" reward="-0.006873760789148894"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.8426395939086294" reward="-0.0007424922530571297"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.03553299492385787" reward="-0.0007424922530571297"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.025380710659898477" reward="-0.0007424922530571297"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.050761421319796954" reward="-0.0007424922530571297"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.04060913705583756" reward="-0.0007424922530571297"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="MatchEnd" probability="0.005076142131979695" reward="-0.0007424922530571297"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.6838709677419355" reward="-0.0020495856650348003"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.07096774193548387" reward="-0.0020495856650348003"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.025806451612903226" reward="-0.0020495856650348003"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.15483870967741936" reward="-0.0020495856650348003"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Defence/At/Ahead" probability="0.05806451612903226" reward="-0.0020495856650348003"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.0064516129032258064" reward="-0.0020495856650348003"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.016666666666666666" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.016666666666666666" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.75" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.016666666666666666" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.03333333333333333" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.15" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="MatchEnd" probability="0.016666666666666666" reward="-0.00018480317296472383"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.037037037037037035" reward="-0.004190129964482713"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.037037037037037035" reward="-0.004190129964482713"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7407407407407407" reward="-0.004190129964482713"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.07407407407407407" reward="-0.004190129964482713"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.07407407407407407" reward="-0.004190129964482713"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.037037037037037035" reward="-0.004190129964482713"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.02262443438914027" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.04524886877828054" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7737556561085973" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Ahead" probability="0.03167420814479638" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.06334841628959276" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.05429864253393665" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Side" probability="0.00904977375565611" reward="0.0020652770744530435"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Attack/At/Ahead" probability="0.09090909090909091" reward="0.0018067563880747488"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.6363636363636364" reward="0.0018067563880747488"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.2727272727272727" reward="0.0018067563880747488"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.02" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Behind" probability="0.02" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.36" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.04" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.18" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Behind" probability="0.02" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.24" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.04" reward="0.00021955107938090396"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.5" reward="0.0015807616817984324"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.1" reward="0.0015807616817984324"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.1" reward="0.0015807616817984324"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.2" reward="0.0015807616817984324"/>
  <transition from="Teammate/Attack/Near/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.1" reward="0.0015807616817984324"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.0234375" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.0078125" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.7265625" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.0234375" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.0390625" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.0078125" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.1484375" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.015625" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.0078125" reward="0.0021692353555134575"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.15384615384615385" reward="-0.00722770952283423"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.23076923076923078" reward="-0.00722770952283423"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.07692307692307693" reward="-0.00722770952283423"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.07692307692307693" reward="-0.00722770952283423"/>
  <transition from="Teammate/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.46153846153846156" reward="-0.00722770952283423"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.10714285714285714" reward="-0.0010253214190728604"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.8214285714285714" reward="-0.0010253214190728604"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.07142857142857142" reward="-0.0010253214190728604"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.1" reward="-0.0036268815574457187"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.3" reward="-0.0036268815574457187"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3" reward="-0.0036268815574457187"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.3" reward="-0.0036268815574457187"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.005714285714285714" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.48" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.09142857142857143" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3142857142857143" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.03428571428571429" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.017142857142857144" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.005714285714285714" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.017142857142857144" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Opponent/Defence/Near/Ahead" probability="0.005714285714285714" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.005714285714285714" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.011428571428571429" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.011428571428571429" reward="-0.00039410563786027985"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3181818181818182" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.15151515151515152" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2878787878787879" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.16666666666666666" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.015151515151515152" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.015151515151515152" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.015151515151515152" reward="-0.002082919631940362"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.12222222222222222" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.03333333333333333" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.6888888888888889" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.022222222222222223" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.03333333333333333" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.011111111111111112" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.011111111111111112" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.07777777777777778" reward="-0.0003258956689073791"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.03571428571428571" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.03571428571428571" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.7857142857142857" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.03571428571428571" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.03571428571428571" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.03571428571428571" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.03571428571428571" reward="-0.0008224835996323955"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.014367816091954023" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.0028735632183908046" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8218390804597702" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.011494252873563218" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Behind" probability="0.0028735632183908046" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.05172413793103448" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Behind" probability="0.0028735632183908046" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.04597701149425287" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.0028735632183908046" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.034482758620689655" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.005747126436781609" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0028735632183908046" reward="0.00012624976203472313"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.05303030303030303" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8257575757575758" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.045454545454545456" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Side" probability="0.007575757575757576" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.022727272727272728" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.015151515151515152" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.022727272727272728" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.007575757575757576" reward="-0.0007134514612318569"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.06451612903225806" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.6129032258064516" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.12903225806451613" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.03225806451612903" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.06451612903225806" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.06451612903225806" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="MatchEnd" probability="0.03225806451612903" reward="0.004610471170943575"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.04" reward="-0.0015125447088667017"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.68" reward="-0.0015125447088667017"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.04" reward="-0.0015125447088667017"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.2" reward="-0.0015125447088667017"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.04" reward="-0.0015125447088667017"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.09090909090909091" reward="0.0026153089481744125"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7727272727272727" reward="0.0026153089481744125"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.13636363636363635" reward="0.0026153089481744125"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.03488372093023256" reward="-0.0007256816353298011"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6162790697674418" reward="-0.0007256816353298011"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.011627906976744186" reward="-0.0007256816353298011"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.26744186046511625" reward="-0.0007256816353298011"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.06976744186046512" reward="-0.0007256816353298011"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02510460251046025" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.0041841004184100415" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.7322175732217573" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.0041841004184100415" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.0041841004184100415" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.18828451882845187" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.03765690376569038" reward="0.0032993517023207153"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.0041841004184100415" reward="0.0032993517023207153"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.02702702702702703" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.013513513513513514" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.02702702702702703" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.40540540540540543" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.013513513513513514" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3783783783783784" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Opponent/Midfield/Near/Ahead" probability="0.013513513513513514" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0945945945945946" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02702702702702703" reward="-0.00025214227674771124"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.08" reward="-0.0002142793559299181"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.08" reward="-0.0002142793559299181"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.16" reward="-0.0002142793559299181"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.52" reward="-0.0002142793559299181"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.08" reward="-0.0002142793559299181"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.08" reward="-0.0002142793559299181"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.9090909090909091" reward="-0.0011376517299232797"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09090909090909091" reward="-0.0011376517299232797"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.0625" reward="-0.0020945570135239102"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.0625" reward="-0.0020945570135239102"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6875" reward="-0.0020945570135239102"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.125" reward="-0.0020945570135239102"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0625" reward="-0.0020945570135239102"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.0029498525073746312" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0029498525073746312" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.02654867256637168" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02064896755162242" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0029498525073746312" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8082595870206489" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0029498525073746312" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.038348082595870206" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07964601769911504" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0029498525073746312" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.008849557522123894" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0029498525073746312" reward="-0.00014384364034007803"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.011764705882352941" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.0058823529411764705" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.011764705882352941" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.7647058823529411" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.0058823529411764705" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.03529411764705882" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.0058823529411764705" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.14705882352941177" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.011764705882352941" reward="-0.0008140450246898622"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.045454545454545456" reward="0.0077406502365696"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8181818181818182" reward="0.0077406502365696"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.0077406502365696"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.045454545454545456" reward="0.0077406502365696"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.000812286061526929"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.8717948717948718" reward="0.000812286061526929"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.05128205128205128" reward="0.000812286061526929"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.07692307692307693" reward="-0.008490072134723893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.15384615384615385" reward="-0.008490072134723893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.6153846153846154" reward="-0.008490072134723893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.07692307692307693" reward="-0.008490072134723893"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.07692307692307693" reward="-0.008490072134723893"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.375" reward="-1.756799652003409e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.1875" reward="-1.756799652003409e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.0625" reward="-1.756799652003409e-05"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.375" reward="-1.756799652003409e-05"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.2" reward="-0.001980275953759126"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.001980275953759126"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6" reward="-0.001980275953759126"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.3373493975903614" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.024096385542168676" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.012048192771084338" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.03614457831325301" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.26506024096385544" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.04819277108433735" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.1686746987951807" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.012048192771084338" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.04819277108433735" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.024096385542168676" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.012048192771084338" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.012048192771084338" reward="0.000886916183527004"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.08" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.04" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.16" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Opponent/Attack/At/Side" probability="0.04" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.08" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.2" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.04" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.12" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.08" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.08" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.04" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.04" reward="-0.004015595794446254"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.058823529411764705" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.029411764705882353" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.058823529411764705" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.029411764705882353" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.08823529411764706" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.029411764705882353" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.11764705882352941" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.08823529411764706" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.38235294117647056" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.11764705882352941" reward="-0.004049192768518508"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.3333333333333333" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.010366340284425946"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.02" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.06" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.013333333333333334" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Opponent/Attack/At/Side" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.013333333333333334" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Side" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.03333333333333333" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Behind" probability="0.013333333333333334" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.5066666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.02666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.013333333333333334" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.2" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.02" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Behind" probability="0.013333333333333334" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Side" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.02" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Ahead" action="Support" to="MatchEnd" probability="0.006666666666666667" reward="-0.001479720055891199"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.04" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.04" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.02" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.02" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.02" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.02" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.16" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.12" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.06" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.12" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.18" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.08" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.04" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.06" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.02" reward="-0.007121229525593311"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.05263157894736842" reward="-0.009992951503703034"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.05263157894736842" reward="-0.009992951503703034"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.10526315789473684" reward="-0.009992951503703034"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.3157894736842105" reward="-0.009992951503703034"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.05263157894736842" reward="-0.009992951503703034"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.42105263157894735" reward="-0.009992951503703034"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.058823529411764705" reward="-0.006365343274684458"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.058823529411764705" reward="-0.006365343274684458"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.6470588235294118" reward="-0.006365343274684458"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.058823529411764705" reward="-0.006365343274684458"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.17647058823529413" reward="-0.006365343274684458"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Side" probability="0.011235955056179775" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.056179775280898875" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Near/Side" probability="0.011235955056179775" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.011235955056179775" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.15730337078651685" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.0449438202247191" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.02247191011235955" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.5730337078651685" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.011235955056179775" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.06741573033707865" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.011235955056179775" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.02247191011235955" reward="-0.0019905703184417674"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.010309278350515464" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.08247422680412371" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Side" probability="0.020618556701030927" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.010309278350515464" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.061855670103092786" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.07216494845360824" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.010309278350515464" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.6082474226804123" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.010309278350515464" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.07216494845360824" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.010309278350515464" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.030927835051546393" reward="-0.0026483603913737435"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.06493506493506493" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Opponent/Attack/Mid/Ahead" probability="0.025974025974025976" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Ahead" probability="0.07792207792207792" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.7142857142857143" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.025974025974025976" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Far/Ahead" probability="0.06493506493506493" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.012987012987012988" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Side" probability="0.012987012987012988" reward="-0.0010310884065578977"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.043478260869565216" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Teammate/Attack/Mid/Side" probability="0.08695652173913043" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Near/Side" probability="0.021739130434782608" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5869565217391305" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.15217391304347827" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.043478260869565216" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.043478260869565216" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.021739130434782608" reward="0.0012571492836289274"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.037037037037037035" reward="-0.0019251810209365565"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.8888888888888888" reward="-0.0019251810209365565"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.037037037037037035" reward="-0.0019251810209365565"/>
  <transition from="Loose/Attack/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.037037037037037035" reward="-0.0019251810209365565"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.391304347826087" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.043478260869565216" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.34782608695652173" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.043478260869565216" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.08695652173913043" reward="-0.0046534943517303065"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.19791666666666666" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Side" probability="0.010416666666666666" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.010416666666666666" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.3333333333333333" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.010416666666666666" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.3854166666666667" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.041666666666666664" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.010416666666666666" reward="0.005872615621105709"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.02564102564102564" reward="-0.0014751487980215288"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.10256410256410256" reward="-0.0014751487980215288"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.10256410256410256" reward="-0.0014751487980215288"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6923076923076923" reward="-0.0014751487980215288"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.05128205128205128" reward="-0.0014751487980215288"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.02564102564102564" reward="-0.0014751487980215288"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.11538461538461539" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.01282051282051282" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Opponent/Defence/Far/Ahead" probability="0.01282051282051282" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.14102564102564102" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.6538461538461539" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Side" probability="0.01282051282051282" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.01282051282051282" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.01282051282051282" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="MatchEnd" probability="0.02564102564102564" reward="7.143028339297911e-05"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.007766990291262136" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.06796116504854369" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Opponent/Defence/Far/Ahead" probability="0.003883495145631068" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.06796116504854369" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7825242718446602" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Side" probability="0.003883495145631068" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.04854368932038835" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.001941747572815534" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.013592233009708738" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="MatchEnd" probability="0.001941747572815534" reward="0.002034452779991592"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.04" reward="-0.002810796028817729"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.12" reward="-0.002810796028817729"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.76" reward="-0.002810796028817729"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.08" reward="-0.002810796028817729"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0392156862745098" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Mid/Side" probability="0.0392156862745098" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Ahead" probability="0.6862745098039216" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Side" probability="0.11764705882352941" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.0392156862745098" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.058823529411764705" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Side" action="Support" to="Loose/Midfield/Far/Side" probability="0.0196078431372549" reward="0.01676864199502172"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.0625" reward="-0.0048861637473350695"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Side" probability="0.03125" reward="-0.0048861637473350695"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.0625" reward="-0.0048861637473350695"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.03125" reward="-0.0048861637473350695"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.8125" reward="-0.0048861637473350695"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.9473684210526315" reward="-0.003339595065947622"/>
  <transition from="Loose/Defence/Far/Behind" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.05263157894736842" reward="-0.003339595065947622"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Teammate/Defence/Mid/Side" probability="0.05555555555555555" reward="-0.0033576998988402397"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Opponent/Defence/Far/Side" probability="0.05555555555555555" reward="-0.0033576998988402397"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Mid/Behind" probability="0.05555555555555555" reward="-0.0033576998988402397"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Defence/Far/Behind" probability="0.7777777777777778" reward="-0.0033576998988402397"/>
  <transition from="Loose/Defence/Far/Behind" action="Support" to="Loose/Midfield/Far/Behind" probability="0.05555555555555555" reward="-0.0033576998988402397"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.004484304932735426" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.02466367713004484" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Opponent/Defence/Far/Side" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Opponent/Defence/Far/Behind" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Side" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Mid/Behind" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.02242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Side" probability="0.020179372197309416" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.8430493273542601" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Side" probability="0.002242152466367713" reward="-0.0018372013213146406"/>
  <transition from="Loose/Defence/Far/Behind" action="MarkOpponent" to="Loose/Midfield/Far/Behind" probability="0.06726457399103139" reward="-0.0018372013213146406"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4666666666666667" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.08888888888888889" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.022222222222222223" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.044444444444444446" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.022222222222222223" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.022222222222222223" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.022222222222222223" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.022222222222222223" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.17777777777777778" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.08888888888888889" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.022222222222222223" reward="-0.003918211371715086"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.2727272727272727" reward="0.011535404650511505"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.09090909090909091" reward="0.011535404650511505"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.09090909090909091" reward="0.011535404650511505"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.2727272727272727" reward="0.011535404650511505"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.09090909090909091" reward="0.011535404650511505"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.18181818181818182" reward="0.011535404650511505"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.07368421052631578" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.09473684210526316" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.010526315789473684" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.010526315789473684" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.010526315789473684" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.031578947368421054" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.042105263157894736" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.021052631578947368" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.021052631578947368" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.07368421052631578" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.031578947368421054" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.031578947368421054" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3157894736842105" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.010526315789473684" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.05263157894736842" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.15789473684210525" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.010526315789473684" reward="0.005482755316273779"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.07692307692307693" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.07692307692307693" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.07692307692307693" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.3076923076923077" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.15384615384615385" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.07692307692307693" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.23076923076923078" reward="0.0006058949603785809"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.08571428571428572" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.02857142857142857" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.02857142857142857" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.11428571428571428" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.02857142857142857" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.42857142857142855" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.2571428571428571" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="MatchEnd" probability="0.02857142857142857" reward="0.0015108994842544677"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.015" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.095" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.025" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Side" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.01" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.02" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.05" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.02" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.01" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.53" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.015" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.17" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.005" reward="0.008078731525789128"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.11801242236024845" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.012422360248447204" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.006211180124223602" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.006211180124223602" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.006211180124223602" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.06832298136645963" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Side" probability="0.031055900621118012" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5403726708074534" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.006211180124223602" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.19875776397515527" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.006211180124223602" reward="0.0031286067659378903"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.04081632653061224" reward="0.001837701828903631"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Side" probability="0.02040816326530612" reward="0.001837701828903631"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.02040816326530612" reward="0.001837701828903631"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Near/Ahead" probability="0.10204081632653061" reward="0.001837701828903631"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.6122448979591837" reward="0.001837701828903631"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.20408163265306123" reward="0.001837701828903631"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.3125" reward="0.009609843901212977"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.25" reward="0.009609843901212977"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.4375" reward="0.009609843901212977"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.029411764705882353" reward="-0.012887492688604965"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.17647058823529413" reward="-0.012887492688604965"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.11764705882352941" reward="-0.012887492688604965"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.6764705882352942" reward="-0.012887492688604965"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.006211180124223602" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.024844720496894408" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.006211180124223602" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.08695652173913043" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.006211180124223602" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.018633540372670808" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.07453416149068323" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.7577639751552795" reward="-0.0036795760016170003"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.018633540372670808" reward="-0.0036795760016170003"/>
</coulomb-mdp>
