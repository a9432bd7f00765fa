# Analysis of simulation results on plain data (no files): the angle of repose of a pile.
# `clod repose` (src/app/cmd_repose.cpp) reads particles.csv and calls it.
add_library(clod_analysis STATIC
  repose_angle.cpp
)
target_include_directories(clod_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(clod_analysis PUBLIC cxx_std_20)
