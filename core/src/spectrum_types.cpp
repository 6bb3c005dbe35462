// The spectrum objects of Mitsuba 3 (`<spectrum type="...">`) as RGB colours, read by the
// parser: radiant renders in RGB, so a spectrum is a colour once the scene is loaded, as in
// Mitsuba's RGB variants. `uniform`, `d65` and `srgb` give what those variants give;
// `regular`, `irregular` and `blackbody`, which those variants cannot evaluate (an error when
// the render starts), are converted as Mitsuba converts the same spectrum elsewhere: the
// first two as the equivalent wavelength:value list, the black body as a spectral variant
// sees it (docs/scene-format.md, "Spectra").
#include "radiant/properties.h"
#include "spectrum.h"

#include <charconv>
#include <cmath>

namespace radiant {

namespace {

/// The numbers of string parameter `name` ("0.1, 0.5 0.9": commas or spaces between them).
std::vector<double> number_list(const Properties &props, const std::string &name) {
    std::string s = props.get_string(name);
    std::vector<double> out;
    const char *p = s.data(), *end = s.data() + s.size();
    while (p < end) {
        if (*p == ',' || *p == ' ' || *p == '\t' || *p == '\n') {
            ++p;
            continue;
        }
        double v;
        auto [q, ec] = std::from_chars(p, end, v);
        if (ec != std::errc() || !std::isfinite(v))
            throw props.error(name, fmt::format("'{}' is not a list of numbers", s));
        out.push_back(v);
        p = q;
    }
    return out;
}

/// Planck's law in Mitsuba's units, W m^-2 sr^-1 nm^-1, at wavelength `nm` and temperature `t`
/// in kelvin (Mitsuba's constants).
double planck(double nm, double t) {
    constexpr double c = 2.99792458e8, h = 6.62607004e-34, k = 1.38064852e-23;
    double lambda = nm * 1e-9;
    return 1e-9 * 2 * h * c * c / (std::pow(lambda, 5) * std::expm1(h * c / (k * lambda * t)));
}

Color regular(const Properties &props, SpectrumUse use, bool *clamped) {
    float lo = props.get_float("wavelength_min"), hi = props.get_float("wavelength_max");
    std::vector<double> values = number_list(props, "values");
    if (values.size() < 2) throw props.error("values", "a regular spectrum needs two values");
    if (!(hi > lo) || !(lo >= 0))
        throw props.error("wavelength_max", "need 0 <= wavelength_min < wavelength_max");
    std::vector<double> wl(values.size());
    for (size_t i = 0; i < wl.size(); ++i)
        wl[i] = lo + (double(hi) - lo) * double(i) / double(wl.size() - 1);
    return spectrum_to_rgb(wl, values, use, clamped);
}

Color irregular(const Properties &props, SpectrumUse use, bool *clamped) {
    std::vector<double> wl = number_list(props, "wavelengths"),
                        values = number_list(props, "values");
    if (wl.size() != values.size())
        throw props.error("values",
                          fmt::format("{} wavelengths but {} values", wl.size(), values.size()));
    if (wl.size() < 2) throw props.error("values", "an irregular spectrum needs two values");
    for (size_t i = 1; i < wl.size(); ++i)
        if (!(wl[i] > wl[i - 1])) throw props.error("wavelengths", "wavelengths must increase");
    return spectrum_to_rgb(wl, values, use, clamped);
}

Color blackbody(const Properties &props, SpectrumUse use, bool *clamped) {
    double t = props.get_float("temperature");
    double lo = props.get_float("wavelength_min", 360.f),
           hi = props.get_float("wavelength_max", 830.f);
    if (!(t > 0) || !std::isfinite(t))
        throw props.error("temperature", "temperature must be positive (kelvin)");
    if (!(hi > lo)) throw props.error("wavelength_max", "need wavelength_min < wavelength_max");
    return spectrum_function_to_rgb(
        [&](double w) { return w >= lo && w <= hi ? planck(w, t) : 0.0; }, use, clamped);
}

} // namespace

bool is_spectrum_type(const std::string &type) {
    for (const char *t : {"uniform", "d65", "srgb", "regular", "irregular", "blackbody"})
        if (type == t) return true;
    return false;
}

Color spectrum_type_to_rgb(const Properties &props, SpectrumUse use, bool *clamped) {
    const std::string &type = props.plugin_name();
    if (clamped) *clamped = false;
    // Mitsuba's RGB variants take uniform, d65 and srgb values as given, inside emitters too
    // (unlike <spectrum value="v">, whose flat emission spectrum becomes illuminant E's white).
    if (type == "uniform") return Color(props.get_float("value"));
    // D65 is the white of sRGB: its RGB is its scale.
    if (type == "d65") return Color(props.get_float("scale", 1.f));
    if (type == "srgb") {
        Color c = props.get_color("color");
        bool unbounded = props.get_bool("unbounded", false);
        for (int k = 0; k < 3; ++k)
            if (!unbounded && !(c[k] >= 0 && c[k] <= 1))
                throw props.error("color", "color must lie in [0, 1] unless unbounded is true");
        return c;
    }
    if (type == "regular") return regular(props, use, clamped);
    if (type == "irregular") return irregular(props, use, clamped);
    return blackbody(props, use, clamped);
}

} // namespace radiant
