<?xml version="1.0"?>
<!-- CMA-ES (pagmo2) over the attacking charges and ψ of the baseline, against the chaser.
     short: ~4 minutes with the jobs option set to 2 on these machines; long: a proper run.
     Each generation plays fresh seeds, and the 4 best candidates are played again on 4 times
     an evaluation's matches before one is written (the best single noisy fitness is mostly
     luck). The durations above were measured before both. -->
<coulomb-experiment format="1" name="cmaes-vs-chaser">
  <learner name="cmaes" population="8" sigma="0.5" fresh_seeds="1" reevaluate="4" seed="7"/>
  <team file="../teams/baseline.xml"/>
  <opponent file="../teams/chaser.xml"/>
  <scene file="../scenes/msl.xml"/>
  <tune parameters="charge.GotoBall.move.Ball"/>
  <tune parameters="charge.Dribble.*"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <tune parameters="risk.Attack.*"/>
  <tune parameters="psi.*"/>
  <matches per_evaluation="4" minutes="1" seed="1"/>
  <budget name="short" generations="4"/>
  <budget name="long" generations="30"/>
</coulomb-experiment>
