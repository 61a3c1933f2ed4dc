coulomb_layer(coulomb_agent_coach
  SOURCES src/line_pose.cpp src/coach_agent.cpp src/coach_config.cpp src/base_station.cpp src/station_clock.cpp
  PUBLIC coulomb_agent_gate coulomb_agent_transfer coulomb_agent_params)
