# Learning over θ (thesis ch. 4). Each learner its own target; finite MDPs need only the core.
add_library(coulomb_learning_mdp STATIC src/mdp.cpp src/mdp_solvers.cpp)
target_include_directories(coulomb_learning_mdp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_learning_mdp PUBLIC coulomb_agent_core)

add_library(coulomb_learning_evaluation STATIC src/evaluation_stats.cpp)
target_include_directories(coulomb_learning_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

find_package(Pagmo REQUIRED)
add_library(coulomb_learning_cmaes STATIC src/experiment.cpp src/cmaes_learner.cpp)
target_include_directories(coulomb_learning_cmaes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_learning_cmaes PUBLIC coulomb_agent_params PRIVATE Pagmo::pagmo)
