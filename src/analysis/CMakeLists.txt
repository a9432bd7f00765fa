# Analysis of simulation results on plain data (no files): the angle of repose of a pile;
# the hole-forming measures (hole_metrics: disturbance, layer mixing, hole, ridge, events).
# `clod repose` (src/app/cmd_repose.cpp) reads particles.csv and calls it. The clog window
# (has a funnel stopped discharging?) is `clod run`'s simulation.stop.clog; creep (is a state
# that looks settled still flowing?) its simulation.stop.creep.
add_library(clod_analysis STATIC
  bulk_density.cpp
  clog_window.cpp
  creep.cpp
  hole_metrics.cpp
  repose_angle.cpp
)
target_include_directories(clod_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(clod_analysis PUBLIC cxx_std_20)
