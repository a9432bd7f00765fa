# Tests of the design-of-experiments library (src/doe), including the
# reproduction of the reference study's Tables 5 and 8 and Eq. 9.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(doe_tests
  test_analysis_io.cpp
  test_anova.cpp
  test_designs.cpp
  test_distributions.cpp
  test_optimize.cpp
  test_study_screening.cpp
  test_study_response_surface.cpp
)
target_link_libraries(doe_tests PRIVATE clod_doe GTest::gtest_main)
target_compile_definitions(doe_tests PRIVATE
  CLOD_DOE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(doe_tests)
