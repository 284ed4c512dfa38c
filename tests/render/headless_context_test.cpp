// The headless context must work with no X server: DISPLAY unset, VTK initialised
// (glewInit accepted), OpenGL >= 3.2, and a cleared frame reads back in the clear colour.
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "render/headless_context.hpp"

TEST(HeadlessContext, InitialisesWithoutDisplay) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  crater::HeadlessContext ctx(64, 32);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 0.0);
  ctx.window()->AddRenderer(renderer);
  ctx.window()->Render();
  EXPECT_TRUE(ctx.initialised());
  const int version = ctx.gl_major() * 10 + ctx.gl_minor();
  EXPECT_GE(version, 32) << ctx.gl_major() << "." << ctx.gl_minor();
  EXPECT_NE(ctx.capabilities().find("llvmpipe"), std::string::npos) << ctx.capabilities();
  RecordProperty("opengl", std::to_string(ctx.gl_major()) + "." + std::to_string(ctx.gl_minor()));
  std::vector<std::uint8_t> rgb;
  ctx.read_rgb(rgb);
  ASSERT_EQ(rgb.size(), 64u * 32u * 3u);
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 0);
  EXPECT_EQ(rgb[2], 0);
}
