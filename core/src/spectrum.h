// Conversion of spectra to RGB as Mitsuba 3's RGB variants do it (private to the parser).
#pragma once

#include "radiant/color.h"
#include "radiant/properties.h"

#include <functional>
#include <string>
#include <vector>

namespace radiant {

/// How a <spectrum> is read: reflectances and other bounded values are integrated against
/// the CIE curves times the D65 illuminant and clamped to [0, 1]; values inside an <emitter>
/// are integrated without D65 (a flat emission spectrum is then the purple-ish white of
/// illuminant E in sRGB); `eta`, `k`, `int_ior` and `ext_ior` are integrated with D65 but
/// not clamped above.
enum class SpectrumUse { Bounded, Emission, Unbounded };

/// The use of a spectrum named `name` whose parent element is an <emitter> or not, by
/// Mitsuba 3.6's rules.
SpectrumUse spectrum_use(const std::string &name, bool within_emitter);

/// Linear sRGB of a piecewise-linear spectrum (wavelengths in nm, increasing), computed as
/// Mitsuba 3.6's `spectrum_list_to_srgb` with its 5 nm CIE 1931 and D65 tables: 1000 points
/// over 360-830 nm, zero outside the given range. Out-of-gamut results are clamped (below 0
/// always, above 1 for bounded values); `clamped` reports it.
Color spectrum_to_rgb(const std::vector<double> &wavelengths, const std::vector<double> &values,
                      SpectrumUse use, bool *clamped = nullptr);

/// Linear sRGB of the spectrum `f` (a function of the wavelength in nm) as Mitsuba's spectral
/// variants measure it: the integral of f times the CIE 1931 curves over 360-830 nm (times
/// D65 for other than emission uses), divided by the integral of y-bar. Clamped as
/// spectrum_to_rgb clamps.
Color spectrum_function_to_rgb(const std::function<double(double)> &f, SpectrumUse use,
                               bool *clamped = nullptr);

/// RGB of a uniform spectrum of value `v`: `v` itself, except for emission, where Mitsuba
/// converts the flat spectrum (XYZ = v, v, v) to sRGB.
Color uniform_spectrum_to_rgb(double v, SpectrumUse use);

/// Whether `type` is a spectrum object radiant reads (`<spectrum type="...">`): uniform,
/// d65, srgb, regular, irregular, blackbody.
bool is_spectrum_type(const std::string &type);

/// RGB of the spectrum object whose type and parameters `props` holds (is_spectrum_type),
/// for use `use`; `clamped` reports a value clamped as spectrum_to_rgb clamps. Parameter errors
/// are located at their entry.
Color spectrum_type_to_rgb(const Properties &props, SpectrumUse use, bool *clamped);

} // namespace radiant
