#include "render/png_still.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>

namespace crater {

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::runtime_error("write_png: " + path + ": frame buffer does not match its size");
  // Written as PATH.part and renamed when whole, as the videos are: a failed write leaves
  // no PNG that could pass for the frame.
  const std::string part = path + ".part";
  {
    std::ofstream probe(part, std::ios::binary);
    if (!probe) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(image->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  // VTK images start at the bottom row.
  for (int y = 0; y < height; ++y)
    std::memcpy(dst + static_cast<std::size_t>(height - 1 - y) * row, rgb.data() + static_cast<std::size_t>(y) * row, row);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(part.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0) {
    std::remove(part.c_str());
    throw std::runtime_error("cannot write " + path);
  }
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(part.c_str());
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(e));
  }
}

}  // namespace crater
