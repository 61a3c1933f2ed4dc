<?xml version="1.0"?>
<!-- Coach-supervised error correction (thesis §4.1): the coach's ground-truth targets for
     F_move teach the move charges and risk coefficients, online, against the baseline.
     short: about 2 minutes on these machines; long: a proper run. -->
<coulomb-experiment format="1" name="error-correction-vs-baseline">
  <learner name="error-correction" rate="0.02" batch_seconds="1" seed="11"/>
  <team file="../teams/baseline.xml"/>
  <opponent file="../teams/baseline.xml"/>
  <scene file="../scenes/msl.xml"/>
  <tune parameters="charge.*"/>
  <tune parameters="risk.Attack.move"/>
  <tune parameters="risk.Defend.move"/>
  <tune parameters="risk.CounterAttack.move"/>
  <matches minutes="1" seed="1000"/>
  <budget name="short" matches="24"/>
  <budget name="long" matches="200"/>
</coulomb-experiment>
