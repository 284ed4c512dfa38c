#include <omp.h>

#include <cstdio>

#include "app/command.hpp"
#include "sim/run_setup.hpp"
#include "app/mpi_ranks.hpp"
#include "sim/decomposed_engine.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater {

int cmd_info(const std::vector<std::string>& args) {
  if (args.size() != 1) throw InputError("expected one scene file: crater info SCENE.toml");
  Scene scene = load_scene(args[0]);
  DerivedParameters p = derive_parameters(scene);
  std::fputs(describe(scene, p).c_str(), stdout);
  const int n = ranks::size();
  std::printf("parallel: %d OpenMP thread(s) per process (--threads, OMP_NUM_THREADS); %d MPI rank(s)", omp_get_max_threads(), n);
  if (n > 1)
    std::printf(": crater run shares the run among them, %s, each rank the grains of its own and, as ghosts, those within "
                "%.4g m of it (D_max + skin); crater sweep and crater prepare --seeds spread their runs over them "
                "(docs/parallel.md)\n",
                bricks_for(engine_config(scene, p), scene.dimension, n).describe().c_str(),
                ghost_reach(engine_config(scene, p), 0.5 * p.d_max));
  else
    std::printf(" (under mpirun, crater run shares one run among the ranks, crater sweep and crater prepare --seeds spread "
                "their runs over them: docs/parallel.md)\n");
  return kExitOk;
}

}  // namespace crater
