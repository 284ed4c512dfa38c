// crater: high-speed impact on granular media. `crater SUB --help` for each subcommand.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "app/command.hpp"
#include "app/mpi_ranks.hpp"
#include "app/render_arguments.hpp"
#include "crater_version.hpp"
#include "io/hdf5_file.hpp"
#include "sim/interrupt.hpp"
#include "sim/scene.hpp"

namespace crater {

const std::vector<Command>& commands() {
  static const std::vector<Command> k = {
      {"info", "validate a scene and print every derived parameter",
       "usage: crater info SCENE.toml\n\n"
       "Parses and validates SCENE.toml and prints every derived parameter: grain masses,\n"
       "m_g, m_eff of the smallest pair, k_n, k_t, gamma_n, gamma_t, e, t_col, dt and its\n"
       "stable limit, V_a, V0 and V0/V_a, B by the study's formula and B measured from a\n"
       "two-grain collision at V0, the grain count, the box and an estimate of the memory.\n"
       "Writes nothing. Exit status 2 on a bad scene, with one line naming the key.\n",
       cmd_info, UnderRanks::rank0_alone},
      {"prepare", "pour or pack and settle a scene's bed, verify it is static, save it",
       "usage: crater prepare SCENE.toml -o DIR [--seeds LIST] [--threads N] [--quiet]\n\n"
       "Makes the scene's bed: poured in [bed] layers under gravity (friction [bed] pour_mu), or,\n"
       "with [bed] source = \"pack\", packed at random to [bed] packing_fraction; then settles it\n"
       "(FIRE relaxation, then the real contact law alone) and checks it: 10000 undisturbed steps\n"
       "with the real law in which no grain may move more than 1e-6 D_p. Reports the bed height\n"
       "(D_p), packing fraction, coordination number, the normal-force anisotropy a_n and its\n"
       "direction theta_f, mean force and torque per grain relative to its weight, kinetic energy\n"
       "and the preparation time. Writes DIR/log.txt, DIR/scene.toml, DIR/bed.data (LAMMPS data\n"
       "file), DIR/bed.in (the LAMMPS input that continues it: cd DIR && lmp -in bed.in),\n"
       "DIR/bed.h5 (checkpoint, also cached), DIR/bed_report.csv (the report, one row).\n"
       "--seeds LIST (e.g. 1,2,3 or 1-5): one bed per seed ([grains] seed), realisations of the\n"
       "same protocol, each in DIR/seed-K/ and cached by its own hash, and DIR/beds.csv with\n"
       "one row per seed.\n"
       "Under mpirun or srun, --seeds spreads the beds over the MPI ranks (docs/parallel.md).\n"
       "Exit status 1 if a check fails; 130 / 143 on Ctrl-C / SIGTERM (DIR/FAILED, no bed).\n",
       cmd_prepare, UnderRanks::spread},
      {"run", "run a scene into a run directory",
       "usage: crater run SCENE.toml -o DIR [--threads N] [--quiet]\n"
       "       crater run --resume DIR [SCENE.toml] [--threads N] [--quiet]\n\n"
       "Runs SCENE for its [time] steps or duration, or, with an [intruder], until the intruder\n"
       "rests or max_time. Writes into DIR: log.txt, scene.toml, intruder.csv, wall.csv,\n"
       "energy.csv, summary.csv (see docs/run-directory.md). Progress goes to stderr: redrawn\n"
       "on a terminal, a plain line every 10 s otherwise.\n\n"
       "  -o DIR        run directory (created; an earlier run's outputs in it are removed\n"
       "                first, other files kept)\n"
       "  --threads N   OpenMP threads (default: OMP_NUM_THREADS or all cores); results are\n"
       "                bitwise the same for any N\n"
       "  --quiet       nothing on the terminal (log.txt still written)\n"
       "  --resume DIR  go on with the run in DIR from its checkpoint (DIR/checkpoint.h5: taken\n"
       "                every [output] checkpoint_interval steps and when Ctrl-C or SIGTERM\n"
       "                stops the run), after a stop or a kill: intruder.csv, wall.csv,\n"
       "                energy.csv, run.h5 and vtu/ end byte for byte as a run never stopped,\n"
       "                the in-situ videos are continued. Refused, with the reason, for a run\n"
       "                that finished, a checkpoint of another crater binary or another scene\n"
       "                (SCENE, when given, must be DIR's), and a corrupt checkpoint\n\n"
       "Exit status 0 done, 1 a guard stopped the run (DIR/FAILED says why), 2 bad input,\n"
       "130 / 143 stopped by Ctrl-C / SIGTERM between two steps (outputs closed, DIR/FAILED,\n"
       "a checkpoint to resume from).\n\n"
       "Under mpirun or srun the run is shared among the ranks: each integrates the grains of\n"
       "one brick of the box (slabs along x in 2D, bricks over x and y in 3D; docs/parallel.md),\n"
       "and intruder.csv, wall.csv and summary.csv are those of the run on one rank to the\n"
       "byte; checkpoints are taken every\n"
       "[output] checkpoint_interval steps (not at a signal, which stops every rank) and --resume\n"
       "goes on from one on any number of ranks. run.h5, vtu/ and videos are written once, by\n"
       "rank 0; the energy ledger is not built over ranks: no energy.csv, no dissipated energy\n"
       "in the frames, a video of it refused.\n",
       cmd_run, UnderRanks::decomposed},
      {"sweep", "impacts at several speeds from one bed, with sweep.csv",
       "usage: crater sweep SCENE.toml --v0-over-va 0.008,0.015,0.03 -o DIR [--jobs N]\n"
       "       crater sweep SCENE.toml --v0 5,10,20 -o DIR\n"
       "       crater sweep --resume DIR [--jobs N]\n"
       "       mpirun -np K crater sweep ... --ranks-per-impact R\n\n"
       "Prepares (or loads) the scene's bed once, then runs one impact per speed, each in\n"
       "DIR/v0va_X (or DIR/v0_X) with the files of `crater run`, and writes DIR/sweep.csv\n"
       "(v0_over_va, v0 (m/s), b_study, b_measured, f_max (N), f_max_over_knd, time_to_peak (s),\n"
       "penetration_depth (m), stop_time (s), max_overlap_over_d, run_time (s)). Both cores are\n"
       "used: small beds run one impact per core, large ones one at a time on all cores\n"
       "(--jobs N overrides; a scene with [[video]] runs one impact at a time, its renderer\n"
       "using both cores). For Hertz, t_col and dt are taken at the fastest speed.\n"
       "Exit status 0 all done, 1 a run failed (its FAILED says why), 2 bad input; Ctrl-C or\n"
       "SIGTERM stops the runs between two steps, starts no new one and exits 130 / 143.\n\n"
       "--resume DIR goes on with the sweep in DIR (its scene and speeds from DIR/scene.toml and\n"
       "DIR/sweep_plan.txt): finished runs are kept, a stopped or killed run continues from its\n"
       "checkpoint as `crater run --resume` does, a run with none (not started, or stopped\n"
       "before its first) runs afresh; sweep.csv is written anew. A sweep whose runs all\n"
       "finished is refused.\n\n"
       "Under mpirun or srun the runs go over the MPI ranks, each run to the first worker free on\n"
       "any rank (mpirun -np 4 crater sweep ...: four at a time, one thread each where the cores\n"
       "are bound one per rank); rank 0 writes the sweep's log and sweep.csv (docs/parallel.md).\n"
       "--ranks-per-impact R (1 to K, K a multiple of R; default 1): the ranks form K/R groups\n"
       "of R, each impact shared among the ranks of one group as `mpirun -np R crater run` shares\n"
       "it (no energy.csv), the speeds dealt to the groups in turn; a guard stopping one impact\n"
       "stops every rank. A sweep begun with R > 1 resumes with R > 1, one begun without, without.\n",
       cmd_sweep, UnderRanks::spread},
      {"keys", "list every scene key with its units, default and allowed range",
       "usage: crater keys [--markdown]\n\nPrints the table of scene keys (docs/scenes.md is this table with prose).\n",
       cmd_keys, UnderRanks::rank0_alone},
      {"render", "draw runs off-screen into videos (force chains, displacement, velocity, ...)",
       kRenderHelp, cmd_render},
      {"analyze", "tables and plots of the observables of a run or sweep directory",
       "usage: crater analyze DIR [options]\n\n"
       "DIR is a run directory (intruder.csv, scene.toml; wall.csv, energy.csv, run.h5 when\n"
       "present), a sweep directory (sweep.csv and one run directory per speed), or with\n"
       "--realisations a directory of sweep directories (the same system on beds of different\n"
       "seeds: each analysed, and all pooled as bed realisations into DIR/plots/). Writes tidy\n"
       "CSV tables (units in the headers) and PNG plots into DIR/plots/ (and each run's plots/\n"
       "for a sweep), a report.txt, and prints the measured numbers. docs/analysis.md defines\n"
       "every quantity.\n\n"
       "options:\n"
       "  --bins N            2D orientation bins over [0, 2 pi) for the anisotropy (36)\n"
       "  --polar-bins N      3D: bands of equal solid angle (12)\n"
       "  --azimuthal-bins N  3D: azimuthal sectors (24)\n"
       "  --sigmas K          wall arrival: departure from the baseline in noise sigmas (5)\n"
       "  --depths A,B,...    drag-law depths in m below the launch height (default: 4 depths\n"
       "                      over 20-80% of the range between the deepest point any run reached\n"
       "                      in its peak transient and the shallowest run's final depth)\n"
       "  --depth-count N     number of default depths (4)\n"
       "  --smooth N          velocity moving-average half width in samples before a = dv/dt (5)\n"
       "  --fit-min X, --fit-max X   V0/V_a range of the peak-force power-law fit (all)\n"
       "  --confidence C      confidence level of the exponent interval (0.95)\n"
       "  --map-cells N       dissipation map cells across the box (60)\n"
       "  --stop-go-speed F   stop and go: spells count while moving down faster than F V0 (0.02)\n"
       "  --detrend-tcol N    wall vs intruder: running mean over N t_col removed before correlating (10)\n"
       "  --pulse-sigmas K    a force pulse: a fluctuation above K of its standard deviations (2)\n"
       "  --window-dp W       anisotropy window: grains within W D_p of the intruder's surface (3)\n"
       "  --bottom-dp H       bottom layers: grains whose reference centre is below H D_p (5)\n"
       "  --reversal-dp E     hysteresis of the bottom displacement's sign, in D_p (1e-4)\n"
       "  --lag-window-tcol N a_n against the intruder force: the first N t_col after impact (50)\n"
       "  --transient-fraction F drag law: a run's peak transient ends when a + g < F x its peak (0.5)\n"
       "  --realisations      DIR holds sweep directories of one system on different beds: pool them\n"
       "  --no-plots          tables only, no PNGs (no OpenGL context needed)\n",
       cmd_analyze},
  };
  return k;
}

}  // namespace crater

namespace {
void usage(FILE* out) {
  std::fprintf(out, "crater %s: high-speed impact on granular media (DEM, off-screen rendering, analysis)\n\n"
                    "usage: crater [--help] [--version] COMMAND [ARGS]\n\ncommands:\n", CRATER_VERSION);
  for (const auto& c : crater::commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`crater COMMAND --help` describes a command. Scene keys: docs/scenes.md.\n");
}
}  // namespace

namespace {
int run_command(int argc, char** argv) {
  namespace ranks = crater::ranks;
  if (argc < 2) { if (ranks::root()) usage(stderr); return crater::kExitBadInput; }
  std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") { if (ranks::root()) usage(stdout); return 0; }
  if (first == "--version" || first == "-V") { if (ranks::root()) std::printf("crater %s\n", CRATER_VERSION); return 0; }
  for (const auto& c : crater::commands()) {
    if (first != c.name) continue;
    std::vector<std::string> args(argv + 2, argv + argc);
    for (const auto& a : args)
      if (a == "--help" || a == "-h") { if (ranks::root()) std::fputs(c.help, stdout); return 0; }
    if (ranks::size() > 1 && c.under_ranks == crater::UnderRanks::refuse) {
      if (ranks::root())
        std::fprintf(stderr,
                     "crater %s: error: one %s runs on one rank and mpirun started %d: start it without mpirun, its "
                     "OpenMP threads use the node's cores; crater run shares one run among MPI ranks, crater sweep and "
                     "crater prepare --seeds spread their runs over them\n",
                     c.name, first == "render" ? "rendering" : "analysis", ranks::size());
      return crater::kExitBadInput;
    }
    if (ranks::size() > 1 && c.under_ranks == crater::UnderRanks::rank0_alone && !ranks::root()) return 0;
    int status;
    try {
      status = c.run(args);
    } catch (const std::exception& e) {
      status = dynamic_cast<const crater::InputError*>(&e) ? crater::kExitBadInput : crater::kExitRunFailed;
      if (ranks::size() == 1) {
        std::fprintf(stderr, "crater %s: error: %s\n", c.name, e.what());
      } else {
        // The other ranks may be waiting on this one: every rank is stopped. An error in the
        // input stops every rank alike, and rank 0 says it once: the others wait 3 s for
        // rank 0's stop to end them first, and speak only if it does not (their own error).
        if (!ranks::root()) std::this_thread::sleep_for(std::chrono::seconds(3));
        std::fprintf(stderr, "crater %s: error: %s%s\n", c.name, e.what(),
                     ranks::root() ? "" : (" (rank " + std::to_string(ranks::rank()) + ")").c_str());
        ranks::abort_all(status);
      }
    }
    // Stopped by Ctrl-C or SIGTERM (sim/interrupt.hpp): the shell's convention.
    if (const int sig = crater::interrupt_signal()) return 128 + sig;
    return status;
  }
  if (ranks::root()) std::fprintf(stderr, "crater: unknown command '%s'; run `crater --help` for the list\n", first.c_str());
  return crater::kExitBadInput;
}
}  // namespace

int main(int argc, char** argv) {
  crater::hdf5::no_shutdown_at_exit();  // before any HDF5 call (io/hdf5_file.hpp says why)
  try {
    crater::ranks::start(&argc, &argv);  // joins MPI when mpirun or srun started crater
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crater: error: %s\n", e.what());
    crater::ranks::abort_all(crater::kExitRunFailed);
  }
  const int status = run_command(argc, argv);
  crater::ranks::finish();
  return status;
}
