#include "GranOO/Cluster/Ranks.hpp"

#include "GranOO/Util/Error.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <thread>

#ifdef GRANOO_HAVE_MPI
#include <mpi.h>
#endif

namespace Cluster {

namespace {

#ifdef GRANOO_HAVE_MPI
// The variables that the launchers of Open MPI, MPICH and PMIx-based schedulers (srun) set:
// without them this process is alone and MPI stays uninitialised (a singleton MPI_Init would
// start a runtime daemon for nothing).
bool LaunchedByMpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

void Check(int code, const char* call) {
  if (code != MPI_SUCCESS) throw Util::Error(std::string("MPI: ") + call + " failed");
}

int Count(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw Util::Error("MPI: a rank's message exceeds 2 GB");
  return static_cast<int>(bytes);
}
#endif

} // namespace

Ranks::Ranks(int& argc, char**& argv) {
#ifdef GRANOO_HAVE_MPI
  if (!LaunchedByMpirun()) return;
  int provided = 0;
  Check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm local;
  Check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local),
        "MPI_Comm_split_type");
  MPI_Comm_size(local, &localSize_);
  MPI_Comm_free(&local);
#else
  (void)argc, (void)argv;
#endif
}

Ranks::~Ranks() {
#ifdef GRANOO_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void Ranks::Abort(int status) const {
#ifdef GRANOO_HAVE_MPI
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, status);
#else
  (void)status;
#endif
}

void Ranks::Wait() const {
#ifdef GRANOO_HAVE_MPI
  MPI_Request request;
  Check(MPI_Ibarrier(MPI_COMM_WORLD, &request), "MPI_Ibarrier");
  for (int done = 0;;) {
    Check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
#endif
}

std::vector<std::string> Ranks::Exchange(const std::string& mine) const {
  if (size_ == 1) return {mine};
  std::vector<std::string> all(static_cast<std::size_t>(size_));
#ifdef GRANOO_HAVE_MPI
  Wait();
  std::vector<int> counts(all.size()), offsets(all.size());
  const int count = Count(mine.size());
  Check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
        "MPI_Allgather");
  std::size_t total = 0;
  for (std::size_t r = 0; r < all.size(); ++r) offsets[r] = Count(total), total += counts[r];
  std::string joined(total, '\0');
  Check(MPI_Allgatherv(mine.data(), count, MPI_CHAR, joined.data(), counts.data(),
                       offsets.data(), MPI_CHAR, MPI_COMM_WORLD),
        "MPI_Allgatherv");
  for (std::size_t r = 0; r < all.size(); ++r)
    all[r] = joined.substr(static_cast<std::size_t>(offsets[r]),
                           static_cast<std::size_t>(counts[r]));
#endif
  return all;
}

std::string Ranks::Share(const std::string& rootText) const {
  if (size_ == 1) return rootText;
  std::string text = Root() ? rootText : std::string();
#ifdef GRANOO_HAVE_MPI
  Wait();
  int count = Count(text.size());
  Check(MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  text.resize(static_cast<std::size_t>(count));
  Check(MPI_Bcast(text.data(), count, MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
#endif
  return text;
}

std::string Ranks::Pack(const std::vector<std::string>& fields) {
  std::string message;
  for (const std::string& f : fields) message += std::to_string(f.size()) + ':' + f;
  return message;
}

std::vector<std::string> Ranks::Unpack(const std::string& message) {
  std::vector<std::string> fields;
  for (std::size_t at = 0; at < message.size();) {
    const std::size_t colon = message.find(':', at);
    const bool digits = colon != std::string::npos && colon > at &&
                        message.find_first_not_of("0123456789", at) == colon;
    const std::size_t length = digits ? std::stoull(message.substr(at, colon - at)) : 0;
    if (!digits || length > message.size() - colon - 1)
      throw Util::Error("MPI: a malformed message (at byte " + std::to_string(at) + ")");
    fields.push_back(message.substr(colon + 1, length));
    at = colon + 1 + length;
  }
  return fields;
}

} // namespace Cluster
