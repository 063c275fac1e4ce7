// The communicator (engine/mpi/communicator.hpp), run as one process and under
// `mpirun -np 2`: rank and size, broadcasts from either rank (also empty ones), and
// first_error: nobody failed, only the last rank failed (every rank learns "rank N-1: ..."; N = 2:
// "rank 1: ..."), both failed (rank 0's message). Exit status 0 when every check holds on this
// rank.
#include <cstdio>
#include <string>
#include <vector>

#include "mpi/communicator.hpp"

namespace {

int failures = 0;

void check(bool ok, const sphs::mpi::Communicator& world, const std::string& what) {
  std::printf("rank %d: %s  %s\n", world.rank(), ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

std::vector<std::byte> bytes_of(const std::string& text) {
  std::vector<std::byte> out;
  for (char c : text) out.push_back(static_cast<std::byte>(c));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  sphs::mpi::Communicator world(argc, argv);
  const bool launched = sphs::mpi::Communicator::launched_by_launcher();
  check(world.mpi_initialised() == launched, world, "MPI initialised exactly under a launcher");
  check(world.size() == (launched ? sphs::mpi::Communicator::launcher_size() : 1), world,
        "size " + std::to_string(world.size()));
  check(world.rank() >= 0 && world.rank() < world.size(), world, "rank within size");

  for (int root = 0; root < world.size(); ++root) {
    const std::string sent = "from rank " + std::to_string(root) + std::string(1000, 'x');
    std::vector<std::byte> data = world.rank() == root ? bytes_of(sent) : bytes_of("stale");
    world.broadcast(data, root);
    check(data == bytes_of(sent), world, "broadcast from rank " + std::to_string(root));
    std::vector<std::byte> empty =
        world.rank() == root ? std::vector<std::byte>{} : bytes_of("stale");
    world.broadcast(empty, root);
    check(empty.empty(), world, "empty broadcast from rank " + std::to_string(root));
  }
  world.barrier();

  check(world.first_error("").empty(), world, "no error anywhere");
  const std::string last = world.rank() == world.size() - 1 ? "boom" : "";
  const std::string expected =
      world.size() == 1 ? "boom" : "rank " + std::to_string(world.size() - 1) + ": boom";
  check(world.first_error(last) == expected, world, "one failing rank: '" + expected + "'");
  check(world.first_error("at rank " + std::to_string(world.rank())) == "at rank 0", world,
        "every rank failing: rank 0's message");
  return failures == 0 ? 0 : 1;
}
