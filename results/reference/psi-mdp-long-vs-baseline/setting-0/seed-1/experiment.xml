<?xml version="1.0"?>
<!-- ψ learned by an MDP (issue 12): in the 54 ψ states where a field player with the ball
     chooses between F_kick and F_move (psi_choice.h), value iteration on the counted model
     picks Move or Kick; the policy is written into θ's psi_choice entries of params.xml, and
     every state it does not decide keeps ψ's own tests. method="q-learning" learns online.
     A step lasts at most one second, ending at the next choice point or a stoppage (a goal's
     reward stays with the step that scored it). Five-minute matches;
     short: 20 matches (100 minutes of play); long: 200. -->
<coulomb-experiment format="1" name="psi-mdp-vs-baseline">
    <learner name="psi-mdp" method="value-iteration" period="1.0" gamma="0.9" epsilon="0.15" seed="20"/>
    <team file="../../../../../configs/teams/baseline.xml"/>
    <opponent file="../../../../../configs/teams/baseline.xml"/>
    <scene file="../../../../../configs/scenes/msl.xml"/>
    <tune parameters="psi_choice.*"/>
    <matches minutes="5" seed="3200"/>
    <budget name="short" matches="20"/>
    <budget name="long" matches="200"/>
</coulomb-experiment>
