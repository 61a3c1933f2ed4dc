<?xml version="1.0"?>
<!-- CMA-ES (pagmo2) from the baseline θ against the baseline itself: can black-box search
     find charges, risks and ψ that beat the hand-tuned team?
     The fitness comes from training starts: each generation plays one fresh 5-minute match of
     the baseline against itself with each side at home, draws 12 in-play cycles from each, and
     scores a candidate by putting it on the baseline's side of every branch for 15 s, with the
     primary reinforcement (goals, possession, ball progress) as the reward. The 4 best
     candidates are played again on 4 times as many starts before one is written (the best
     single noisy fitness is mostly luck). Positional play (Support, MarkOpponent, Cover, the
     keeper, the defending risks) is searched beside the attack. -->
<coulomb-experiment format="1" name="cmaes-vs-baseline">
    <learner name="cmaes" population="8" sigma="0.5" fresh_seeds="1" reevaluate="4" seed="18"/>
    <team file="../../../../../configs/teams/baseline.xml"/>
    <opponent file="../../../../../configs/teams/baseline.xml"/>
    <scene file="../../../../../configs/scenes/msl.xml"/>
    <tune parameters="charge.GotoBall.move.Ball"/>
    <tune parameters="charge.Dribble.move.OppGoal"/>
    <tune parameters="charge.Dribble.move.Opponent"/>
    <tune parameters="charge.Dribble.kick.OppGoal"/>
    <tune parameters="charge.GotoGoal.move.OppGoal"/>
    <tune parameters="charge.Shoot.kick.OppGoal"/>
    <tune parameters="charge.Pass.kick.VirtualPoint"/>
    <tune parameters="charge.Support.move.VirtualPoint"/>
    <tune parameters="charge.Support.move.Opponent"/>
    <tune parameters="charge.MarkOpponent.move.VirtualPoint"/>
    <tune parameters="charge.Cover.move.VirtualPoint"/>
    <tune parameters="charge.KeepGoal.move.VirtualPoint"/>
    <tune parameters="risk.Attack.*"/>
    <tune parameters="risk.Defend.*"/>
    <tune parameters="risk.CounterAttack.*"/>
    <tune parameters="psi.*"/>
    <matches per_evaluation="2" minutes="5" seed="50"/>
    <starts count="12" horizon="15" reward="primary"/>
    <budget name="short" generations="1"/>
    <budget name="reference" generations="6"/>
    <budget name="long" generations="30"/>
</coulomb-experiment>
