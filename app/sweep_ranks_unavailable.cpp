// sweep_on_ranks in a build without MPI (app/CMakeLists.txt): the ranks would each run the whole sweep
// into the same directory, so none does.
#include "app/commands.hpp"
#include "app/sweep_ranks.hpp"

namespace flapsim::app {

int sweep_on_ranks(const std::function<SweepJob()>&, const std::function<int(const SweepResult&)>&, const StopRequest&) {
  throw Unavailable("sweep: this flapsim was built without MPI (docs/sweeps.md): run it without mpirun or srun, "
                    "with --jobs N, or build it with libopenmpi-dev installed");
}

}  // namespace flapsim::app
