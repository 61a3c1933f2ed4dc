# Learning over θ (thesis ch. 4). Each learner its own target; finite MDPs need only the core.
add_library(coulomb_learning_mdp STATIC src/mdp.cpp src/mdp_solvers.cpp)
target_include_directories(coulomb_learning_mdp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_learning_mdp PUBLIC coulomb_agent_core)

add_library(coulomb_learning_evaluation STATIC src/evaluation_stats.cpp)
target_include_directories(coulomb_learning_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# What every learner shares: the experiment file, the scaled search space, checkpoint text.
add_library(coulomb_learning_experiment STATIC src/experiment.cpp src/theta_search_space.cpp src/learner_state.cpp)
target_include_directories(coulomb_learning_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_learning_experiment PUBLIC coulomb_agent_params coulomb_agent_core)

find_package(Pagmo REQUIRED)
add_library(coulomb_learning_cmaes STATIC src/cmaes_learner.cpp)
target_link_libraries(coulomb_learning_cmaes PUBLIC coulomb_learning_experiment PRIVATE Pagmo::pagmo)

# LibTorch: autograd through eq. 2.2 and the critic network. Its headers stay in these .cpp.
find_package(Torch REQUIRED)
add_library(coulomb_learning_torch STATIC src/field_autograd.cpp src/critic.cpp)
target_include_directories(coulomb_learning_torch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_learning_torch PUBLIC coulomb_agent_params PRIVATE ${TORCH_LIBRARIES})

# The online learners of chapter 4, which learn inside simulated matches.
add_library(coulomb_learning_online STATIC src/online_learner.cpp src/primary_reinforcement.cpp src/coach_teacher.cpp
  src/error_correction_learner.cpp src/actor_critic_learner.cpp src/soccer_mdp.cpp src/soccer_mdp_learner.cpp src/branched_starts.cpp
  src/tabular_learning.cpp src/tabular_online_learner.cpp src/psi_mdp_learner.cpp)
target_link_libraries(coulomb_learning_online PUBLIC coulomb_learning_experiment coulomb_learning_mdp coulomb_learning_torch
  coulomb_env coulomb_agent_decision)
