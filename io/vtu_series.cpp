// read_vtu_series(): the PVD index and each frame, read with VTK's XML reader; VTK's own
// error messages are caught (not printed) and reported in the InputError.
#include "io/vtu_series.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <filesystem>

#include "io/pvd_index.hpp"
#include "sim/scene.hpp"

namespace crater {

namespace {

// Keeps the first line of the first error VTK reports.
void keep_first_error(vtkObject*, unsigned long, void* client, void* call) {
  auto* message = static_cast<std::string*>(client);
  if (!message->empty() || !call) return;
  std::string text = static_cast<const char*>(call);
  // VTK messages read "ERROR: In FILE, line N\nvtkClass (0x..): what"; keep "what".
  if (const auto colon = text.rfind("): "); colon != std::string::npos) text = text.substr(colon + 3);
  text.erase(std::remove(text.begin(), text.end(), '\n'), text.end());
  *message = text.empty() ? "unknown VTK error" : text;
}

}  // namespace

VtuSeries read_vtu_series(const std::string& dir) {
  namespace fs = std::filesystem;
  VtuSeries series;
  series.pvd = fs::is_directory(dir) ? (fs::path(dir) / "run.pvd").string() : dir;
  if (!fs::exists(series.pvd)) throw InputError(series.pvd + ": no such PVD index");
  const fs::path base = fs::path(series.pvd).parent_path();
  for (const PvdEntry& entry : read_pvd(series.pvd)) {
    const fs::path file = base / entry.file;
    if (!fs::exists(file))
      throw InputError(series.pvd + ": lists frame " + entry.file + " (t = " + std::to_string(entry.time) + " s), which is missing");
    if (!series.frames.empty() && entry.time < series.frames.back().time)
      throw InputError(series.pvd + ": frame " + entry.file + " goes back in time");
    std::string error;
    vtkNew<vtkCallbackCommand> on_error;
    on_error->SetCallback(keep_first_error);
    on_error->SetClientData(&error);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, on_error);
    reader->AddObserver(vtkCommand::WarningEvent, on_error);
    reader->SetFileName(file.c_str());
    if (!reader->CanReadFile(file.c_str())) throw InputError(file.string() + ": not a VTU file (listed in " + series.pvd + ")");
    reader->Update();
    if (!error.empty() || reader->GetErrorCode() != 0 || !reader->GetOutput())
      throw InputError(file.string() + ": unreadable VTU (" + (error.empty() ? std::string("VTK read error") : error) + ")");
    series.frames.push_back({entry.time, file.string(), reader->GetOutput()->GetNumberOfPoints(), reader->GetOutput()->GetNumberOfCells()});
  }
  return series;
}

}  // namespace crater
