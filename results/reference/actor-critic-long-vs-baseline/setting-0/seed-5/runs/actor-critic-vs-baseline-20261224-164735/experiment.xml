<?xml version="1.0"?>
<!-- Critic-based delayed reinforcement (thesis §4.2, fig. 4.2): a LibTorch critic turns goals,
     possession and ball progress into a TD error that drives an exploring actor over the
     attacking charges and ψ, against the baseline.
     Five-minute matches (two halves of 2.5 min): a one-minute match is mostly the kick-off
     line-up and set-up time. short: about 3 minutes on one core here (20 matches, 100 minutes
     of play); long: 200 matches. -->
<coulomb-experiment format="1" name="actor-critic-vs-baseline">
    <learner name="actor-critic" period="1" gamma="0.95" lambda="0.8" critic_rate="0.05" actor_rate="0.02" sigma="0.3" hidden="16" seed="18"/>
    <team file="../../../../../configs/teams/baseline.xml"/>
    <opponent file="../../../../../configs/teams/baseline.xml"/>
    <scene file="../../../../../configs/scenes/msl.xml"/>
    <tune parameters="charge.GotoBall.move.Ball"/>
    <tune parameters="charge.Dribble.*"/>
    <tune parameters="charge.Shoot.kick.OppGoal"/>
    <tune parameters="risk.Attack.*"/>
    <tune parameters="psi.*"/>
    <matches minutes="5" seed="3000"/>
    <budget name="short" matches="20"/>
    <budget name="long" matches="200"/>
</coulomb-experiment>
