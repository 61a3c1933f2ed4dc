find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer, named after the folder it mirrors.
function(coulomb_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE COULOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(agent)
if(NOT COULOMB_ROBOT_BUILD)
  add_subdirectory(env)
  add_subdirectory(learning)
  add_subdirectory(experiments)
endif()
