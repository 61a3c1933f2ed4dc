coulomb_test(env_tests
  SOURCES scene_config_test.cpp simulation_test.cpp robot_body_test.cpp referee_test.cpp match_test.cpp
          play_frame_test.cpp replay_log_test.cpp match_stats_test.cpp sim_gate_test.cpp fault_ledger_test.cpp
          localization_drill_test.cpp
  LIBS coulomb_env)
