<?xml version="1.0"?>
<!-- Coach-supervised error correction (thesis §4.1): the coach's ground-truth targets for
     F_move teach the move charges of the ball-winning and ball-carrying decisions and the
     move risk coefficients, online, against the baseline.
     short: about 2 minutes on these machines (100 one-minute matches); long: 1000 matches. -->
<coulomb-experiment format="1" name="error-correction-vs-baseline">
  <learner name="error-correction" rate="0.02" batch_seconds="1" seed="11"/>
  <team file="../teams/baseline.xml"/>
  <opponent file="../teams/baseline.xml"/>
  <scene file="../scenes/msl.xml"/>
  <tune parameters="charge.GotoBall.move.*"/>
  <tune parameters="charge.Intercept.move.*"/>
  <tune parameters="charge.Dribble.move.*"/>
  <tune parameters="charge.GotoGoal.move.*"/>
  <tune parameters="risk.Attack.move"/>
  <tune parameters="risk.Defend.move"/>
  <tune parameters="risk.CounterAttack.move"/>
  <matches minutes="1" seed="1000"/>
  <budget name="short" matches="100"/>
  <budget name="long" matches="1000"/>
</coulomb-experiment>
