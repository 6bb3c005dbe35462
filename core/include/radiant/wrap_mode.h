// Mitsuba's `wrap_mode` of bitmap textures and grid volumes: what lies beyond the edges of a
// grid of texels or voxels.
#pragma once

#include "radiant/properties.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace radiant {

enum class WrapMode { Repeat, Mirror, Clamp };

/// Reads `wrap_mode` (repeat, mirror or clamp; `fallback` when absent).
inline WrapMode read_wrap_mode(const Properties &props, const std::string &fallback) {
    std::string wrap = props.get_string("wrap_mode", fallback);
    if (wrap == "repeat") return WrapMode::Repeat;
    if (wrap == "mirror") return WrapMode::Mirror;
    if (wrap == "clamp") return WrapMode::Clamp;
    throw props.error("wrap_mode", "wrap_mode must be repeat, mirror or clamp");
}

/// Index `i` of a row of `n` cells, brought into [0, n) by `mode`.
inline int64_t wrap_index(WrapMode mode, int64_t i, int64_t n) {
    switch (mode) {
    case WrapMode::Repeat:
        return ((i % n) + n) % n;
    case WrapMode::Clamp:
        return std::clamp(i, int64_t(0), n - 1);
    case WrapMode::Mirror: {
        int64_t p = ((i % (2 * n)) + 2 * n) % (2 * n);
        return p < n ? p : 2 * n - 1 - p;
    }
    }
    return 0;
}

} // namespace radiant
