// The MPI session of one process: initializes MPI under mpirun/srun, checks that every rank
// runs the same binary with the same options, and hands rank 0 the pool (mpi_pool.cpp) and the
// other ranks the worker loop (mpi_worker.cpp).
#include "mpi/mpi_session.hpp"

#include <mpi.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

// `word` as one shell word (quoted when it holds anything but safe characters).
std::string ShellWord(const std::string& word) {
  bool safe = !word.empty();
  for (char c : word)
    safe = safe && (std::isalnum(static_cast<unsigned char>(c)) || std::strchr("+-./:=@_,%", c));
  if (safe) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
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
  // A failed call returns its error (named by the pool) instead of aborting the job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  // Same binary, same options on every rank; and where each rank runs (for fault messages).
  std::string options;
  for (int i = 1; i < argc; ++i) options += std::string(argv[i]) + '\0';
  const std::uint64_t mine[3] = {HashOfFile("/proc/self/exe"),
                                 Fnv1a(options.data(), options.size()),
                                 static_cast<std::uint64_t>(::getpid())};
  std::vector<std::uint64_t> all(3 * static_cast<std::size_t>(size_));
  MPI_Gather(mine, 3, MPI_UINT64_T, all.data(), 3, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  char host[MPI_MAX_PROCESSOR_NAME] = {};
  int host_length = 0;
  MPI_Get_processor_name(host, &host_length);
  std::vector<char> hosts(static_cast<std::size_t>(MPI_MAX_PROCESSOR_NAME) * size_);
  MPI_Gather(host, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, hosts.data(), MPI_MAX_PROCESSOR_NAME, MPI_CHAR,
             0, MPI_COMM_WORLD);
  if (rank_ == 0) {
    for (int r = 0; r < size_; ++r) {
      Peer p;
      p.pid = static_cast<long>(all[3 * r + 2]);
      const char* name = hosts.data() + static_cast<std::size_t>(r) * MPI_MAX_PROCESSOR_NAME;
      p.host.assign(name, ::strnlen(name, MPI_MAX_PROCESSOR_NAME));
      peers_.push_back(p);
    }
    for (auto& p : peers_) p.same_host = p.host == peers_[0].host;
    for (int i = 0; i < argc; ++i) resume_ += (i ? " " : "") + ShellWord(argv[i]);
  }
  int verdict = 0;
  if (rank_ == 0) {
    for (int r = 1; r < size_ && !verdict; ++r) {
      if (all[3 * r] != all[0]) {
        verdict = 1;
        mismatch_ = "rank " + std::to_string(r) +
                    " runs a different gaitopt binary than rank 0: every rank must run the same "
                    "build";
      } else if (all[3 * r + 1] != all[1]) {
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
  if (!pool_) pool_ = MakePool(threads, peers_, resume_);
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
