// Conversion of wavelength:value spectra to RGB (private to the parser).
#pragma once

#include "radiant/color.h"

#include <vector>

namespace radiant {

/// Linear sRGB of a piecewise-linear spectrum, as Mitsuba's RGB variants convert it: the
/// spectrum is integrated against the CIE 1931 matching functions over 360-830 nm, normalized
/// by the integral of y-bar, then taken from XYZ to linear sRGB.
Color spectrum_to_rgb(const std::vector<float> &wavelengths, const std::vector<float> &values);

} // namespace radiant
