#pragma once
/// @file
/// The processes of one `mpirun -n R` (Open MPI), or this process alone.
/// The trial engine spreads trials over them; everything else in the master
/// is unaware of MPI.

#include <string>
#include <vector>

namespace telecosim::master {

class Cluster {
 public:
  /// The cluster of this process. When it was started by an MPI launcher
  /// (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK in the environment), the
  /// first call initialises MPI, which is finalised at exit.
  /// @throws std::runtime_error if launched by mpirun with more than one
  ///         rank but built without MPI (every rank would do all the work).
  static Cluster& get();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool root() const { return rank_ == 0; }
  [[nodiscard]] bool uses_mpi() const { return mpi_; }

  /// Every rank contributes `mine`; every rank receives all contributions in
  /// rank order (MPI_Allgatherv). Collective: all ranks must call it.
  [[nodiscard]] std::vector<std::string> all_gather(const std::string& mine) const;

  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

 private:
  Cluster();
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

}  // namespace telecosim::master
