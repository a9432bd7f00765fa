#include "calibrate/mpi_context.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

#ifdef CLOD_HAVE_MPI
// The C API only: OpenMPI's mpi.h would otherwise pull in its deprecated C++ bindings, which
// live in a library (libmpi_cxx) this code does not link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace clod::calibrate {

namespace {
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}
}  // namespace

MpiContext::MpiContext() {
  const int world = env_int("OMPI_COMM_WORLD_SIZE", 0);
  if (world <= 0) return;
#ifdef CLOD_HAVE_MPI
  MPI_Init(nullptr, nullptr);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  local_size_ = std::max(1, env_int("OMPI_COMM_WORLD_LOCAL_SIZE", 1));
#else
  if (world > 1) {
    throw InputError("started by mpirun with " + std::to_string(world) +
                     " ranks, but this clod was built without MPI; install "
                     "libopenmpi-dev (scripts/setup) and rebuild, or run it without "
                     "mpirun");
  }
#endif
}

MpiContext::~MpiContext() {
#ifdef CLOD_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

void MpiContext::barrier() const {
#ifdef CLOD_HAVE_MPI
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void MpiContext::abort(int code) const {
#ifdef CLOD_HAVE_MPI
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace clod::calibrate
