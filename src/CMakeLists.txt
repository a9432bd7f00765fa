# Geometry: triangle meshes, STL, generated shapes (knows nothing of particles).
add_subdirectory(geometry)

# Engine: plain physics on plain data. No YAML, no files.
add_library(clod_engine STATIC
  particles/particles.cpp
  particles/size_distribution.cpp
  particles/placement_grid.cpp
  particles/box_fill.cpp
  particles/factory.cpp
  contact/material_table.cpp
  neighbor/cell_grid.cpp
  neighbor/neighbor_list.cpp
  neighbor/pair_history.cpp
  solver/simulation.cpp
  solver/thread_split.cpp
  solver/initial_state.cpp
  solver/simulation_checks.cpp
  solver/mesh_contacts.cpp
  solver/time_step.cpp
  motion/prescribed_motion.cpp
)
target_include_directories(clod_engine PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(clod_engine PUBLIC OpenMP::OpenMP_CXX clod_geometry)

# Scene files, writers and run bookkeeping.
add_library(clod_io STATIC
  io/scene_error.cpp
  io/yaml_reader.cpp
  io/key_table.cpp
  io/scene_key_tables.cpp
  io/scene_loader.cpp
  io/scene_builder.cpp
  io/scene_limits.cpp
  io/particle_csv.cpp
  io/atomic_file.cpp
  io/vtk_writer.cpp
  io/output_folder.cpp
  io/run_writer.cpp
  io/checkpoint.cpp
  io/mesh_builder.cpp
  io/mechanism_loader.cpp
  io/tool_scripts.cpp
)
target_compile_definitions(clod_io PRIVATE CLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                           CLOD_BIN_TO_TOOLS="${CLOD_BIN_TO_TOOLS}")
target_link_libraries(clod_io PUBLIC clod_engine clod_geometry yaml-cpp nlohmann_json::nlohmann_json)

if(CLOD_WITH_DOE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/doe/CMakeLists.txt)
  add_subdirectory(doe)
endif()

add_subdirectory(analysis)
add_subdirectory(mbd)

# Hole-forming experiments: the seeder layout and MJCF, the pass scene, the pass metrics.
add_library(clod_holeform STATIC
  holeform/seeder.cpp
  holeform/experiment.cpp
  holeform/experiment_keys.cpp
  holeform/devices.cpp
  holeform/bed_scene.cpp
  holeform/pass_scene.cpp
  holeform/pass_metrics.cpp
  holeform/comparison.cpp
  holeform/sensitivity.cpp
  holeform/duckbill.cpp
)
target_link_libraries(clod_holeform PUBLIC clod_io clod_analysis nlohmann_json::nlohmann_json)

add_library(clod_app STATIC
  app/command_line.cpp
  app/exit_status.cpp
  app/clog_monitor.cpp
  app/creep_monitor.cpp
  app/cmd_repose.cpp
  app/cmd_density.cpp
  app/cmd_run.cpp
  app/cmd_shape.cpp
  app/progress.cpp
  app/mechanism_run.cpp
  app/cmd_holeform.cpp
  app/cmd_report.cpp
  app/validate_kinds.cpp
  app/process_memory.cpp
)
target_compile_definitions(clod_app PRIVATE CLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(clod_app PUBLIC clod_io clod_geometry clod_analysis clod_mbd clod_holeform CLI11::CLI11)
if(TARGET clod_doe AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/cmd_doe.cpp)
  target_sources(clod_app PRIVATE app/cmd_doe.cpp)
  target_link_libraries(clod_app PUBLIC clod_doe)
  target_compile_definitions(clod_app PUBLIC CLOD_HAVE_DOE=1)
endif()
# `clod calibrate` needs the statistics of clod_doe.
if(TARGET clod_doe)
  add_subdirectory(calibrate)
  target_sources(clod_app PRIVATE app/cmd_calibrate.cpp)
  target_link_libraries(clod_app PUBLIC clod_calibrate)
  target_compile_definitions(clod_app PUBLIC CLOD_HAVE_CALIBRATE=1)
endif()

add_executable(clod app/main.cpp)
target_link_libraries(clod PRIVATE clod_app)
set_target_properties(clod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The libraries that include version.hpp wait for it to be regenerated.
add_dependencies(clod_io clod_version)
add_dependencies(clod_app clod_version)
