#include "render/frame_labels.hpp"

namespace crater {

FrameLabels labels_from(const std::string& title, const DerivedParameters* derived) {
  FrameLabels l;
  l.title = title;
  if (derived && derived->has_intruder) {
    l.has_impact = true;
    l.v0_over_va = derived->v0_over_va;
    l.b = derived->b_study;
  }
  return l;
}

}  // namespace crater
