find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(LibXml2 REQUIRED)  # XML Schema validation for coulomb check
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE REQUIRED IMPORTED_TARGET sqlite3)  # the run registry
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)  # the report's base64 and CSP hashes

add_library(coulomb_experiments STATIC src/explain.cpp src/match_command.cpp src/bench_match.cpp src/replay_html.cpp
  src/render_command.cpp src/mdp_command.cpp src/evaluate_command.cpp src/train_command.cpp src/start_fitness.cpp
  src/stats_command.cpp src/run_program.cpp src/run_lock.cpp src/data_path.cpp src/run_records.cpp src/check_command.cpp
  src/export_command.cpp src/run_registry.cpp src/report_command.cpp src/mpi_matches.cpp src/sweep_command.cpp
  src/served_robots.cpp src/served_stations.cpp src/refbox_server.cpp src/serve_command.cpp src/decision_audit.cpp src/audit_command.cpp src/worker_processes.cpp
  src/thesis_command.cpp src/thesis_localization.cpp src/fault_schedule.cpp)
target_include_directories(coulomb_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The last place default_data_file looks: the checkout this binary was built from.
set_source_files_properties(src/data_path.cpp PROPERTIES COMPILE_DEFINITIONS COULOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(coulomb_experiments PUBLIC coulomb_agent_stack coulomb_agent_coach coulomb_agent_bundle coulomb_env coulomb_env_render coulomb_learning_mdp
  coulomb_learning_evaluation coulomb_learning_cmaes coulomb_learning_online nlohmann_json::nlohmann_json
  PRIVATE LibXml2::LibXml2 PkgConfig::SQLITE PkgConfig::SODIUM)

# Open MPI spreads evaluate's, CMA-ES's and sweep's matches over ranks (mpi_matches.h).
if(COULOMB_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: the C++ bindings are deprecated
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(coulomb_experiments PRIVATE MPI::MPI_CXX)
  target_compile_definitions(coulomb_experiments PRIVATE COULOMB_HAS_MPI)
endif()

add_executable(coulomb src/main.cpp)
target_link_libraries(coulomb PRIVATE coulomb_experiments CLI11::CLI11)
target_compile_definitions(coulomb PRIVATE COULOMB_VERSION="${PROJECT_VERSION}")
# `cmake --install build --prefix P`: P/bin/coulomb finds its defaults in P/share/coulomb.
install(TARGETS coulomb RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs DESTINATION share/coulomb)
