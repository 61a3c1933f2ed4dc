coulomb_test(learning_tests SOURCES mdp_test.cpp mdp_solvers_test.cpp evaluation_stats_test.cpp cmaes_learner_test.cpp
  experiment_test.cpp learner_state_test.cpp
  LIBS coulomb_learning_mdp coulomb_learning_evaluation coulomb_learning_cmaes)
# LibTorch-backed pieces and the learners that play matches.
coulomb_test(learning_online_tests SOURCES field_autograd_test.cpp critic_test.cpp soccer_mdp_test.cpp online_learners_test.cpp
  branched_starts_test.cpp tabular_learning_test.cpp torch_module_test.cpp
  LIBS coulomb_learning_online coulomb_agent_world)
target_include_directories(learning_online_tests PRIVATE ${PROJECT_SOURCE_DIR}/learning/src)  # torch_module.h
