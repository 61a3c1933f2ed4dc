# The MuJoCo MSL environment: scene, simulated gate, referee, match runner (the coaches are
# the agent's own, coulomb/coach).
find_package(mujoco REQUIRED)
add_library(coulomb_env STATIC
  src/scene_config.cpp src/mjcf.cpp src/simulation.cpp src/robot_body.cpp src/sim_gate.cpp src/referee.cpp
  src/play_frame.cpp src/replay_log.cpp src/match_stats.cpp src/match.cpp src/parallel_matches.cpp src/fault_ledger.cpp
  src/localization_drill.cpp)
target_include_directories(coulomb_env PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(nlohmann_json 3 REQUIRED)
# Boost.Random's ziggurat normal draws the camera noise (header-only).
find_package(Boost 1.74 REQUIRED)
target_link_libraries(coulomb_env PUBLIC coulomb_agent_stack coulomb_agent_coach mujoco::mujoco nlohmann_json::nlohmann_json PRIVATE Boost::headers)

# Offscreen rendering: OSMesa + MuJoCo's renderer, kept out of the match library.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(coulomb_env_render STATIC src/renderer.cpp)
target_link_libraries(coulomb_env_render PUBLIC coulomb_env PRIVATE ${OSMESA_LIBRARY})
