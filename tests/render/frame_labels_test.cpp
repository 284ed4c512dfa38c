// The frame's label (title, V0/V_a, B) comes from what the run used: an archive's own
// derived parameters win over the scene text it holds (a sweep's older archives hold the
// sweep's scene, whose speed is not the run's); without them, from the scene text.
#include <gtest/gtest.h>

#include <string>

#include "render/render_job.hpp"
#include "sim/scene.hpp"

using namespace crater;

namespace {

const char* kScene = R"(
[scene]
name = "label test"
dimension = 2
[grains]
count = 100
diameters = [0.2]
density = 1.0
[box]
width = 2.0
height = 10.0
[contact]
k_n = 2.0e5
gamma_n = 600.0
mu = 0.5
[intruder]
diameter_over_dp = 4
v0_over_va = 0.03
)";

class FakeSource final : public SnapshotSource {
 public:
  FakeSource(std::string text, bool with_derived, double v0_over_va) : text_(std::move(text)), with_(with_derived) {
    derived_.has_intruder = true;
    derived_.v0_over_va = v0_over_va;
    derived_.b_study = 0.1;
  }
  std::size_t frame_count() const override { return 0; }
  Snapshot read(std::size_t) const override { return {}; }
  std::string scene_text() const override { return text_; }
  bool has_derived() const override { return with_; }
  DerivedParameters derived() const override { return derived_; }

 private:
  std::string text_;
  bool with_;
  DerivedParameters derived_;
};

}  // namespace

TEST(FrameLabels, TheArchiveDerivedParametersWinOverItsSceneText) {
  const FrameLabels l = labels_for_source(FakeSource(kScene, true, 0.0254), "fallback");
  EXPECT_EQ(l.title, "label test");
  ASSERT_TRUE(l.has_impact);
  EXPECT_DOUBLE_EQ(l.v0_over_va, 0.0254);
  EXPECT_DOUBLE_EQ(l.b, 0.1);
}

TEST(FrameLabels, FromTheSceneTextWithoutDerivedParameters) {
  const FrameLabels l = labels_for_source(FakeSource(kScene, false, 0.0), "fallback");
  EXPECT_EQ(l.title, "label test");
  ASSERT_TRUE(l.has_impact);
  EXPECT_DOUBLE_EQ(l.v0_over_va, 0.03);
  EXPECT_NEAR(l.b, 3.937 * 0.03, 0.001);
}

TEST(FrameLabels, TitleAloneForASourceWithNeither) {
  const FrameLabels l = labels_for_source(FakeSource("", false, 0.0), "dump.lammpstrj");
  EXPECT_EQ(l.title, "dump.lammpstrj");
  EXPECT_FALSE(l.has_impact);
}
