<?xml version="1.0"?>
<!-- Coach-supervised error correction (thesis §4.1): the coach's ground-truth targets for
     F_move teach the move charges of the ball-winning and ball-carrying decisions and the
     move risk coefficients, online, against the baseline.
     Five-minute matches (two halves of 2.5 min): a one-minute match is mostly the kick-off
     line-up and set-up time. short: about 3 minutes on one core here (20 matches, 100 minutes
     of play); long: 200 matches. -->
<coulomb-experiment format="1" name="error-correction-vs-baseline">
    <learner name="error-correction" rate="0.02" batch_seconds="1" seed="17"/>
    <team file="../../../../../configs/teams/baseline.xml"/>
    <opponent file="../../../../../configs/teams/baseline.xml"/>
    <scene file="../../../../../configs/scenes/msl.xml"/>
    <tune parameters="charge.GotoBall.move.*"/>
    <tune parameters="charge.Intercept.move.*"/>
    <tune parameters="charge.Dribble.move.*"/>
    <tune parameters="charge.GotoGoal.move.*"/>
    <tune parameters="risk.Attack.move"/>
    <tune parameters="risk.Defend.move"/>
    <tune parameters="risk.CounterAttack.move"/>
    <matches minutes="5" seed="1120"/>
    <budget name="short" matches="20"/>
    <budget name="long" matches="200"/>
</coulomb-experiment>
