#include <omp.h>

#include <cstdio>

#include "app/command.hpp"
#include "app/mpi_ranks.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater {

int cmd_info(const std::vector<std::string>& args) {
  if (args.size() != 1) throw InputError("expected one scene file: crater info SCENE.toml");
  Scene scene = load_scene(args[0]);
  DerivedParameters p = derive_parameters(scene);
  std::fputs(describe(scene, p).c_str(), stdout);
  std::printf("parallel: %d OpenMP thread(s) per process (--threads, OMP_NUM_THREADS); %d MPI rank(s). One run is one "
              "process's (no domain decomposition); crater sweep and crater prepare --seeds spread their runs over MPI "
              "ranks (docs/parallel.md)\n",
              omp_get_max_threads(), ranks::size());
  return kExitOk;
}

}  // namespace crater
