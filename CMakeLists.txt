cmake_minimum_required(VERSION 3.25)
project(clod VERSION 0.1.0 DESCRIPTION "Discrete element soil-tool simulator" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Off by default, so that a binary built here runs on any x86-64 (another machine, a container,
# an install); bench/run_settle.sh turns it on for its timings.
option(CLOD_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)
option(CLOD_TESTS "Build the test suite" ON)
option(CLOD_WITH_DOE "Build the design-of-experiments module" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build, tests included
# (scripts/sanitize: a Debug build in build-sanitize). -O1 keeps the suite's runs short enough;
# no recovery, so that the first finding fails its test instead of scrolling past.
option(CLOD_SANITIZE "Build with -fsanitize=address,undefined (use with CMAKE_BUILD_TYPE=Debug)"
       OFF)
# libFuzzer executables for the readers of the user's files (fuzz/, scripts/fuzz). Clang only;
# the normal suite replays their corpora with any compiler.
option(CLOD_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
# Square roots never set errno: without this, each std::sqrt carries a test and a library call
# for negative arguments, which keeps the contact law's batch loop out of vector registers
# (src/contact/contact_batch.hpp). No code here reads errno after a math function.
add_compile_options(-fno-math-errno)
# No fused multiply-adds unless written: with them, GCC fuses a*b+c in some places and not in
# others, differently in vector and scalar code and with and without -march=native. Without, the
# batched contact law gives the scalar law's doubles exactly, and a native build the portable
# build's results.
add_compile_options(-ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # `omp simd` asks for vector code; it is a speed request, not a correctness one. Clang at -O1
  # (the sanitizer and fuzz builds) declines it and, with -Werror, would stop the build.
  add_compile_options(-Wno-pass-failed)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
  if(CLOD_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

if(CLOD_SANITIZE)
  set(CLOD_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_options(${CLOD_SANITIZE_FLAGS} -fno-omit-frame-pointer -O1)
  add_link_options(${CLOD_SANITIZE_FLAGS})
endif()
if(CLOD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CLOD_FUZZ needs clang (libFuzzer): configure with CXX=clang++, as "
                        "scripts/fuzz does")
  endif()
  # Coverage feedback for libFuzzer in every library, and the sanitizers, so that a silent
  # fault (an overflow, a read past a buffer) is a finding too.
  set(CLOD_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_compile_options(${CLOD_FUZZ_FLAGS} -fno-omit-frame-pointer -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# Version and git revision, recorded in every run.json: regenerated at every build (see
# cmake/git_revision.cmake), and once now so that the header exists before the first build.
set(CLOD_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
                      -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${CLOD_VERSION_ARGS}
                        -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake)
add_custom_target(clod_version ALL
  COMMAND ${CMAKE_COMMAND} ${CLOD_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.hpp
  COMMENT "git revision")

include(GNUInstallDirs)
# Where an installed clod finds its Python helpers (tools/*.py, for figures and reports),
# relative to its own folder: src/io/tool_scripts.cpp reads it.
file(RELATIVE_PATH CLOD_BIN_TO_TOOLS "/${CMAKE_INSTALL_BINDIR}"
     "/${CMAKE_INSTALL_DATADIR}/clod/tools")

add_subdirectory(src)
if(CLOD_FUZZ)
  enable_testing()  # each fuzzer replays its corpus under ctest, with or without CLOD_TESTS
endif()
if(CLOD_TESTS OR CLOD_FUZZ)
  add_subdirectory(fuzz)
endif()

# cmake --install build --prefix DIR: DIR/bin/clod, its helpers in DIR/share/clod/tools, the
# example scenes in DIR/share/clod/scenes, README and docs/ in DIR/share/doc/clod.
install(TARGETS clod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/clod/tools USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/clod/scenes)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(CLOD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
