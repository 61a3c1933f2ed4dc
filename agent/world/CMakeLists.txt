coulomb_layer(coulomb_agent_world
  SOURCES src/arpl.cpp src/fields.cpp src/field_side.cpp src/own_goal_guard.cpp src/ball_owner.cpp src/world_model_layer.cpp
  PUBLIC coulomb_agent_protocol)
