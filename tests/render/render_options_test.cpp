// Bad options are refused before any work, naming the option and what is allowed.
#include <string>

#include <gtest/gtest.h>

#include "render/render_options.hpp"
#include "sim/scene.hpp"
#include "tests/io/expect_input_error.hpp"

using namespace crater;

namespace {
template <class F>
std::string message_of(F f) {
  return crater::testing::input_error_message(f);
}
}  // namespace

TEST(RenderOptions, UnknownViewNamesTheOptionAndTheAllowedViews) {
  const std::string m = message_of([] { parse_view_kind("force-chain", "--view"); });
  EXPECT_NE(m.find("--view"), std::string::npos) << m;
  EXPECT_NE(m.find("force-chains, displacement, velocity, quantity, photoelastic"), std::string::npos) << m;
}

TEST(RenderOptions, OddFrameSizeIsRefused) {
  const std::string m = message_of([] {
    int w, h;
    parse_frame_size("1921x1080", w, h);
  });
  EXPECT_NE(m.find("--size"), std::string::npos) << m;
  EXPECT_NE(m.find("even"), std::string::npos) << m;
  EXPECT_NE(message_of([] { int w, h; parse_frame_size("big", w, h); }).find("WIDTHxHEIGHT"), std::string::npos);
}

TEST(RenderOptions, DefaultsAreValid) {
  RenderOptions o;
  EXPECT_NO_THROW(o.validate());
  EXPECT_EQ(o.width, 1920);
  EXPECT_EQ(o.height, 1080);
  EXPECT_EQ(o.magnify, 40.0);
  o.quantity = "temperature";
  EXPECT_THROW(o.validate(), InputError);
}
