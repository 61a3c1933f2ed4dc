# The MuJoCo MSL environment: scene, simulated gate, referee, coach, match runner.
find_package(mujoco REQUIRED)
add_library(coulomb_env STATIC
  src/scene_config.cpp src/mjcf.cpp src/simulation.cpp src/robot_body.cpp src/sim_gate.cpp src/referee.cpp
  src/coach.cpp src/match.cpp)
target_include_directories(coulomb_env PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coulomb_env PUBLIC coulomb_agent_stack mujoco::mujoco)
