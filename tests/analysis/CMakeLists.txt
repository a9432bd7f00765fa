# Tests of src/analysis: the angle of repose on synthetic piles of known angle (cones,
# pyramids, irregular, off-axis and asymmetric piles, flat layers), and `clod repose` on a
# particles.csv. repose_command_test.cpp drives the command through CLI11, so its source is
# compiled in (as tests/doe does for `clod doe`); it needs clod_io for the CSV reader.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(analysis_tests
  synthetic_piles.cpp
  repose_angle_test.cpp
  hole_metrics_test.cpp
  bulk_density_test.cpp
  creep_test.cpp
)
target_link_libraries(analysis_tests PRIVATE clod_analysis GTest::gtest_main)
target_include_directories(analysis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET clod_io AND TARGET CLI11::CLI11)
  target_sources(analysis_tests PRIVATE repose_command_test.cpp
                                        ${PROJECT_SOURCE_DIR}/src/app/cmd_repose.cpp
                                        ${PROJECT_SOURCE_DIR}/src/app/exit_status.cpp)
  target_link_libraries(analysis_tests PRIVATE clod_io CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_definitions(analysis_tests PRIVATE CLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60)
