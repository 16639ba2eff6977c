#pragma once
// The sweep's view of MPI: the ranks of `mpirun -np N sievelab sweep ...`, or one rank. MPI starts only
// when the build has it (SIEVELAB_ENABLE_MPI) and this process was started by an MPI launcher (its
// environment says so), so that a plain `sievelab sweep` never depends on MPI's singleton start-up.
#include <string>
#include <vector>

namespace sievelab::sweep {

class Ranks {
 public:
  Ranks();
  ~Ranks();  // MPI_Finalize
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  static bool built_with_mpi();
  // Whether an MPI launcher (mpirun, srun, mpiexec) started this process: its environment says so.
  static bool launched_by_mpi();
  bool mpi() const { return mpi_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  int local_rank() const { return local_rank_; }  // among the ranks on this host
  int local_size() const { return local_size_; }

  void barrier() const;
  // Rank 0's value on every rank.
  bool broadcast(bool value) const;
  void broadcast(std::vector<int>& values) const;
  // Whether `value` is true on every rank.
  bool all(bool value) const;
  // Ends every rank (after an error on one, which the others would wait for forever).
  [[noreturn]] void abort(int code) const;

 private:
  bool mpi_ = false;
  int rank_ = 0, size_ = 1, local_rank_ = 0, local_size_ = 1;
};

}  // namespace sievelab::sweep
