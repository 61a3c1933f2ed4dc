<?xml version="1.0"?>
<!-- CMA-ES (pagmo2) from the baseline θ against the baseline itself: can black-box search
     find charges and ψ that beat the hand-tuned team? short: ~5 min with the jobs option set to 2;
     reference: the run behind results/reference/cmaes-vs-baseline; long: a proper run. -->
<coulomb-experiment format="1" name="cmaes-vs-baseline">
  <learner name="cmaes" population="8" sigma="0.5" seed="11"/>
  <team file="../teams/baseline.xml"/>
  <opponent file="../teams/baseline.xml"/>
  <scene file="../scenes/msl.xml"/>
  <tune parameters="charge.GotoBall.move.Ball"/>
  <tune parameters="charge.Dribble.*"/>
  <tune parameters="charge.GotoGoal.move.OppGoal"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <tune parameters="risk.Attack.*"/>
  <tune parameters="risk.CounterAttack.*"/>
  <tune parameters="psi.*"/>
  <matches per_evaluation="6" minutes="1" seed="1"/>
  <budget name="short" generations="2"/>
  <budget name="reference" generations="10"/>
  <budget name="long" generations="40"/>
</coulomb-experiment>
