coulomb_layer(coulomb_agent_stack
  SOURCES src/agent_stack.cpp src/snapshot.cpp src/robot_driver.cpp src/robot_config.cpp src/drive_spec_file.cpp src/trace_wire.cpp
  PUBLIC coulomb_agent_gate coulomb_agent_transfer coulomb_agent_predict coulomb_agent_world
         coulomb_agent_decision coulomb_agent_supervisor coulomb_agent_params
  PRIVATE Threads::Threads)
