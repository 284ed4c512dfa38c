#pragma once
// An arrow as three sticks: the shaft from the tail along the vector, and two barbs at the
// tip, in the plane spanned by the vector and the screen (so the head is seen flat on).
#include "render/stick_layer.hpp"

namespace crater {

// tail, vector in metres (3 doubles); view_normal: unit vector toward the camera;
// radius: shaft radius (m). Head length is 30% of the arrow, at most 1.5 D_p-sized `head_max`.
void add_arrow(StickLayer& layer, const double* tail, const double* vector, const double* view_normal,
               double radius, double head_max, double scalar);

}  // namespace crater
