# coulomb-robot: the program a robot runs (robot build and full build alike). CLI11 is
# header-only: it adds nothing the robot has to install.
find_package(CLI11 REQUIRED)
add_executable(coulomb-robot src/main.cpp src/robot_program.cpp src/coach_program.cpp src/stop_signal.cpp)
target_include_directories(coulomb-robot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coulomb-robot PRIVATE coulomb_agent_stack coulomb_agent_coach coulomb_agent_bundle CLI11::CLI11 Threads::Threads)
install(TARGETS coulomb-robot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
