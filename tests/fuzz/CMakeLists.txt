# libFuzzer targets, one per parser (DESIGN §7). Configure with clang:
#   CXX=clang++ cmake -B build-fuzz -DCOULOMB_FUZZ=ON -DCOULOMB_ROBOT_BUILD=ON -DCOULOMB_BUILD_TESTS=OFF
# and run e.g. build-fuzz/fuzz/tree_fuzz -max_total_time=60 configs/trees (`./dev fuzz` does all).
foreach(target team_file tree snapshot condition datagram device_datagram trace_datagram robot_config checkpoint refbox_stream
               intranet_seal)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE coulomb_agent_stack)
  target_include_directories(${target}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${target}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()

# Parsers of the platform's own files whose code needs neither MuJoCo nor LibTorch: their
# sources are compiled in here, so the fuzz build stays the robot build.
set(fuzz_scene_sources ${PROJECT_SOURCE_DIR}/env/src/scene_config.cpp)
set(fuzz_experiment_sources ${PROJECT_SOURCE_DIR}/learning/src/experiment.cpp)
set(fuzz_mdp_sources ${PROJECT_SOURCE_DIR}/learning/src/mdp.cpp)
set(fuzz_learner_state_sources ${PROJECT_SOURCE_DIR}/learning/src/learner_state.cpp)
set(fuzz_cmaes_checkpoint_sources ${PROJECT_SOURCE_DIR}/experiments/src/run_records.cpp)
# The replay log's reader and the frame it reads use MuJoCo's headers only, never its library.
set(fuzz_replay_log_sources ${PROJECT_SOURCE_DIR}/env/src/replay_log.cpp ${PROJECT_SOURCE_DIR}/env/src/play_frame.cpp)
foreach(target scene experiment mdp learner_state cmaes_checkpoint replay_log)
  add_executable(${target}_fuzz ${target}_fuzz.cpp ${fuzz_${target}_sources})
  target_link_libraries(${target}_fuzz PRIVATE coulomb_agent_stack)
  target_include_directories(${target}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/env/include
                                                    ${PROJECT_SOURCE_DIR}/learning/include ${PROJECT_SOURCE_DIR}/experiments/src)
  target_compile_definitions(${target}_fuzz PRIVATE COULOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${target}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
