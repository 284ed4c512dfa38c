#include "png_check.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace crater::test {

std::size_t PngImage::count(const std::array<std::uint8_t, 3>& colour, int tolerance) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    if (std::abs(rgb[i] - colour[0]) <= tolerance && std::abs(rgb[i + 1] - colour[1]) <= tolerance &&
        std::abs(rgb[i + 2] - colour[2]) <= tolerance)
      ++n;
  return n;
}

std::size_t PngImage::distinct_colours() const {
  std::set<std::uint32_t> s;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) s.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  return s.size();
}

PngImage read_png(const std::string& path) {
  PngImage img;
  // The PNG signature first: VTK's reader would also read other formats it recognises.
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(sig, sig + 8, png)) return img;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  img.width = dims[0];
  img.height = dims[1];
  img.components = data->GetNumberOfScalarComponents();
  if (img.components < 3) return img;
  const auto* p = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int i = 0; i < img.width * img.height; ++i)
    for (int c = 0; c < 3; ++c) img.rgb.push_back(p[i * img.components + c]);
  img.valid = true;
  return img;
}

}  // namespace crater::test
