#pragma once
// Colour maps shared by the views and their colour bars, so that a drawn colour and the
// bar beside it come from one vtkLookupTable.
#include <string>

#include <vtkLookupTable.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>

namespace crater {

enum class ColourMap { inferno, viridis, grey, coolwarm };

// 256-entry table; range set later with SetTableRange (or SetScaleToLog10 for log).
vtkSmartPointer<vtkLookupTable> make_lookup_table(ColourMap map);
// One-colour table (all scalars map to rgb), for faint grains and solid sticks.
vtkSmartPointer<vtkLookupTable> make_solid_table(double r, double g, double b);
// Vertical bar at the right edge of its viewport; title carries the units, e.g. "|f| (N)";
// font_px: its labels' size in pixels.
vtkSmartPointer<vtkScalarBarActor> make_colour_bar(vtkLookupTable* table, const std::string& title,
                                                   bool dark_background, int font_px);
// A bar of a log-scale table labelled at the 1-2-5 values of each decade in its range (0.1,
// 0.2, 0.5, 1, 2, ...) rather than at evenly spaced logarithms (0.271, 0.732, ...); for a
// range that changes from frame to frame, call it after each change. Linear tables: VTK's
// evenly spaced labels.
void label_log_decades(vtkScalarBarActor* bar);

}  // namespace crater
