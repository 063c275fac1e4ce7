// The processes of one invocation (communicator.hpp).
#include "mpi/communicator.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.hpp"

#if defined(SPHS_WITH_MPI)
#include <mpi.h>
#endif

namespace sphs::mpi {

namespace {

// The first of the launchers' variables that is set, as an integer (-1: none).
int launcher_variable(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* v = std::getenv(name); v != nullptr && *v != '\0') return std::atoi(v);
  return -1;
}

#if defined(SPHS_WITH_MPI)
void check(int status, const char* what) {
  if (status == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(status, text, &length);
  throw RunError(std::string(what) +
                 " failed: " + std::string(text, static_cast<std::size_t>(length)));
}
#endif

}  // namespace

bool Communicator::launched_by_launcher() {
  return launcher_variable({"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) >= 0;
}

int Communicator::launcher_size() {
  return std::max(1, launcher_variable({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"}));
}

int Communicator::launcher_rank() {
  return std::max(0, launcher_variable({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}));
}

#if defined(SPHS_WITH_MPI)

Communicator::Communicator(int& argc, char**& argv) {
  if (!launched_by_launcher()) return;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  initialised_ = true;
  // Failures come back as codes (turned into one-line errors), not as aborts.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

Communicator::~Communicator() {
  int finalized = 0;
  if (initialised_ && MPI_Finalized(&finalized) == MPI_SUCCESS && !finalized) MPI_Finalize();
}

void Communicator::broadcast(std::vector<std::byte>& data, int root) const {
  if (size_ == 1) return;
  std::uint64_t bytes = data.size();
  check(MPI_Bcast(&bytes, 1, MPI_UINT64_T, root, MPI_COMM_WORLD), "MPI_Bcast");
  if (rank_ != root) data.resize(bytes);
  for (std::uint64_t done = 0; done < bytes;) {
    const int chunk = static_cast<int>(std::min<std::uint64_t>(bytes - done, INT_MAX));
    check(MPI_Bcast(data.data() + done, chunk, MPI_BYTE, root, MPI_COMM_WORLD), "MPI_Bcast");
    done += static_cast<std::uint64_t>(chunk);
  }
}

void Communicator::barrier() const {
  if (size_ > 1) check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
}

std::string Communicator::first_error(const std::string& local_error) const {
  if (size_ == 1) return local_error;
  int mine = local_error.empty() ? size_ : rank_;
  int first = size_;
  check(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
  if (first == size_) return {};
  std::vector<std::byte> text;
  if (rank_ == first) {
    const auto* p = reinterpret_cast<const std::byte*>(local_error.data());
    text.assign(p, p + local_error.size());
  }
  broadcast(text, first);
  std::string message(reinterpret_cast<const char*>(text.data()), text.size());
  return first == 0 ? message : "rank " + std::to_string(first) + ": " + message;
}

#else

Communicator::Communicator(int&, char**&) {
  if (launched_by_launcher() && launcher_size() > 1)
    throw InputError("this sphs was built without MPI, but was started as one of " +
                     std::to_string(launcher_size()) +
                     " processes (each would run alone): rebuild it with libopenmpi-dev "
                     "installed, or run it without mpirun");
}

Communicator::~Communicator() = default;

void Communicator::broadcast(std::vector<std::byte>&, int) const {}

void Communicator::barrier() const {}

std::string Communicator::first_error(const std::string& local_error) const {
  return local_error;
}

#endif

}  // namespace sphs::mpi
