coulomb_test(learning_tests SOURCES mdp_test.cpp mdp_solvers_test.cpp LIBS coulomb_learning_mdp)
