# Tests of src/calibrate and `clod calibrate`: the calibration file and its errors, the loop on a
# known response (the study's Eq. 9) through a fake runner (significant factors, model, target,
# resumption, retries, failed points), clog detection (window logic, scene keys, a funnel that
# clogs and one that empties), and the command end to end on a tiny real scene, also under
# mpirun. About a minute on 2 cores, most of it the real runs.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(calibrate_tests
  clog_test.cpp
  command_test.cpp
  config_test.cpp
  pipeline_test.cpp
)
target_link_libraries(calibrate_tests PRIVATE clod_calibrate GTest::gtest_main)
target_include_directories(calibrate_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(calibrate_tests PRIVATE CLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   CLOD_BINARY="$<TARGET_FILE:clod>")
add_dependencies(calibrate_tests clod)
gtest_discover_tests(calibrate_tests DISCOVERY_TIMEOUT 60)
