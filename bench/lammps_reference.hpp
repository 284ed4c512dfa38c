#pragma once
// Runs the Debian `lmp` on a LAMMPS data file with crater's contact parameters, for parity
// tests and benchmarks: writes the input script, runs it, reads the final dump back.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "sim/engine_config.hpp"
#include "sim/scene.hpp"

namespace crater::testing {

struct LammpsRun {
  int dimension = 2;
  ContactLaw law = ContactLaw::hooke;
  MassModel mass_model = MassModel::sphere;  // disc: fix nve/sphere disc (the data file holds the masses)
  EngineConfig config;            // k, gamma, mu, dt, gravity, box, skin
  std::string data_file;
  std::string work_dir;
  long steps = 1000;
  int ranks = 1;                  // mpirun -np
  std::string extra;              // appended to the input before `run`
  bool multi = false;             // neighbor multi: bins per type, for a large intruder
  bool final_dump = true;         // dump every atom at the last step
};

struct LammpsAtom {
  double x[3], v[3], w[3], f[3];
  double mass, diameter;  // kg, m
};

struct LammpsResult {
  std::map<long long, LammpsAtom> atoms;  // by id, at the last step
  std::array<double, 3> wall_force{};     // force of the grains on the bottom wall, N
  double loop_seconds = 0;                // LAMMPS "Loop time"
  std::string log;
};

bool lammps_available();
// Throws std::runtime_error with LAMMPS's output if it fails.
LammpsResult run_lammps(const LammpsRun& run);
// Runs a complete LAMMPS input (written to WORK_DIR/in.crater) and reads the log, the thermo
// row at `steps` of a compute `wf` of wall forces if the input has one, and, with
// final_dump, the atoms final.dump holds at `steps` (final_dump_commands() writes it).
LammpsResult run_lammps_input(const std::string& input, const std::string& work_dir, long steps, int ranks = 1,
                              bool final_dump = true);
// dump every atom at step `steps` (id x y z vx vy vz omegax omegay omegaz fx fy fz mass
// diameter, full precision) into final.dump.
std::string final_dump_commands(long steps);
std::string lammps_input(const LammpsRun& run);

}  // namespace crater::testing
