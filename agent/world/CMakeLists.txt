coulomb_layer(coulomb_agent_world
  SOURCES src/arpl.cpp src/fields.cpp src/field_side.cpp src/own_goal_guard.cpp src/ball_owner.cpp src/world_model_layer.cpp
          src/field_map.cpp src/self_localizer.cpp src/landmark_sightings.cpp src/two_flag_localizer.cpp
          src/trilateration_localizer.cpp src/particle_filter_localizer.cpp src/absolute_world.cpp
  PUBLIC coulomb_agent_protocol)
