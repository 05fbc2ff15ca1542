// The MPI piece of a build without MPI: every process is alone.
#include "mpi/mpi_session.hpp"

namespace gaitopt::mpi {

namespace {
Session* current = nullptr;
}

std::string LibraryVersion() { return ""; }

Session::Session(int, char**) { current = this; }
Session::~Session() { current = nullptr; }
int Session::ServeAsWorker() { return 0; }
objective::Evaluator* Session::ProcessEvaluator(int) { return nullptr; }
void Session::Stop() {}
Session* Session::Current() { return current; }

}  // namespace gaitopt::mpi
