cmake_minimum_required(VERSION 3.22)
project(coulomb VERSION 0.1.0 LANGUAGES CXX)

# The robot build is the agent stack alone: no MuJoCo, no LibTorch, no CLI libraries.
option(COULOMB_ROBOT_BUILD "Build only agent/ (the deployable robot stack) and its tests" OFF)
option(COULOMB_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(COULOMB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COULOMB_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(COULOMB_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(COULOMB_MPI "Spread matches over Open MPI ranks under mpirun (never in the robot build)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(COULOMB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(COULOMB_SANITIZE)
  # Under ASan Eigen stops trusting malloc's alignment and frees with its own header; pagmo's
  # library (built without ASan) allocates CMA-ES's Eigen vectors the plain way. Keep them agreed.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)

# One CMake target per layer: coulomb_agent_<layer>, each with its public headers under
# <folder>/include/coulomb/<layer>/.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# One agent layer: a static library with its headers, installed and exported as
# coulomb::<layer> (coulomb_agent_stack -> coulomb::agent_stack) for find_package(coulomb).
function(coulomb_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
  string(REGEX REPLACE "^coulomb_" "" exported ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${exported})
  add_library(coulomb::${exported} ALIAS ${name})
  install(TARGETS ${name} EXPORT coulombTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(agent)
if(NOT COULOMB_ROBOT_BUILD)
  add_subdirectory(env)
  add_subdirectory(learning)
  add_subdirectory(experiments)
endif()

# The agent libraries as a CMake package: find_package(coulomb) in another project.
install(EXPORT coulombTargets NAMESPACE coulomb:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coulomb)
configure_package_config_file(cmake/coulombConfig.cmake.in ${CMAKE_BINARY_DIR}/coulombConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coulomb)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/coulombConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/coulombConfig.cmake ${CMAKE_BINARY_DIR}/coulombConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coulomb)

if(COULOMB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(agent_cycle_bench experiments/bench/agent_cycle_bench.cpp)
  target_link_libraries(agent_cycle_bench PRIVATE coulomb_agent_stack benchmark::benchmark)
  target_compile_definitions(agent_cycle_bench PRIVATE COULOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(agent_cycle_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_executable(robot_loopback_bench experiments/bench/robot_loopback_bench.cpp)
  target_link_libraries(robot_loopback_bench PRIVATE coulomb_agent_stack benchmark::benchmark)
  target_compile_definitions(robot_loopback_bench PRIVATE COULOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(robot_loopback_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_executable(intranet_seal_bench experiments/bench/intranet_seal_bench.cpp)
  target_link_libraries(intranet_seal_bench PRIVATE coulomb_agent_stack benchmark::benchmark)
  set_target_properties(intranet_seal_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_executable(world_model_bench experiments/bench/world_model_bench.cpp)
  target_link_libraries(world_model_bench PRIVATE coulomb_agent_stack benchmark::benchmark)
  set_target_properties(world_model_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()

if(COULOMB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COULOMB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
