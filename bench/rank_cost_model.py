#!/usr/bin/env python3
"""BENCHMARKS.md section 9: a cost model of one impact over many MPI ranks, from what
bench/rank_memory.sh and bench/decomposition.sh measure on one node, projected to 10^7 and
10^8 grains on 64-1024 ranks. Every input is a command-line value (defaults: the 3D
measurements of BENCHMARKS.md section 9); the printed table is the model's, not a measurement.

Per step on a rank, for bricks of equal size: slabs along x (2D, or 3D on a prime rank count)
or bricks over x and y (what crater picks in 3D: the nearest to squares, sim/brick_geometry.hpp):
  compute  t_c (N/P + kappa G)         t_c: s per owned grain-step (measured over 2 ranks,
                                       which includes the ghosts' share at that size);
                                       kappa: a ghost's cost against an owned grain's (1: it is
                                       integrated and its pairs evaluated like one)
  halo     2 (alpha + b_g G/2 / beta)  the ghost refresh from the neighbouring bricks
  reduce   2 alpha log2 P              the rebuild test's maximum and the intruder's shares
  cells    t_cell C / n_b              the whole box's cell grid, binned at every list build
                                       (every n_b steps), C cells on every rank
G, the ghosts of a rank, is the grains within the reach of its two faces: g_face per metre of
face (measured) times the face length: for slabs the bed's depth, twice, whatever P; for
bricks over x and y four faces of the side sqrt(A/P).
Memory per rank: m_grain bytes per grain held (owned and ghosts, measured over 2 ranks) plus
the cell grid (24 bytes a cell) plus the whole bed as every rank reads it at the start
(m_read bytes per grain of the run, transient).
"""
import argparse
import math

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
p.add_argument("--t-c", type=float, default=296e-9, help="s per owned grain-step (3D: 2 ranks, 250000 spheres, 6.75e6 atom-steps/s)")
p.add_argument("--kappa", type=float, default=1.0, help="a ghost's cost relative to an owned grain's")
p.add_argument("--ghosts-per-metre", type=float, default=362.0, help="ghosts per metre of a slab face (3D: 4337-4363 ghosts per rank, two 6 m faces)")
p.add_argument("--areal-density", type=float, default=1389.0, help="grains per m^2 of bed (3D reference: 50000 on 6 m x 6 m)")
p.add_argument("--bed-height", type=float, default=9.2, help="m, the bed's height (cells up to it)")
p.add_argument("--cell", type=float, default=0.26, help="m, the lists' cell edge, 2 r_max + skin (3D reference: 0.2 + 0.06)")
p.add_argument("--ghost-bytes", type=float, default=72.0, help="bytes per ghost refreshed (3D: x, v, spin)")
p.add_argument("--alpha", type=float, default=2e-6, help="s, network latency (assumed: InfiniBand-class)")
p.add_argument("--beta", type=float, default=10e9, help="bytes/s, network bandwidth per rank (assumed)")
p.add_argument("--t-cell", type=float, default=1e-9, help="s per cell and list build (assumed: a few stores)")
p.add_argument("--steps-per-build", type=float, default=100.0, help="steps between list builds (reference impacts: 81 in 2D, 125 in 3D)")
p.add_argument("--grain-bytes", type=float, default=1800.0,
               help="bytes per grain held (3D over 2 ranks: 267-271 MB (MiB) at the end, less the 47 MB of a process with a 240-grain run, over 125000 owned and 4350 ghosts)")
p.add_argument("--read-bytes", type=float, default=390.0,
               help="bytes per grain of the run, the bed as read whole at the start (3D, one rank: 469 MB at the peak, 376 MB at the end, over 250000)")
a = p.parse_args()


def row(n, ranks, bricks):
    area = n / a.areal_density
    side = math.sqrt(area)  # a square bed
    owned = n / ranks
    if bricks:
        ghosts = 4 * a.ghosts_per_metre * math.sqrt(area / ranks)
    else:
        ghosts = 2 * a.ghosts_per_metre * side
    compute = a.t_c * (owned + a.kappa * ghosts)
    halo = 2 * (a.alpha + a.ghost_bytes * ghosts / 2 / a.beta)
    reduce = 2 * a.alpha * math.log2(ranks)
    cells = (side / a.cell) ** 2 * math.ceil(a.bed_height / a.cell)
    grid = a.t_cell * cells / a.steps_per_build
    step = compute + halo + reduce + grid
    ideal = a.t_c * owned
    memory = a.grain_bytes * (owned + ghosts) + 24 * cells
    return owned, ghosts, step, ideal / step, memory, a.read_bytes * n


print("| grains | ranks | decomposition | owned per rank | ghosts per rank | step (ms) | efficiency | memory per rank (GB) | bed read whole (GB, at the start) |")
print("|---|---|---|---|---|---|---|---|---|")
for n in (1e7, 1e8):
    for ranks in (64, 256, 1024):
        for bricks in (False, True):
            owned, ghosts, step, eff, mem, read = row(n, ranks, bricks)
            print(f"| {n:.0e} | {ranks} | {'bricks over x and y' if bricks else 'slabs along x'} | {owned:.3g} | {ghosts:.3g} | "
                  f"{step * 1e3:.3g} | {eff:.2f} | {mem / 1e9:.2g} | {read / 1e9:.2g} |")
