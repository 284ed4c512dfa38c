// VTU series: read back with VTK's XML reader (counts, array names and values, contact
// cells joining the right grains, wall contacts), run.pvd valid after every frame,
// missing or broken frames refused. ParaView itself renders the state script in
// paraview_state_test.cpp.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/synthetic_frame.hpp"
#include "io/vtu_series.hpp"
#include "io/vtu_sink.hpp"
#include "sim/scene.hpp"
#include "tests/io/expect_input_error.hpp"
#include "tests/io/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace crater;
using crater::testing::ScratchDir;
using crater::testing::expect_input_error;

namespace {

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void check_frame(const vtkSmartPointer<vtkUnstructuredGrid>& grid, const Snapshot& s) {
  const vtkIdType n = static_cast<vtkIdType>(s.particle_count()), m = static_cast<vtkIdType>(s.contact_count());
  vtkIdType wall_contacts = 0;
  for (auto j : s.contact_j) wall_contacts += j == kWallIndex;
  ASSERT_GT(wall_contacts, 0);
  ASSERT_EQ(grid->GetNumberOfPoints(), n + wall_contacts);
  ASSERT_EQ(grid->GetNumberOfCells(), n + m);

  vtkPointData* pd = grid->GetPointData();
  for (const char* name : {"radius", "velocity", "displacement", "omega", "id", "speed", "kind", "dissipated"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  vtkCellData* cd = grid->GetCellData();
  for (const char* name : {"force", "force_normal", "force_tangential", "f_over_mean", "is_wall_contact", "cell_kind", "overlap", "sliding"})
    ASSERT_NE(cd->GetArray(name), nullptr) << name;
  EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
  EXPECT_EQ(cd->GetArray("force")->GetNumberOfComponents(), 3);

  std::size_t intruders = 0;
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(p[a], s.position[3 * i + a]);
      ASSERT_EQ(pd->GetArray("velocity")->GetComponent(i, a), s.velocity[3 * i + a]);
      ASSERT_EQ(pd->GetArray("omega")->GetComponent(i, a), s.omega[3 * i + a]);
      ASSERT_EQ(pd->GetArray("displacement")->GetComponent(i, a), s.displacement[3 * i + a]);
    }
    ASSERT_EQ(pd->GetArray("radius")->GetTuple1(i), s.radius[i]);
    ASSERT_EQ(pd->GetArray("id")->GetTuple1(i), static_cast<double>(s.id[i]));
    ASSERT_EQ(pd->GetArray("kind")->GetTuple1(i), static_cast<double>(s.kind[i]));
    const double* v = &s.velocity[3 * i];
    ASSERT_NEAR(pd->GetArray("speed")->GetTuple1(i), std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 1e-15);
    intruders += pd->GetArray("kind")->GetTuple1(i) == 1;
    ASSERT_EQ(grid->GetCellType(i), VTK_VERTEX);
  }
  EXPECT_EQ(intruders, 1u);

  const int up = s.dimension == 3 ? 2 : 1;
  double sum_f_over_mean = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < m; ++c) {
    const vtkIdType cell = n + c;
    ASSERT_EQ(grid->GetCellType(cell), VTK_LINE);
    grid->GetCellPoints(cell, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 2);
    ASSERT_EQ(ids->GetId(0), s.contact_i[c]);
    const bool wall = s.contact_j[c] == kWallIndex;
    ASSERT_EQ(cd->GetArray("is_wall_contact")->GetTuple1(cell), wall ? 1.0 : 0.0);
    ASSERT_EQ(cd->GetArray("cell_kind")->GetTuple1(cell), wall ? 2.0 : 1.0);
    if (wall) {
      const vtkIdType foot = ids->GetId(1);
      ASSERT_GE(foot, n);
      EXPECT_EQ(pd->GetArray("kind")->GetTuple1(foot), 2.0);
      double p[3];
      grid->GetPoint(foot, p);
      for (int a = 0; a < 3; ++a) ASSERT_EQ(p[a], a == up ? s.box_lo[up] : s.position[3 * s.contact_i[c] + a]);
    } else {
      ASSERT_EQ(ids->GetId(1), s.contact_j[c]);
    }
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(cd->GetArray("force_normal")->GetComponent(cell, a), s.force_normal[3 * c + a]);
      ASSERT_EQ(cd->GetArray("force_tangential")->GetComponent(cell, a), s.force_tangential[3 * c + a]);
      ASSERT_EQ(cd->GetArray("force")->GetComponent(cell, a), s.force_normal[3 * c + a] + s.force_tangential[3 * c + a]);
    }
    ASSERT_EQ(cd->GetArray("overlap")->GetTuple1(cell), s.overlap[c]);
    sum_f_over_mean += cd->GetArray("f_over_mean")->GetTuple1(cell);
  }
  EXPECT_NEAR(sum_f_over_mean / static_cast<double>(m), 1.0, 1e-12);
}

}  // namespace

TEST(VtuSink, SeriesReadsBackWithVtk2D) {
  ScratchDir dir;
  const fs::path vtu = dir / "vtu";
  VtuSink sink(100, vtu.string());
  std::vector<Snapshot> frames;
  for (int f = 0; f < 3; ++f) {
    frames.push_back(make_synthetic_frame(2, 1000, f, 100 * f));
    sink.write(frames.back());
    // The index is valid after every frame.
    EXPECT_EQ(read_vtu_series(vtu.string()).frames.size(), static_cast<std::size_t>(f + 1));
  }
  const VtuSeries series = read_vtu_series(vtu.string());
  ASSERT_EQ(series.frames.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(series.frames[f].time, frames[f].time);
    EXPECT_EQ(fs::path(series.frames[f].path).filename(), "frame_00000" + std::to_string(f) + ".vtu");
    check_frame(read_vtu(series.frames[f].path), frames[f]);
  }
  const std::string text = slurp(series.frames[0].path);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("encoding=\"raw\""), std::string::npos);
  EXPECT_FALSE(fs::exists(vtu / "run.pvd.part"));
}

TEST(VtuSink, SeriesReadsBackWithVtk3DEveryCompression) {
  for (VtuCompression compression : {VtuCompression::none, VtuCompression::zlib, VtuCompression::lz4}) {
    ScratchDir dir;
    VtuSink sink(1, (dir / "vtu").string(), compression);
    const Snapshot frame = make_synthetic_frame(3, 2700, 7, 500);
    sink.write(frame);
    const VtuSeries series = read_vtu_series((dir / "vtu" / "run.pvd").string());
    ASSERT_EQ(series.frames.size(), 1u);
    check_frame(read_vtu(series.frames[0].path), frame);
  }
}

TEST(VtuSink, RunDirectoryFromRunInfo) {
  ScratchDir dir;
  VtuSink sink(10);
  sink.begin(RunInfo{nullptr, nullptr, dir.path().string()});
  sink.write(make_synthetic_frame(2, 200, 1));
  EXPECT_TRUE(fs::exists(dir / "vtu" / "run.pvd"));
  EXPECT_TRUE(fs::exists(dir / "vtu" / "frame_000000.vtu"));
  EXPECT_TRUE(fs::exists(dir / "vtu" / "crater_state.py"));
}

TEST(VtuSeries, MissingFrameIsNamed) {
  ScratchDir dir;
  VtuSink sink(1, dir.path().string());
  for (int f = 0; f < 3; ++f) sink.write(make_synthetic_frame(2, 200, f, f));
  fs::remove(dir / "frame_000001.vtu");
  expect_input_error([&] { read_vtu_series(dir.path().string()); }, {"run.pvd", "frame_000001.vtu", "missing"});
}

TEST(VtuSeries, BrokenFrameAndIndexAreRefused) {
  ScratchDir dir;
  VtuSink sink(1, dir.path().string());
  for (int f = 0; f < 2; ++f) sink.write(make_synthetic_frame(2, 500, f, f));
  const fs::path frame = dir / "frame_000001.vtu";
  fs::resize_file(frame, fs::file_size(frame) / 2);
  expect_input_error([&] { read_vtu_series(dir.path().string()); }, {(dir / "frame_000001.vtu").string(), "unreadable VTU"});
  std::ofstream(dir / "run.pvd") << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"0\"";
  EXPECT_THROW(read_vtu_series(dir.path().string()), InputError);
  EXPECT_THROW(read_vtu_series((dir / "nothing").string()), InputError);
}
