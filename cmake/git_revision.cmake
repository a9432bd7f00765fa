# Writes generated/version.hpp with the version and the git revision of the work tree, run at
# every build (not only at configure time), so that run.json names the revision a binary was
# built from. configure_file rewrites the file only when its contents change, so an unchanged
# revision recompiles nothing. A work tree with uncommitted changes gets a "-dirty" suffix.
#   cmake -DSOURCE_DIR=... -DBINARY_DIR=... -DPROJECT_VERSION=... -P git_revision.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE CLOD_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CLOD_GIT_REVISION)
  set(CLOD_GIT_REVISION "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    set(CLOD_GIT_REVISION "${CLOD_GIT_REVISION}-dirty")
  endif()
endif()
configure_file(${SOURCE_DIR}/src/version.hpp.in ${BINARY_DIR}/generated/version.hpp @ONLY)
