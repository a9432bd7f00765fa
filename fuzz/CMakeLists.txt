# Fuzz targets for the readers of the user's files (harness.hpp). The harness library builds
# with any compiler: tests/fuzz replays the committed corpora (corpus/<target>/) through it in
# the normal suite. With CLOD_FUZZ (clang only; scripts/fuzz) each target also becomes a
# libFuzzer executable, fuzz_<target>, and ctest replays its corpus once with it.
add_library(clod_fuzz_harness STATIC
  targets.cpp
  scene.cpp
  stl.cpp
  particle_csv.cpp
  checkpoint.cpp
  doe_table.cpp
)
target_include_directories(clod_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# clod_app for `clod doe analyze`, run in-process with its exit-code policy.
target_link_libraries(clod_fuzz_harness PUBLIC clod_io clod_app)

if(CLOD_FUZZ)
  foreach(target scene stl particle_csv checkpoint doe_table)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE CLOD_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE clod_fuzz_harness)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    add_test(NAME Fuzz.${target}.Corpus
             COMMAND fuzz_${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endforeach()
endif()
