#include "render/colour_scale.hpp"

#include <cmath>

#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkTextProperty.h>

namespace crater {

namespace {
struct Stop {
  double x, r, g, b;
};
// Control points of matplotlib's perceptually uniform maps (sampled at 9 points) and
// of Moreland's cool-warm diverging map; interpolated in Lab space.
constexpr Stop kInferno[] = {{0.0, 0.001, 0.000, 0.014}, {0.125, 0.122, 0.047, 0.283}, {0.25, 0.335, 0.060, 0.428},
                             {0.375, 0.530, 0.134, 0.422}, {0.5, 0.729, 0.212, 0.333}, {0.625, 0.891, 0.329, 0.203},
                             {0.75, 0.976, 0.530, 0.048}, {0.875, 0.964, 0.765, 0.154}, {1.0, 0.988, 0.998, 0.645}};
constexpr Stop kViridis[] = {{0.0, 0.267, 0.005, 0.329}, {0.125, 0.283, 0.141, 0.458}, {0.25, 0.254, 0.265, 0.530},
                             {0.375, 0.207, 0.372, 0.553}, {0.5, 0.164, 0.471, 0.558}, {0.625, 0.128, 0.567, 0.551},
                             {0.75, 0.135, 0.659, 0.518}, {0.875, 0.478, 0.821, 0.318}, {1.0, 0.993, 0.906, 0.144}};
constexpr Stop kGrey[] = {{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}};
constexpr Stop kCoolWarm[] = {{0.0, 0.230, 0.299, 0.754}, {0.5, 0.865, 0.865, 0.865}, {1.0, 0.706, 0.016, 0.150}};

template <std::size_t N>
void fill(vtkLookupTable* table, const Stop (&stops)[N], bool lab) {
  vtkNew<vtkColorTransferFunction> ctf;
  if (lab) ctf->SetColorSpaceToLab();
  for (const Stop& s : stops) ctf->AddRGBPoint(s.x, s.r, s.g, s.b);
  const int n = table->GetNumberOfTableValues();
  for (int i = 0; i < n; ++i) {
    double rgb[3];
    ctf->GetColor(static_cast<double>(i) / (n - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
}
}  // namespace

vtkSmartPointer<vtkLookupTable> make_lookup_table(ColourMap map) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(256);
  table->Build();
  switch (map) {
    case ColourMap::inferno: fill(table, kInferno, true); break;
    case ColourMap::viridis: fill(table, kViridis, true); break;
    case ColourMap::grey: fill(table, kGrey, false); break;
    case ColourMap::coolwarm: fill(table, kCoolWarm, true); break;
  }
  // vtkLookupTable clamps values outside the range to the end colours.
  return table;
}

vtkSmartPointer<vtkLookupTable> make_solid_table(double r, double g, double b) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(1);
  table->SetTableRange(0, 1);
  table->Build();
  table->SetTableValue(0, r, g, b, 1.0);
  return table;
}

vtkSmartPointer<vtkScalarBarActor> make_colour_bar(vtkLookupTable* table, const std::string& title,
                                                   bool dark_background, int font_px) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  // "name (unit)" on two lines: narrow viewports would clip one long line.
  std::string two_lines = title;
  if (const auto paren = two_lines.find(" ("); paren != std::string::npos) two_lines[paren] = '\n';
  bar->SetTitle(two_lines.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->SetOrientationToVertical();
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  // Labels left of the bar, so that they stay inside narrow (side-by-side) viewports.
  bar->SetTextPositionToPrecedeScalarBar();
  bar->GetPositionCoordinate()->SetValue(0.85, 0.12);
  bar->SetWidth(0.13);
  bar->SetHeight(0.7);
  bar->SetBarRatio(0.3);
  bar->UnconstrainedFontSizeOn();
  const double c = dark_background ? 1.0 : 0.0;
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(c, c, c);
    p->SetFontSize(font_px);
    p->ShadowOff();
    p->BoldOff();
    p->ItalicOff();
  }
  return bar;
}

void label_log_decades(vtkScalarBarActor* bar) {
  auto* table = vtkLookupTable::SafeDownCast(bar->GetLookupTable());
  if (!table || !table->UsingLogScale()) return;
  const double lo = table->GetRange()[0], hi = table->GetRange()[1];
  auto labels = vtkSmartPointer<vtkDoubleArray>::New();
  if (lo > 0 && hi > lo)
    for (double decade = std::pow(10.0, std::floor(std::log10(lo))); decade <= hi; decade *= 10)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * decade;
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) labels->InsertNextValue(v);
      }
  if (labels->GetNumberOfTuples() < 2) {
    bar->UseCustomLabelsOff();
    bar->SetLabelFormat("%.3g");
    return;
  }
  bar->SetCustomLabels(labels);
  bar->UseCustomLabelsOn();
  // (VTK 9.1 places custom labels a few pixels into the bar; the spaces keep them beside it)
  bar->SetLabelFormat("%.3g  ");
}

}  // namespace crater
