# Tests of src/geometry: meshes and their checks, STL files, closest point, generated shapes.
# shape_command_test.cpp drives `clod shape` through CLI11, so the command's source is compiled
# in as well (as tests/doe does for `clod doe`).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(geometry_tests
  quat_test.cpp
  triangle_mesh_test.cpp
  mesh_check_test.cpp
  closest_point_test.cpp
  stl_test.cpp
  shapes_test.cpp
  immersion_test.cpp
  punch_spec_test.cpp
  plane_cut_test.cpp
  mesh_split_test.cpp
  mass_properties_test.cpp
)
target_link_libraries(geometry_tests PRIVATE clod_geometry GTest::gtest_main)
if(TARGET CLI11::CLI11)
  target_sources(geometry_tests PRIVATE shape_command_test.cpp
                                        ${PROJECT_SOURCE_DIR}/src/app/cmd_shape.cpp
                                        ${PROJECT_SOURCE_DIR}/src/app/exit_status.cpp
                                        ${PROJECT_SOURCE_DIR}/src/io/scene_error.cpp)
  target_link_libraries(geometry_tests PRIVATE CLI11::CLI11)
endif()
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60)
