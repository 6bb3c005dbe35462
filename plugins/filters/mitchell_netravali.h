// The Mitchell-Netravali cubic (Mitchell and Netravali 1988), shared by `mitchell` and
// `catmullrom` (its B = 0, C = 1/2 member).
#pragma once

#include <cmath>

namespace radiant {

/// The cubic of parameters `b` and `c` at offset `x`: a piecewise cubic of support [-2, 2]
/// whose integer translates sum to 1 for every (b, c) with b + 2c = 1.
inline float mitchell_netravali(float x, float b, float c) {
    x = std::abs(x);
    if (x >= 2) return 0;
    float x2 = x * x, x3 = x2 * x;
    if (x < 1) return ((12 - 9 * b - 6 * c) * x3 + (-18 + 12 * b + 6 * c) * x2 + (6 - 2 * b)) / 6;
    return ((-b - 6 * c) * x3 + (6 * b + 30 * c) * x2 + (-12 * b - 48 * c) * x + (8 * b + 24 * c)) /
           6;
}

} // namespace radiant
