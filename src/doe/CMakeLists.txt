# Design of experiments: designs, regression, ANOVA, model reduction,
# screening, optimisation to a target, reports. No I/O; used by `clod doe`.
add_library(clod_doe STATIC
  anova.cpp
  box_behnken.cpp
  central_composite.cpp
  csv.cpp
  design.cpp
  distributions.cpp
  equation.cpp
  factorial.cpp
  json_report.cpp
  levels.cpp
  nelder_mead.cpp
  optimize.cpp
  plackett_burman.cpp
  random.cpp
  reduction.cpp
  regression.cpp
  report.cpp
  screening.cpp
  terms.cpp
  text_table.cpp
)
target_include_directories(clod_doe PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(clod_doe PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# GCC 12 reports false -Wmaybe-uninitialized positives inside its own AVX-512
# intrinsics (_mm512_undefined_pd, GCC bug 105593, fixed in GCC 13) when Eigen
# reductions are compiled with -march=native on AVX-512 machines. PUBLIC so that
# code including these headers (tests, `clod doe`) builds with -Werror too.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(clod_doe PUBLIC -Wno-maybe-uninitialized)
endif()
