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

# LibTorch: autograd through eq. 2.2 and the critic network, in a module opened on first use
# (src/torch_module.h), so that only a process that learns with them pays LibTorch's start-up.
find_package(Torch REQUIRED)
# The module's build id: the boundary's header, so a module built against another layout of it
# is refused (CMake re-reads the header when it changes).
file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/src/torch_module.h torch_module_abi)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/torch_module.h)
add_library(coulomb_torch_module MODULE src/torch/field_loss_torch.cpp src/torch/critic_torch.cpp src/torch/module_entry.cpp)
target_include_directories(coulomb_torch_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coulomb_torch_module PRIVATE ${TORCH_LIBRARIES})
target_compile_definitions(coulomb_torch_module PRIVATE COULOMB_TORCH_MODULE_ABI="${torch_module_abi}")
set_target_properties(coulomb_torch_module PROPERTIES OUTPUT_NAME coulomb_torch CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/coulomb
                      INSTALL_RPATH_USE_LINK_PATH TRUE)  # a LibTorch outside the system's paths is still found
install(TARGETS coulomb_torch_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/coulomb)
# The front end every learner links: builds the module's inputs and opens it.
add_library(coulomb_learning_torch STATIC src/field_autograd.cpp src/critic.cpp src/torch_module_loader.cpp)
target_include_directories(coulomb_learning_torch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_learning_torch PUBLIC coulomb_agent_params PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(coulomb_learning_torch PRIVATE
  COULOMB_TORCH_MODULE_BUILT="$<TARGET_FILE:coulomb_torch_module>"
  COULOMB_TORCH_MODULE_INSTALLED="${CMAKE_INSTALL_LIBDIR}/coulomb/$<TARGET_FILE_NAME:coulomb_torch_module>"
  PUBLIC COULOMB_TORCH_MODULE_ABI="${torch_module_abi}")
add_dependencies(coulomb_learning_torch coulomb_torch_module)  # whoever links the front end gets the module built

# The online learners of chapter 4, which learn inside simulated matches.
add_library(coulomb_learning_online STATIC src/online_learner.cpp src/primary_reinforcement.cpp src/coach_teacher.cpp
  src/error_correction_learner.cpp src/actor_critic_learner.cpp src/soccer_mdp.cpp src/soccer_mdp_learner.cpp src/branched_starts.cpp
  src/tabular_learning.cpp src/tabular_online_learner.cpp src/psi_mdp_learner.cpp)
target_link_libraries(coulomb_learning_online PUBLIC coulomb_learning_experiment coulomb_learning_mdp coulomb_learning_torch
  coulomb_env coulomb_agent_decision)
