#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace Cluster {

// The processes of one `mpirun -np N` launch (MPI_COMM_WORLD) sharing a campaign of independent
// simulations: item i of a list is rank i mod N's, and what each rank made is then exchanged
// (docs/scaling.md). A program started without mpirun, or built without MPI, is one rank of
// one: every call below is then local and MPI is never initialised.
class Ranks {
public:
  // Initialises MPI when mpirun (Open MPI, MPICH, PMIx) started this process.
  Ranks(int& argc, char**& argv);
  ~Ranks(); // MPI_Finalize
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int Rank() const { return rank_; }
  int Size() const { return size_; }
  // The ranks on this machine (to share its cores among them).
  int LocalSize() const { return localSize_; }
  bool Root() const { return rank_ == 0; }
  bool Mine(std::size_t item) const { return static_cast<int>(item % size_) == rank_; }

  // Every rank's text, in rank order, on every rank. The ranks that arrive first wait asleep
  // (polled every 50 ms), not spinning on a core that another rank's simulation needs.
  std::vector<std::string> Exchange(const std::string& mine) const;
  // The root's text on every rank.
  std::string Share(const std::string& rootText) const;
  // Ends every rank with `status` (MPI_Abort) when there are several, so that an error on one
  // rank does not leave the others waiting for it; returns when this rank is alone.
  void Abort(int status) const;

  // Texts in one message and back (each prefixed with its length).
  static std::string Pack(const std::vector<std::string>& fields);
  static std::vector<std::string> Unpack(const std::string& message);

private:
  void Wait() const;
  int rank_ = 0, size_ = 1, localSize_ = 1;
  bool initialised_ = false;
};

} // namespace Cluster
