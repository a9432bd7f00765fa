find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per tested module; tests/validation holds the physics against closed forms.
function(clod_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE clod_io GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE CLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CLOD_BINARY="$<TARGET_FILE:clod>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

clod_test(contact_tests
  contact/normal_jkr_test.cpp
  contact/contact_batch_test.cpp
  contact/contact_law_test.cpp
  contact/material_table_test.cpp
)
clod_test(validation_tests
  validation/hertz_impact_test.cpp
  validation/restitution_test.cpp
  validation/jkr_pull_test.cpp
  validation/oblique_impact_test.cpp
  validation/incline_test.cpp
  validation/rolling_resistance_test.cpp
  validation/jkr_friction_test.cpp
  validation/rolling_stick_test.cpp
  validation/energy_conservation_test.cpp
  validation/two_particle_symmetry_test.cpp
)
clod_test(particles_tests
  particles/factory_test.cpp
  particles/placement_grid_test.cpp
  particles/size_distribution_test.cpp
)
clod_test(motion_tests
  motion/prescribed_motion_test.cpp
)
clod_test(neighbor_tests
  neighbor/cell_grid_test.cpp
  neighbor/neighbor_list_test.cpp
  neighbor/pair_history_test.cpp
  neighbor/rebuild_criterion_test.cpp
)
clod_test(solver_tests
  solver/determinism_test.cpp
  solver/pair_batch_test.cpp
  solver/simulation_test.cpp
  solver/mesh_contact_test.cpp
  solver/run_checks_test.cpp
  solver/pair_shares_test.cpp
  solver/thread_split_test.cpp
)
clod_test(io_tests
  io/scene_errors_test.cpp
  io/run_command_test.cpp
  io/creep_stop_test.cpp
  io/punch_shapes_test.cpp
  io/initial_state_test.cpp
  io/limits_command_test.cpp
  io/overwrite_test.cpp
  io/scene_defaults_test.cpp
  io/checkpoint_view_test.cpp
)
add_dependencies(io_tests clod)
clod_test(app_tests
  app/exit_status_test.cpp
  app/exit_codes_test.cpp
  app/docs_keys_test.cpp
  app/validate_kinds_test.cpp
  app/file_defaults_test.cpp
  app/process_memory_test.cpp
)
target_link_libraries(app_tests PRIVATE clod_app)
add_dependencies(app_tests clod)

# cmake --install into a temporary prefix: the installed clod runs and finds its helpers there.
add_test(NAME Install.RunsFromItsPrefixWithItsHelpers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_COMMAND})

add_subdirectory(geometry)
add_subdirectory(analysis)

if(CLOD_WITH_DOE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/doe/CMakeLists.txt AND TARGET clod_doe)
  add_subdirectory(doe)
endif()
if(TARGET clod_calibrate)
  add_subdirectory(calibrate)
endif()

if(TARGET clod_mbd)
  clod_test(mbd_tests
    mbd/coupling_test.cpp
    mbd/seeder_test.cpp
    mbd/holeform_command_test.cpp
    mbd/mechanism_scene_test.cpp
    mbd/holeform_devices_test.cpp
    mbd/holeform_comparison_test.cpp
    mbd/holeform_sensitivity_test.cpp
    mbd/mechanism_restart_test.cpp
  )
  target_link_libraries(mbd_tests PRIVATE clod_mbd clod_holeform)
  add_dependencies(mbd_tests clod)
endif()

# The fuzz targets' corpora replayed through their readers (fuzz/, docs in fuzz/README.md).
clod_test(fuzz_tests
  fuzz/corpus_replay_test.cpp
)
target_link_libraries(fuzz_tests PRIVATE clod_fuzz_harness)
