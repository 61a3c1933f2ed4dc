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
  <state name="Teammate/Attack/Near/Side" terminal="true"/>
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
  <state name="Loose/Attack/At/Behind"/>
  <state name="Loose/Attack/Near/Ahead"/>
  <state name="Loose/Attack/Near/Side"/>
  <state name="Loose/Attack/Near/Behind"/>
  <state name="Loose/Attack/Mid/Ahead"/>
  <state name="Loose/Attack/Mid/Side"/>
  <state name="Loose/Attack/Mid/Behind" terminal="true"/>
  <state name="Loose/Attack/Far/Ahead" terminal="true"/>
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
  <state name="MatchEnd" terminal="true"/>
  <action name="Shoot"/>
  <action name="Pass"/>
  <action name="Dribble"/>
  <action name="GotoGoal"/>
  <action name="GotoBall"/>
  <action name="Intercept"/>
  <action name="Support"/>
  <action name="MarkOpponent"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.6923076923076923" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.004048582995951417" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Ahead" probability="0.03643724696356275" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Teammate/Attack/At/Side" probability="0.008097165991902834" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Opponent/Attack/At/Ahead" probability="0.06072874493927125" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.19433198380566802" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Shoot" to="Loose/Attack/At/Side" probability="0.004048582995951417" reward="0.0013529131215994097"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.8170731707317073" reward="0.00014162044890688778"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.012195121951219513" reward="0.00014162044890688778"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Teammate/Attack/At/Ahead" probability="0.012195121951219513" reward="0.00014162044890688778"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Opponent/Attack/At/Ahead" probability="0.012195121951219513" reward="0.00014162044890688778"/>
  <transition from="Me/Attack/At/Ahead" action="Pass" to="Loose/Attack/At/Ahead" probability="0.14634146341463414" reward="0.00014162044890688778"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Me/Attack/At/Ahead" probability="0.6" reward="0.0017087066798981646"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Attack/At/Ahead" probability="0.3" reward="0.0017087066798981646"/>
  <transition from="Me/Attack/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.1" reward="0.0017087066798981646"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.7210884353741497" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.006802721088435374" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Ahead" probability="0.047619047619047616" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Teammate/Defence/At/Side" probability="0.006802721088435374" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Ahead" probability="0.02040816326530612" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Opponent/Defence/At/Side" probability="0.006802721088435374" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.17687074829931973" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.006802721088435374" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Shoot" to="MatchEnd" probability="0.006802721088435374" reward="-0.0013987636908374308"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.7089397089397089" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.012474012474012475" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.05197505197505198" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Ahead" probability="0.0498960498960499" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Opponent/Defence/At/Side" probability="0.004158004158004158" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Defence/At/Ahead" probability="0.1683991683991684" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.002079002079002079" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Pass" to="MatchEnd" probability="0.002079002079002079" reward="-0.0010322193412711555"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.8947368421052632" reward="-0.0016509399806785906"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.017543859649122806" reward="-0.0016509399806785906"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Teammate/Defence/At/Ahead" probability="0.03508771929824561" reward="-0.0016509399806785906"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Opponent/Defence/At/Ahead" probability="0.017543859649122806" reward="-0.0016509399806785906"/>
  <transition from="Me/Defence/At/Ahead" action="Dribble" to="Loose/Defence/At/Ahead" probability="0.03508771929824561" reward="-0.0016509399806785906"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.855072463768116" reward="-0.005829743922290258"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.028985507246376812" reward="-0.005829743922290258"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Teammate/Defence/At/Ahead" probability="0.043478260869565216" reward="-0.005829743922290258"/>
  <transition from="Me/Defence/At/Ahead" action="GotoGoal" to="Opponent/Defence/At/Ahead" probability="0.07246376811594203" reward="-0.005829743922290258"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Attack/At/Ahead" probability="0.014962593516209476" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Defence/At/Ahead" probability="0.0024937655860349127" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Me/Midfield/At/Ahead" probability="0.7905236907730673" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Ahead" probability="0.00997506234413965" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/At/Side" probability="0.0024937655860349127" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Teammate/Midfield/Near/Ahead" probability="0.0024937655860349127" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Ahead" probability="0.0199501246882793" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Opponent/Midfield/At/Side" probability="0.007481296758104738" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Attack/At/Ahead" probability="0.0024937655860349127" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Defence/At/Ahead" probability="0.0024937655860349127" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Ahead" probability="0.14214463840399003" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Shoot" to="Loose/Midfield/At/Side" probability="0.0024937655860349127" reward="0.0008283898433822419"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Attack/At/Ahead" probability="0.005917159763313609" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Defence/At/Ahead" probability="0.011834319526627219" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Me/Midfield/At/Ahead" probability="0.7514792899408284" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Defence/At/Ahead" probability="0.011834319526627219" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Ahead" probability="0.08284023668639054" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Teammate/Midfield/At/Side" probability="0.011834319526627219" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Opponent/Midfield/At/Ahead" probability="0.01775147928994083" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="Loose/Midfield/At/Ahead" probability="0.10059171597633136" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Pass" to="MatchEnd" probability="0.005917159763313609" reward="0.00018163828392938808"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Defence/At/Ahead" probability="0.08108108108108109" reward="-0.007051688266356098"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Me/Midfield/At/Ahead" probability="0.7027027027027027" reward="-0.007051688266356098"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Teammate/Midfield/At/Side" probability="0.02702702702702703" reward="-0.007051688266356098"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Opponent/Midfield/At/Ahead" probability="0.10810810810810811" reward="-0.007051688266356098"/>
  <transition from="Me/Midfield/At/Ahead" action="Dribble" to="Loose/Midfield/At/Ahead" probability="0.08108108108108109" reward="-0.007051688266356098"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Defence/At/Ahead" probability="0.058823529411764705" reward="-0.0013992792216935776"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Me/Midfield/At/Ahead" probability="0.7941176470588235" reward="-0.0013992792216935776"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Teammate/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.0013992792216935776"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Opponent/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.0013992792216935776"/>
  <transition from="Me/Midfield/At/Ahead" action="GotoGoal" to="Loose/Midfield/At/Ahead" probability="0.029411764705882353" reward="-0.0013992792216935776"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Me/Attack/At/Ahead" probability="0.25" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.15" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.1" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.05" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.05" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.15" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.05" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.05" reward="-0.005535248806657093"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Ahead" probability="0.1" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/At/Side" probability="0.1" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.1" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Attack/Near/Side" probability="0.1" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.2" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Ahead" probability="0.1" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/At/Side" action="Support" to="Loose/Attack/At/Side" probability="0.3" reward="0.00042772875341759626"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Ahead" probability="0.034482758620689655" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/At/Side" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.25862068965517243" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Near/Side" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.1896551724137931" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.08620689655172414" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05172413793103448" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Opponent/Attack/Near/Ahead" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Ahead" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/At/Side" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.20689655172413793" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Near/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.017241379310344827" reward="0.0025323401497441785"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.03125" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.6651785714285714" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.03125" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.004464285714285714" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Opponent/Attack/Mid/Ahead" probability="0.004464285714285714" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.008928571428571428" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.004464285714285714" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.15625" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.013392857142857142" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.008928571428571428" reward="-0.00014230031440928218"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.12903225806451613" reward="-0.0005201701592996802"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.6129032258064516" reward="-0.0005201701592996802"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.12903225806451613" reward="-0.0005201701592996802"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.06451612903225806" reward="-0.0005201701592996802"/>
  <transition from="Teammate/Attack/Far/Ahead" action="Support" to="Loose/Attack/Far/Behind" probability="0.06451612903225806" reward="-0.0005201701592996802"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.14864864864864866" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.1891891891891892" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.10810810810810811" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.2702702702702703" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.10810810810810811" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.013513513513513514" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.013513513513513514" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.013513513513513514" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.013513513513513514" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.02702702702702703" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Opponent/Defence/At/Ahead" probability="0.013513513513513514" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Ahead" action="Support" to="Loose/Defence/At/Ahead" probability="0.08108108108108109" reward="-0.00039271204481068086"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4" reward="-0.001515253406510232"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.1" reward="-0.001515253406510232"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.1" reward="-0.001515253406510232"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.001515253406510232"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Teammate/Defence/Near/Behind" probability="0.1" reward="-0.001515253406510232"/>
  <transition from="Teammate/Defence/At/Side" action="GotoBall" to="Loose/Defence/At/Side" probability="0.2" reward="-0.001515253406510232"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.1" reward="-0.0003158714711797858"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="-0.0003158714711797858"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.0003158714711797858"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.1" reward="-0.0003158714711797858"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.1" reward="-0.0003158714711797858"/>
  <transition from="Teammate/Defence/At/Side" action="Support" to="Loose/Defence/At/Side" probability="0.1" reward="-0.0003158714711797858"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.05263157894736842" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.09649122807017543" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.03508771929824561" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.6578947368421053" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.02631578947368421" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.043859649122807015" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.008771929824561403" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Behind" probability="0.008771929824561403" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.008771929824561403" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.017543859649122806" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.008771929824561403" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.008771929824561403" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.017543859649122806" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.008771929824561403" reward="-0.0018529463300954578"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Me/Defence/At/Ahead" probability="0.1" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/At/Ahead" probability="0.05" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.5" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.1" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.15" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.05" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Intercept" to="Opponent/Defence/At/Ahead" probability="0.05" reward="-0.0004350293842252919"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Me/Defence/At/Ahead" probability="0.008968609865470852" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.008968609865470852" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/At/Side" probability="0.017937219730941704" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.4304932735426009" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.07174887892376682" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Near/Behind" probability="0.004484304932735426" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.3273542600896861" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.008968609865470852" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.02242152466367713" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.013452914798206279" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.053811659192825115" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Near/Ahead" probability="0.008968609865470852" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.004484304932735426" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.008968609865470852" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Ahead" action="Support" to="MatchEnd" probability="0.008968609865470852" reward="0.0006953137074319732"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Ahead" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/At/Side" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.3387096774193548" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.16129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Near/Behind" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.20967741935483872" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.0967741935483871" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.04838709677419355" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Opponent/Defence/Near/Side" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Defence/Near/Side" probability="0.03225806451612903" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Near/Side" action="Support" to="MatchEnd" probability="0.016129032258064516" reward="-0.0009584252969262702"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.05263157894736842" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.05263157894736842" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.7631578947368421" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.02631578947368421" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.02631578947368421" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.02631578947368421" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.02631578947368421" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.02631578947368421" reward="-0.0006153706564767837"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.16444444444444445" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Side" probability="0.017777777777777778" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Behind" probability="0.0022222222222222222" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.5977777777777777" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Side" probability="0.02666666666666667" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.028888888888888888" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.02666666666666667" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.044444444444444446" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.0022222222222222222" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Opponent/Defence/Mid/Ahead" probability="0.0044444444444444444" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Near/Ahead" probability="0.006666666666666667" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.04888888888888889" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.011111111111111112" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.008888888888888889" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.0022222222222222222" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.0022222222222222222" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.0044444444444444444" reward="-0.0005698441987370811"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.01856763925729443" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Side" probability="0.007957559681697613" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.8806366047745358" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Side" probability="0.005305039787798408" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.015915119363395226" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03183023872679045" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Opponent/Defence/Mid/Ahead" probability="0.002652519893899204" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.03183023872679045" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.005305039787798408" reward="-0.0014801257961768383"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Near/Ahead" probability="0.06666666666666667" reward="-0.0018930207922856033"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.8333333333333334" reward="-0.0018930207922856033"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.03333333333333333" reward="-0.0018930207922856033"/>
  <transition from="Teammate/Defence/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.06666666666666667" reward="-0.0018930207922856033"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.09259259259259259" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Near/Side" probability="0.018518518518518517" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.5925925925925926" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Mid/Side" probability="0.1111111111111111" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Defence/Far/Side" probability="0.037037037037037035" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.05555555555555555" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.037037037037037035" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.037037037037037035" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Mid/Side" action="Support" to="Loose/Defence/Far/Behind" probability="0.018518518518518517" reward="0.002043142619510408"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.06140350877192982" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Side" probability="0.0043859649122807015" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.6052631578947368" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.0043859649122807015" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.0043859649122807015" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.25" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.07017543859649122" reward="-0.0006722264025031505"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.047619047619047616" reward="-0.00479287474076273"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.7619047619047619" reward="-0.00479287474076273"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.14285714285714285" reward="-0.00479287474076273"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.047619047619047616" reward="-0.00479287474076273"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.05555555555555555" reward="0.00144622862816268"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.6481481481481481" reward="0.00144622862816268"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.018518518518518517" reward="0.00144622862816268"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.09259259259259259" reward="0.00144622862816268"/>
  <transition from="Teammate/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.18518518518518517" reward="0.00144622862816268"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02564102564102564" reward="0.0007868653466923095"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Side" probability="0.02564102564102564" reward="0.0007868653466923095"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.7692307692307693" reward="0.0007868653466923095"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.11538461538461539" reward="0.0007868653466923095"/>
  <transition from="Teammate/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.0641025641025641" reward="0.0007868653466923095"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.4117647058823529" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.17647058823529413" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.17647058823529413" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Behind" probability="0.058823529411764705" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.058823529411764705" reward="-0.004573017915284007"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.16666666666666666" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.03333333333333333" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Defence/At/Ahead" probability="0.03333333333333333" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.16666666666666666" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.03333333333333333" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.16666666666666666" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.23333333333333334" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.03333333333333333" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Ahead" probability="0.06666666666666667" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.03333333333333333" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.03333333333333333" reward="-0.0015310941534181887"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.0625" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.125" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.0625" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Defence/Near/Side" probability="0.0625" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.0625" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.25" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.125" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.0625" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Opponent/Midfield/At/Side" probability="0.0625" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.125" reward="0.0005167667372600333"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.09090909090909091" reward="-0.010614433191106193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.2727272727272727" reward="-0.010614433191106193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.09090909090909091" reward="-0.010614433191106193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.2727272727272727" reward="-0.010614433191106193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.2727272727272727" reward="-0.010614433191106193"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.05263157894736842" reward="-0.0015677343436340525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.15789473684210525" reward="-0.0015677343436340525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.42105263157894735" reward="-0.0015677343436340525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.05263157894736842" reward="-0.0015677343436340525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.15789473684210525" reward="-0.0015677343436340525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.15789473684210525" reward="-0.0015677343436340525"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.008849557522123894" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Attack/Near/Ahead" probability="0.01327433628318584" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.017699115044247787" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.022123893805309734" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.030973451327433628" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/At/Side" probability="0.004424778761061947" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.4557522123893805" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.05752212389380531" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Near/Behind" probability="0.004424778761061947" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.28761061946902655" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.01327433628318584" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.061946902654867256" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.022123893805309734" reward="-0.0004348571786136493"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Near/Behind" probability="0.023255813953488372" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.023255813953488372" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.046511627906976744" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Ahead" probability="0.023255813953488372" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/At/Side" probability="0.023255813953488372" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.23255813953488372" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Near/Side" probability="0.06976744186046512" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.3953488372093023" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.06976744186046512" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Near/Side" probability="0.06976744186046512" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Near/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.023255813953488372" reward="0.0008741398581682082"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.011494252873563218" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Near/Ahead" probability="0.022988505747126436" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.19540229885057472" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.011494252873563218" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.632183908045977" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.022988505747126436" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.011494252873563218" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.09195402298850575" reward="-0.0011464767633880574"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.005714285714285714" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.04" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Near/Ahead" probability="0.005714285714285714" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.04" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.1657142857142857" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Side" probability="0.011428571428571429" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.6114285714285714" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Side" probability="0.03428571428571429" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.005714285714285714" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.005714285714285714" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.06857142857142857" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Intercept" to="MatchEnd" probability="0.005714285714285714" reward="-0.0011843340717202474"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Me/Midfield/At/Ahead" probability="0.0012674271229404308" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.0025348542458808617" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Near/Ahead" probability="0.0025348542458808617" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.016476552598225603" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0012674271229404308" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Ahead" probability="0.010139416983523447" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Near/Side" probability="0.0025348542458808617" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.8060836501901141" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.0025348542458808617" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.03802281368821293" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0012674271229404308" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.0012674271229404308" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.0012674271229404308" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.10392902408111533" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.0038022813688212928" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.0025348542458808617" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="Support" to="MatchEnd" probability="0.0025348542458808617" reward="-2.045433474836813e-05"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Attack/Mid/Ahead" probability="0.013157894736842105" reward="-0.0022564373499828045"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Defence/Mid/Ahead" probability="0.02631578947368421" reward="-0.0022564373499828045"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.8157894736842105" reward="-0.0022564373499828045"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.039473684210526314" reward="-0.0022564373499828045"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.013157894736842105" reward="-0.0022564373499828045"/>
  <transition from="Teammate/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.09210526315789473" reward="-0.0022564373499828045"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.030303030303030304" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.030303030303030304" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.7575757575757576" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.06060606060606061" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.030303030303030304" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Side" probability="0.06060606060606061" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Behind" probability="0.030303030303030304" reward="0.0038204861132566112"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.2" reward="-0.0002493294883437036"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Teammate/Midfield/Far/Ahead" probability="0.7333333333333333" reward="-0.0002493294883437036"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.06666666666666667" reward="-0.0002493294883437036"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Attack/Far/Ahead" probability="0.005076142131979695" reward="-0.0001666207173252892"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.005076142131979695" reward="-0.0001666207173252892"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.07614213197969544" reward="-0.0001666207173252892"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.005076142131979695" reward="-0.0001666207173252892"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.817258883248731" reward="-0.0001666207173252892"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.07614213197969544" reward="-0.0001666207173252892"/>
  <transition from="Teammate/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.015228426395939087" reward="-0.0001666207173252892"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.3333333333333333" reward="0.0009039130605727682"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.16666666666666666" reward="0.0009039130605727682"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Opponent/Attack/At/Side" probability="0.08333333333333333" reward="0.0009039130605727682"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.3333333333333333" reward="0.0009039130605727682"/>
  <transition from="Opponent/Attack/At/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.08333333333333333" reward="0.0009039130605727682"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.3333333333333333" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Side" probability="0.047619047619047616" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.14285714285714285" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.19047619047619047" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.047619047619047616" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.09523809523809523" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Side" probability="0.09523809523809523" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Defence/At/Ahead" action="GotoBall" to="MatchEnd" probability="0.047619047619047616" reward="-0.0001802180693629412"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.25" reward="-7.618732766013598e-06"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.08333333333333333" reward="-7.618732766013598e-06"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Opponent/Midfield/At/Ahead" probability="0.08333333333333333" reward="-7.618732766013598e-06"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.4166666666666667" reward="-7.618732766013598e-06"/>
  <transition from="Opponent/Midfield/At/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.16666666666666666" reward="-7.618732766013598e-06"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.13333333333333333" reward="-0.004732091845289114"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.004732091845289114"/>
  <transition from="Opponent/Midfield/Far/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.6666666666666666" reward="-0.004732091845289114"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.25555555555555554" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.022222222222222223" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.05555555555555555" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.011111111111111112" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.011111111111111112" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Opponent/Attack/At/Ahead" probability="0.044444444444444446" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.3" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.011111111111111112" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.2" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.022222222222222223" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.011111111111111112" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.03333333333333333" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.011111111111111112" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.011111111111111112" reward="0.003020226447542306"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.2857142857142857" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.19047619047619047" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Teammate/Attack/Near/Ahead" probability="0.047619047619047616" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.09523809523809523" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.19047619047619047" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.047619047619047616" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.047619047619047616" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.09523809523809523" reward="0.0031234081156739303"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.14285714285714285" reward="-0.006424260804797834"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/At/Side" probability="0.07142857142857142" reward="-0.006424260804797834"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Teammate/Attack/At/Behind" probability="0.14285714285714285" reward="-0.006424260804797834"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.21428571428571427" reward="-0.006424260804797834"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.14285714285714285" reward="-0.006424260804797834"/>
  <transition from="Loose/Attack/At/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.2857142857142857" reward="-0.006424260804797834"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Me/Attack/At/Ahead" probability="0.07407407407407407" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Opponent/Attack/Near/Ahead" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Behind" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.37037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.2222222222222222" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.07407407407407407" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="GotoBall" to="MatchEnd" probability="0.037037037037037035" reward="-0.0041539596230072235"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.06542056074766354" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.018691588785046728" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Side" probability="0.018691588785046728" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.14018691588785046" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/At/Ahead" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.028037383177570093" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Side" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.028037383177570093" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.3644859813084112" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.018691588785046728" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.04672897196261682" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.11214953271028037" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.028037383177570093" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Behind" probability="0.037383177570093455" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.018691588785046728" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.009345794392523364" reward="-0.0007624986690795414"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Teammate/Attack/Near/Side" probability="0.04" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Opponent/Attack/Near/Side" probability="0.04" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.04" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.08" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.12" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.04" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.04" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.08" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.36" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.12" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.04" reward="-0.007073734306486921"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Near/Behind" probability="0.06666666666666667" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Teammate/Attack/Mid/Behind" probability="0.06666666666666667" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/At/Side" probability="0.06666666666666667" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.13333333333333333" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.06666666666666667" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.2" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.3333333333333333" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Near/Behind" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.06666666666666667" reward="-0.013969183145833126"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Teammate/Attack/Mid/Ahead" probability="0.14285714285714285" reward="-0.007640152616043823"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Opponent/Attack/Mid/Ahead" probability="0.07142857142857142" reward="-0.007640152616043823"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.07142857142857142" reward="-0.007640152616043823"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Behind" probability="0.14285714285714285" reward="-0.007640152616043823"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5" reward="-0.007640152616043823"/>
  <transition from="Loose/Attack/Mid/Ahead" action="GotoBall" to="Loose/Attack/Far/Side" probability="0.07142857142857142" reward="-0.007640152616043823"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Near/Ahead" probability="0.01015228426395939" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Ahead" probability="0.14720812182741116" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Teammate/Attack/Mid/Side" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Near/Side" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Ahead" probability="0.02030456852791878" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Opponent/Attack/Mid/Side" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.01015228426395939" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.1065989847715736" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.025380710659898477" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.01015228426395939" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.5228426395939086" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Side" probability="0.04060913705583756" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Ahead" probability="0.04060913705583756" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Attack/Far/Behind" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.015228426395939087" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.005076142131979695" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.015228426395939087" reward="-0.002339891236986331"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Teammate/Attack/Mid/Ahead" probability="0.09090909090909091" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Ahead" probability="0.045454545454545456" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Near/Behind" probability="0.045454545454545456" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5454545454545454" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Side" probability="0.045454545454545456" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Attack/Far/Ahead" probability="0.13636363636363635" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.045454545454545456" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.045454545454545456" reward="-0.010792964167876767"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Teammate/Attack/Mid/Side" probability="0.034482758620689655" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Opponent/Attack/Mid/Side" probability="0.06896551724137931" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.06896551724137931" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Near/Side" probability="0.034482758620689655" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.5172413793103449" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.20689655172413793" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Mid/Behind" probability="0.034482758620689655" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="GotoBall" to="Loose/Attack/Far/Ahead" probability="0.034482758620689655" reward="-0.013132980652129873"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.5454545454545454" reward="-0.023537379838817984"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Mid/Side" probability="0.18181818181818182" reward="-0.023537379838817984"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Ahead" probability="0.18181818181818182" reward="-0.023537379838817984"/>
  <transition from="Loose/Attack/Mid/Side" action="Support" to="Loose/Attack/Far/Side" probability="0.09090909090909091" reward="-0.023537379838817984"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Me/Defence/At/Ahead" probability="0.4426229508196721" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Ahead" probability="0.13114754098360656" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Teammate/Defence/At/Side" probability="0.01639344262295082" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Ahead" probability="0.08196721311475409" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/At/Side" probability="0.01639344262295082" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Opponent/Defence/Near/Ahead" probability="0.01639344262295082" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/At/Ahead" probability="0.2786885245901639" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/At/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.01639344262295082" reward="7.401479345477966e-05"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Defence/Mid/Ahead" probability="0.2909090909090909" reward="0.008743498536888257"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.01818181818181818" reward="0.008743498536888257"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Opponent/Defence/Mid/Ahead" probability="0.01818181818181818" reward="0.008743498536888257"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Near/Ahead" probability="0.01818181818181818" reward="0.008743498536888257"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.38181818181818183" reward="0.008743498536888257"/>
  <transition from="Loose/Defence/Mid/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.2727272727272727" reward="0.008743498536888257"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.2857142857142857" reward="0.004177025926972361"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.4523809523809524" reward="0.004177025926972361"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.23809523809523808" reward="0.004177025926972361"/>
  <transition from="Loose/Defence/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.023809523809523808" reward="0.004177025926972361"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.2361111111111111" reward="-0.001443180625621692"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Opponent/Defence/Far/Ahead" probability="0.027777777777777776" reward="-0.001443180625621692"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Mid/Ahead" probability="0.06944444444444445" reward="-0.001443180625621692"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Ahead" probability="0.6111111111111112" reward="-0.001443180625621692"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.041666666666666664" reward="-0.001443180625621692"/>
  <transition from="Loose/Defence/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.013888888888888888" reward="-0.001443180625621692"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Mid/Ahead" probability="0.05555555555555555" reward="0.0013008287203404012"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Teammate/Defence/Far/Ahead" probability="0.09259259259259259" reward="0.0013008287203404012"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.1111111111111111" reward="0.0013008287203404012"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Ahead" probability="0.7037037037037037" reward="0.0013008287203404012"/>
  <transition from="Loose/Defence/Far/Ahead" action="Intercept" to="Loose/Defence/Far/Behind" probability="0.037037037037037035" reward="0.0013008287203404012"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.007874015748031496" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.05511811023622047" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.09448818897637795" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.7795275590551181" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Defence/Far/Behind" probability="0.03937007874015748" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.007874015748031496" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.015748031496062992" reward="0.00011658210357849306"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Teammate/Defence/Far/Ahead" probability="0.08547008547008547" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Mid/Ahead" probability="0.002849002849002849" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Opponent/Defence/Far/Ahead" probability="0.002849002849002849" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Mid/Ahead" probability="0.08262108262108261" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Ahead" probability="0.7891737891737892" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Defence/Far/Behind" probability="0.02849002849002849" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.002849002849002849" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Ahead" action="MarkOpponent" to="MatchEnd" probability="0.005698005698005698" reward="0.0022160383033757564"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Teammate/Defence/Far/Ahead" probability="0.3" reward="-0.01040269845946134"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Mid/Behind" probability="0.05" reward="-0.01040269845946134"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Side" probability="0.1" reward="-0.01040269845946134"/>
  <transition from="Loose/Defence/Far/Behind" action="GotoBall" to="Loose/Defence/Far/Behind" probability="0.55" reward="-0.01040269845946134"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.35" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.05" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/At/Side" probability="0.025" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.0125" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.05" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.0125" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0125" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.2625" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.0375" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.15" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0125" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.025" reward="0.0024154870719495175"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.0625" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.0625" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Ahead" probability="0.0625" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Attack/At/Side" probability="0.0625" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.25" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.1875" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.125" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.0625" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/At/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.125" reward="0.00012575404578238104"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Me/Midfield/At/Ahead" probability="0.08888888888888889" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Attack/At/Ahead" probability="0.022222222222222223" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/At/Ahead" probability="0.044444444444444446" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.06666666666666667" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Teammate/Midfield/Near/Side" probability="0.022222222222222223" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Opponent/Midfield/Near/Ahead" probability="0.022222222222222223" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/At/Side" probability="0.022222222222222223" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.044444444444444446" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.022222222222222223" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.26666666666666666" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.08888888888888889" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.1111111111111111" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.15555555555555556" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.022222222222222223" reward="0.0050995530847348465"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Attack/At/Ahead" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Me/Midfield/At/Ahead" probability="0.0625" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Attack/At/Ahead" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Ahead" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/At/Side" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.08035714285714286" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Opponent/Attack/Near/Ahead" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Opponent/Midfield/Near/Ahead" probability="0.017857142857142856" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/At/Ahead" probability="0.017857142857142856" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/At/Side" probability="0.017857142857142856" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.026785714285714284" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.017857142857142856" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.026785714285714284" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Side" probability="0.05357142857142857" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/At/Behind" probability="0.008928571428571428" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.3392857142857143" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.044642857142857144" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.026785714285714284" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.19642857142857142" reward="0.010117246026256738"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Teammate/Midfield/Near/Ahead" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Opponent/Midfield/At/Ahead" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Ahead" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Side" probability="0.07692307692307693" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/At/Behind" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.11538461538461539" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Side" probability="0.23076923076923078" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Near/Behind" probability="0.15384615384615385" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.038461538461538464" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.07692307692307693" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Near/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.07692307692307693" reward="-0.0005402109554412007"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.09259259259259259" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Side" probability="0.009259259259259259" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.009259259259259259" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.009259259259259259" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Near/Ahead" probability="0.018518518518518517" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Ahead" probability="0.018518518518518517" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Attack/Mid/Side" probability="0.009259259259259259" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.06481481481481481" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.5555555555555556" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.018518518518518517" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.19444444444444445" reward="0.002649917170123076"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Near/Ahead" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Teammate/Midfield/Mid/Ahead" probability="0.1336405529953917" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Mid/Ahead" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Opponent/Midfield/Far/Ahead" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/At/Behind" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Ahead" probability="0.013824884792626729" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Side" probability="0.013824884792626729" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Near/Behind" probability="0.009216589861751152" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Attack/Mid/Ahead" probability="0.02304147465437788" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Defence/Mid/Ahead" probability="0.009216589861751152" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/At/Ahead" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Ahead" probability="0.1336405529953917" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Side" probability="0.009216589861751152" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Near/Behind" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Ahead" probability="0.47465437788018433" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Mid/Side" probability="0.009216589861751152" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Ahead" probability="0.1382488479262673" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Intercept" to="Loose/Midfield/Far/Behind" probability="0.004608294930875576" reward="0.004879599309649865"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Defence/Mid/Ahead" probability="0.009389671361502348" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Teammate/Midfield/Mid/Ahead" probability="0.107981220657277" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Near/Side" probability="0.009389671361502348" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.018779342723004695" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Ahead" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Mid/Side" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/At/Side" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Ahead" probability="0.07981220657276995" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Near/Behind" probability="0.004694835680751174" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5539906103286385" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.014084507042253521" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.17370892018779344" reward="0.001706918158257421"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Near/Ahead" probability="0.037037037037037035" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Teammate/Midfield/Mid/Ahead" probability="0.16666666666666666" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Opponent/Midfield/Mid/Ahead" probability="0.018518518518518517" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Near/Side" probability="0.018518518518518517" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Ahead" probability="0.018518518518518517" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Attack/Mid/Side" probability="0.018518518518518517" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.5925925925925926" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.12962962962962962" reward="0.005482217754700732"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Ahead" probability="0.038461538461538464" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Teammate/Midfield/Mid/Side" probability="0.038461538461538464" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Near/Ahead" probability="0.07692307692307693" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.4230769230769231" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Side" probability="0.15384615384615385" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Mid/Behind" probability="0.038461538461538464" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.23076923076923078" reward="0.01671356920656168"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Teammate/Midfield/Mid/Side" probability="0.09090909090909091" reward="0.010637280632087527"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Attack/Mid/Ahead" probability="0.09090909090909091" reward="0.010637280632087527"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.5454545454545454" reward="0.010637280632087527"/>
  <transition from="Loose/Midfield/Mid/Side" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.2727272727272727" reward="0.010637280632087527"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Teammate/Midfield/Far/Ahead" probability="0.07142857142857142" reward="-0.019083244042681802"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.019083244042681802"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Opponent/Midfield/Far/Ahead" probability="0.35714285714285715" reward="-0.019083244042681802"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Mid/Ahead" probability="0.07142857142857142" reward="-0.019083244042681802"/>
  <transition from="Loose/Midfield/Far/Ahead" action="GotoBall" to="Loose/Midfield/Far/Ahead" probability="0.42857142857142855" reward="-0.019083244042681802"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Defence/Far/Ahead" probability="0.0064516129032258064" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Teammate/Midfield/Far/Ahead" probability="0.07741935483870968" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Mid/Ahead" probability="0.0064516129032258064" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Opponent/Midfield/Far/Ahead" probability="0.06451612903225806" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Defence/Far/Ahead" probability="0.01935483870967742" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Ahead" probability="0.12258064516129032" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Mid/Side" probability="0.0064516129032258064" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Ahead" probability="0.6774193548387096" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="Loose/Midfield/Far/Behind" probability="0.012903225806451613" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="Support" to="MatchEnd" probability="0.0064516129032258064" reward="-0.010869132299032788"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Teammate/Midfield/Far/Ahead" probability="0.2" reward="-0.01443618126041219"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Mid/Ahead" probability="0.2" reward="-0.01443618126041219"/>
  <transition from="Loose/Midfield/Far/Ahead" action="MarkOpponent" to="Loose/Midfield/Far/Ahead" probability="0.6" reward="-0.01443618126041219"/>
</coulomb-mdp>
