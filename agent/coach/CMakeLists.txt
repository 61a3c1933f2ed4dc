coulomb_layer(coulomb_agent_coach
  SOURCES src/line_pose.cpp src/coach_agent.cpp
  PUBLIC coulomb_agent_transfer coulomb_agent_params)
