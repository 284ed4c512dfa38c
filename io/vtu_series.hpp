#pragma once
// Checks a VTU series as ParaView would meet it: run.pvd parses, every frame it lists
// exists and parses as VTU. Used by tests and by `crater` to validate a run directory.
#include <string>
#include <vector>

#include <vtkType.h>

namespace crater {

struct VtuSeriesFrame {
  double time = 0;             // s
  std::string path;            // the .vtu file
  vtkIdType points = 0, cells = 0;
};

struct VtuSeries {
  std::string pvd;             // the index read
  std::vector<VtuSeriesFrame> frames;
};

// dir: a directory holding run.pvd (e.g. RUN_DIR/vtu), or a .pvd file. Throws InputError
// naming the file and what is wrong: missing index, a listed frame missing, unreadable.
VtuSeries read_vtu_series(const std::string& dir);

}  // namespace crater
