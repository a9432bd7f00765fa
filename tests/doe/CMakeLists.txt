# Tests of the design-of-experiments library (src/doe), including the
# reproduction of the reference study's Tables 5 and 8 and Eq. 9.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# test_cli.cpp drives `clod doe` through CLI11, so the command's source is
# compiled in as well.
add_executable(doe_tests
  test_analysis_io.cpp
  test_cli.cpp
  test_anova.cpp
  test_designs.cpp
  test_distributions.cpp
  test_optimize.cpp
  test_study_screening.cpp
  test_study_response_surface.cpp
  ${PROJECT_SOURCE_DIR}/src/app/cmd_doe.cpp
  ${PROJECT_SOURCE_DIR}/src/app/exit_status.cpp
  ${PROJECT_SOURCE_DIR}/src/io/scene_error.cpp
)
target_link_libraries(doe_tests PRIVATE clod_doe CLI11::CLI11 GTest::gtest_main)
target_compile_definitions(doe_tests PRIVATE
  CLOD_DOE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(doe_tests)
