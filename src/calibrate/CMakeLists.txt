# Calibration workflow of `clod calibrate` (docs/calibration.md): the calibration file, the
# designs and their runs (subprocesses of `clod run`, several at a time, resumable, spread over
# MPI ranks), the statistics through clod_doe, the report. MPI is linked here only, and only
# mpi_context.cpp includes mpi.h; without OpenMPI the workflow runs as one rank.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)  # FindMPI's C component needs the C compiler to find the MPI C library
  find_package(MPI COMPONENTS C)
endif()

add_library(clod_calibrate STATIC
  batch.cpp
  config.cpp
  config_keys.cpp
  figures.cpp
  html.cpp
  mpi_context.cpp
  pipeline.cpp
  plan.cpp
  report.cpp
  scene_keys.cpp
  stage_analysis.cpp
  subprocess_runner.cpp
)
target_link_libraries(clod_calibrate PUBLIC clod_io clod_analysis clod_doe)
# The source tree's tools/ is the last place figures.cpp looks for plot_calibration.py.
target_compile_definitions(clod_calibrate PRIVATE CLOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(MPI_C_FOUND)
  target_link_libraries(clod_calibrate PRIVATE MPI::MPI_C)
  set_property(SOURCE mpi_context.cpp APPEND PROPERTY COMPILE_DEFINITIONS CLOD_HAVE_MPI=1)
else()
  message(STATUS "MPI not found: clod calibrate runs without mpirun support")
endif()
add_dependencies(clod_calibrate clod_version)
