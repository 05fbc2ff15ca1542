// The MPI session of one process: initializes MPI under mpirun/srun, checks that every rank
// runs the same binary with the same options, and hands rank 0 the pool (mpi_pool.cpp) and the
// other ranks the worker loop (mpi_worker.cpp).
#include "mpi/mpi_session.hpp"

#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "mpi/mpi_pool.hpp"
#include "mpi/mpi_wire.hpp"
#include "mpi/mpi_worker.hpp"

namespace gaitopt::mpi {

namespace {

Session* current = nullptr;

std::uint64_t HashOfFile(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> buffer(1 << 16);
  std::uint64_t h = 1469598103934665603ull;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h = Fnv1a(buffer.data(), static_cast<std::size_t>(in.gcount()), h);
  }
  return h;
}

bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

std::string LibraryVersion() {
  char version[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(version, &length);
  std::string text(version, static_cast<std::size_t>(length));
  const auto comma = text.find(',');
  if (comma != std::string::npos) text.resize(comma);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

Session::Session(int argc, char** argv) {
  current = this;
  if (!LaunchedByMpi()) return;
  int provided = 0;
  // Rank 0's messenger thread makes every MPI call while the pool lives, the main thread the
  // others before and after it: never two at once, so SERIALIZED is what gaitopt needs.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  launched_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    // Every rank gets the same level, so every rank refuses (rank 0 prints why).
    mismatch_ = "this MPI library provides thread level " + std::to_string(provided) +
                " where gaitopt needs MPI_THREAD_SERIALIZED (" +
                std::to_string(MPI_THREAD_SERIALIZED) +
                "): its messenger thread calls MPI; use an MPI built with thread support";
    return;
  }
  // Same binary, same options on every rank.
  std::string options;
  for (int i = 1; i < argc; ++i) options += std::string(argv[i]) + '\0';
  const std::uint64_t mine[2] = {HashOfFile("/proc/self/exe"),
                                 Fnv1a(options.data(), options.size())};
  std::vector<std::uint64_t> all(2 * static_cast<std::size_t>(size_));
  MPI_Gather(mine, 2, MPI_UINT64_T, all.data(), 2, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  int verdict = 0;
  if (rank_ == 0) {
    for (int r = 1; r < size_ && !verdict; ++r) {
      if (all[2 * r] != all[0]) {
        verdict = 1;
        mismatch_ = "rank " + std::to_string(r) +
                    " runs a different gaitopt binary than rank 0: every rank must run the same "
                    "build";
      } else if (all[2 * r + 1] != all[1]) {
        verdict = 1;
        mismatch_ = "rank " + std::to_string(r) +
                    " was started with other options than rank 0: every rank must get the same "
                    "command line";
      }
    }
  }
  MPI_Bcast(&verdict, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (verdict && rank_ != 0) mismatch_ = "options or binary differ from rank 0";
}

Session::~Session() {
  Stop();
  if (launched_) MPI_Finalize();
  current = nullptr;
}

objective::Evaluator* Session::ProcessEvaluator(int threads) {
  if (!launched_ || rank_ != 0 || stopped_ || !mismatch_.empty()) return nullptr;
  if (!pool_) pool_ = MakePool(threads, size_);
  return pool_.get();
}

void Session::Stop() {
  if (!launched_ || rank_ != 0 || stopped_) return;
  stopped_ = true;
  if (pool_) {
    pool_.reset();  // sends stop to every worker
  } else if (mismatch_.empty()) {
    StopWorkers(size_);
  }
}

int Session::ServeAsWorker() {
  if (!launched_ || rank_ == 0 || !mismatch_.empty()) return mismatch_.empty() ? 0 : 2;
  return ServeRankZero();
}

Session* Session::Current() { return current; }

}  // namespace gaitopt::mpi
