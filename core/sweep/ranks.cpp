#include "core/sweep/ranks.hpp"

#include <cstdlib>

#ifdef SIEVELAB_HAVE_MPI
#include <mpi.h>
#endif

namespace sievelab::sweep {

// Open MPI, PMIx (Open MPI 4+, Slurm) and Hydra (MPICH) launchers set one of these in every rank.
bool Ranks::launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

bool Ranks::built_with_mpi() {
#ifdef SIEVELAB_HAVE_MPI
  return true;
#else
  return false;
#endif
}

#ifdef SIEVELAB_HAVE_MPI

Ranks::Ranks() {
  if (!launched_by_mpi()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm local;  // the ranks sharing this host (its GPUs, its cores)
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
  MPI_Comm_rank(local, &local_rank_);
  MPI_Comm_size(local, &local_size_);
  MPI_Comm_free(&local);
}

Ranks::~Ranks() {
  if (mpi_) MPI_Finalize();
}

void Ranks::barrier() const {
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

bool Ranks::broadcast(bool value) const {
  int v = value ? 1 : 0;
  if (mpi_) MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return v != 0;
}

void Ranks::broadcast(std::vector<int>& values) const {
  if (!mpi_) return;
  int n = static_cast<int>(values.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(n));
  if (n > 0) MPI_Bcast(values.data(), n, MPI_INT, 0, MPI_COMM_WORLD);
}

bool Ranks::all(bool value) const {
  int v = value ? 1 : 0, out = v;
  if (mpi_) MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return out != 0;
}

void Ranks::abort(int code) const {
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else  // no MPI in this build: one rank

Ranks::Ranks() = default;
Ranks::~Ranks() = default;
void Ranks::barrier() const {}
bool Ranks::broadcast(bool value) const { return value; }
void Ranks::broadcast(std::vector<int>&) const {}
bool Ranks::all(bool value) const { return value; }
void Ranks::abort(int code) const { std::exit(code); }

#endif

}  // namespace sievelab::sweep
