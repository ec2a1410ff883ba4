#include "distributed/ranks.hpp"

#include <cstdlib>
#include <limits>
#include <stdexcept>

// The C API only (Open MPI's deprecated C++ bindings would come in with mpi.h otherwise).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace pedroute {
namespace {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace

Ranks world_ranks() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (!initialised || finalised) return {};
  Ranks r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r.size);
  return r;
}

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  // Replications run in TBB worker threads but only the main thread talks to MPI.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  active_ = true;
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

void MpiSession::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; this only satisfies [[noreturn]]
}

std::vector<std::string> allgather(const std::string& mine, const Ranks& ranks) {
  if (ranks.size == 1) return {mine};
  if (mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("distributed: a rank's results exceed 2 GiB");
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(static_cast<std::size_t>(ranks.size)), offsets(static_cast<std::size_t>(ranks.size));
  MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
  long total = 0;
  for (int k = 0; k < ranks.size; ++k) {
    offsets[static_cast<std::size_t>(k)] = static_cast<int>(total);
    total += sizes[static_cast<std::size_t>(k)];
  }
  if (total > std::numeric_limits<int>::max()) throw std::runtime_error("distributed: results exceed 2 GiB");
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (int k = 0; k < ranks.size; ++k)
    out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(k)]),
                             static_cast<std::size_t>(sizes[static_cast<std::size_t>(k)])));
  return out;
}

}  // namespace pedroute
