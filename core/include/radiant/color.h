// The colour type. One alias, so that a spectral variant can replace it later.
#pragma once

#include <algorithm>
#include <cmath>

namespace radiant {

/// Linear Rec.709 RGB triple.
struct RGB {
    float r = 0, g = 0, b = 0;
    constexpr RGB() = default;
    constexpr RGB(float r, float g, float b) : r(r), g(g), b(b) {}
    constexpr explicit RGB(float v) : r(v), g(v), b(v) {}
    constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr float &operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr RGB operator+(RGB o) const { return {r + o.r, g + o.g, b + o.b}; }
    constexpr RGB operator-(RGB o) const { return {r - o.r, g - o.g, b - o.b}; }
    constexpr RGB operator*(RGB o) const { return {r * o.r, g * o.g, b * o.b}; }
    constexpr RGB operator/(RGB o) const { return {r / o.r, g / o.g, b / o.b}; }
    constexpr RGB operator*(float s) const { return {r * s, g * s, b * s}; }
    constexpr RGB operator/(float s) const { return {r / s, g / s, b / s}; }
    constexpr RGB &operator+=(RGB o) { return *this = *this + o; }
    constexpr RGB &operator*=(RGB o) { return *this = *this * o; }
    constexpr RGB &operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const RGB &) const = default;
    bool is_black() const { return r == 0 && g == 0 && b == 0; }
    bool is_finite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
    float max_value() const { return std::max(r, std::max(g, b)); }
    float mean() const { return (r + g + b) / 3.f; }
    /// Rec.709 luminance.
    float luminance() const { return 0.212671f * r + 0.715160f * g + 0.072169f * b; }
};
constexpr RGB operator*(float s, RGB c) {
    return c * s;
}

using Color = RGB;

} // namespace radiant
