coulomb_test(agent_core_tests SOURCES core/xml_file_test.cpp core/atomic_write_test.cpp core/number_text_test.cpp core/trig_test.cpp LIBS coulomb_agent_core)
coulomb_test(agent_params_tests SOURCES params/theta_test.cpp params/team_file_test.cpp LIBS coulomb_agent_params)
coulomb_test(agent_gate_tests SOURCES gate/gate_test.cpp gate/device_wire_test.cpp gate/udp_channels_test.cpp
  gate/refbox_wire_test.cpp gate/refbox_client_test.cpp gate/intranet_seal_test.cpp gate/udp_intranet_test.cpp gate/fixed_point_motors_test.cpp LIBS coulomb_agent_gate)
coulomb_test(agent_transfer_tests
  SOURCES transfer/omni_wheel_test.cpp transfer/intranet_test.cpp transfer/referee_state_test.cpp
          transfer/transfer_layer_test.cpp
  LIBS coulomb_agent_transfer)
coulomb_test(agent_predict_tests SOURCES predict/predict_layer_test.cpp LIBS coulomb_agent_predict)
coulomb_test(agent_world_tests SOURCES world/arpl_test.cpp world/fields_test.cpp world/ball_owner_test.cpp
  world/world_model_layer_test.cpp world/self_localizer_test.cpp world/absolute_world_test.cpp
  LIBS coulomb_agent_world coulomb_agent_params)
coulomb_test(agent_decision_tests
  SOURCES decision/condition_test.cpp decision/tree_test.cpp decision/tree_reloader_test.cpp decision/psi_test.cpp
          decision/low_level_test.cpp decision/lob_test.cpp
  LIBS coulomb_agent_decision)
coulomb_test(agent_coach_tests SOURCES coach/line_pose_test.cpp coach/coach_agent_test.cpp coach/coach_config_test.cpp
  coach/base_station_test.cpp coach/station_clock_test.cpp LIBS coulomb_agent_coach coulomb_agent_params)
coulomb_test(agent_supervisor_tests SOURCES supervisor/supervisor_test.cpp supervisor/checkpoint_test.cpp
  LIBS coulomb_agent_supervisor)
coulomb_test(agent_stack_tests SOURCES stack/agent_stack_test.cpp stack/snapshot_test.cpp stack/robot_driver_test.cpp stack/drive_spec_test.cpp
                                    stack/robot_config_test.cpp stack/trace_wire_test.cpp
  LIBS coulomb_agent_stack)
coulomb_test(agent_stack_allocation_tests SOURCES stack/allocation_test.cpp LIBS coulomb_agent_stack)

# The robot build must not pull in the simulator or the learning libraries.
add_test(NAME robot_build_links_no_mujoco_or_libtorch
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/links_only_robot_libraries.sh
    $<TARGET_FILE:agent_stack_tests> $<TARGET_FILE:agent_stack_allocation_tests> $<TARGET_FILE:coulomb-robot>)
coulomb_test(agent_bundle_tests SOURCES bundle/manifest_test.cpp LIBS coulomb_agent_bundle)

# The robot program as a process: its bundle, its motors on loopback, SIGTERM and a restart.
coulomb_test(agent_robot_tests SOURCES robot/robot_program_test.cpp LIBS coulomb_agent_bundle coulomb_agent_gate coulomb_agent_transfer
  coulomb_agent_supervisor)
target_compile_definitions(agent_robot_tests PRIVATE COULOMB_ROBOT_PROGRAM="$<TARGET_FILE:coulomb-robot>")
add_dependencies(agent_robot_tests coulomb-robot)
# A sanitized build installs instrumented libraries: the consumer links the sanitizers too.
set(consumer_flags)
if(COULOMB_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME agent_libraries_install_as_a_cmake_package
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed_package.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/package
    ${PROJECT_SOURCE_DIR}/configs/teams/baseline.xml ${consumer_flags})
# cmake --install writes the build tree's install_manifest.txt: one install at a time.
set_tests_properties(agent_libraries_install_as_a_cmake_package PROPERTIES RESOURCE_LOCK cmake_install)
