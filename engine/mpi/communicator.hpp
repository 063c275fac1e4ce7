// The processes of one `sphs` invocation (docs/mpi.md "Processes"): MPI_COMM_WORLD
// when the process was started by an MPI launcher, else the process alone.
//
// MPI is initialised only when a launcher started the process (mpirun/mpiexec/srun,
// recognised by their environment: OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK,
// PMI_SIZE). A serial `sphs` never calls MPI: no start-up cost, no messages, nothing
// for the sanitizers to see. The destructor finalises what the constructor initialised.
//
// Errors. A collective operation hangs unless every rank reaches it, so a rank that
// fails does not leave: every rank calls first_error() at the same point with its own
// error (or none), and all of them learn the error of the lowest failing rank. Rank 0
// prints it, every rank exits 1 (engine/app/main.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sphs::mpi {

class Communicator {
 public:
  // MPI_Init_thread (MPI_THREAD_SERIALIZED) under a launcher. InputError when a launcher
  // started several processes of an sphs built without MPI (each would run alone);
  // RunError when MPI cannot start.
  Communicator(int& argc, char**& argv);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  bool distributed() const { return size_ > 1; }
  bool mpi_initialised() const { return initialised_; }

  // `data` of rank `root` to every rank (resized on the others). Collective.
  void broadcast(std::vector<std::byte>& data, int root = 0) const;
  void barrier() const;  // collective
  // Every rank passes its error ("" for none); every rank returns the error of the
  // lowest failing rank ("rank r: " in front when r > 0), or "" when none failed.
  // Collective.
  std::string first_error(const std::string& local_error) const;

  // This process was started by an MPI launcher, as one of launcher_size() processes.
  static bool launched_by_launcher();
  static int launcher_size();
  static int launcher_rank();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
};

}  // namespace sphs::mpi
