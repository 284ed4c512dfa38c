#include "render/arrow_glyph.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

void add_arrow(StickLayer& layer, const double* tail, const double* vector, const double* view_normal,
               double radius, double head_max, double scalar) {
  const double length = std::sqrt(vector[0] * vector[0] + vector[1] * vector[1] + vector[2] * vector[2]);
  if (!(length > 0)) return;
  const double tip[3] = {tail[0] + vector[0], tail[1] + vector[1], tail[2] + vector[2]};
  layer.add(tail, tip, radius, scalar);
  const double u[3] = {vector[0] / length, vector[1] / length, vector[2] / length};
  // side = u x view_normal: in the screen plane, perpendicular to the arrow.
  double side[3] = {u[1] * view_normal[2] - u[2] * view_normal[1], u[2] * view_normal[0] - u[0] * view_normal[2],
                    u[0] * view_normal[1] - u[1] * view_normal[0]};
  const double s = std::sqrt(side[0] * side[0] + side[1] * side[1] + side[2] * side[2]);
  if (!(s > 1e-9)) return;  // pointing at the camera: the shaft alone
  const double head = std::min(0.3 * length, head_max);
  for (double sign : {-1.0, 1.0}) {
    double barb[3];
    for (int k = 0; k < 3; ++k) barb[k] = tip[k] - head * u[k] + sign * 0.5 * head * side[k] / s;
    layer.add(barb, tip, radius, scalar);
  }
}

}  // namespace crater
