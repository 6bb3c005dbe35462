#include "radiant/warp.h"

namespace radiant::warp {

Point2f square_to_uniform_disk_concentric(Point2f u) {
    float x = 2 * u.x - 1, y = 2 * u.y - 1;
    if (x == 0 && y == 0) return {0, 0};
    float r, phi;
    if (std::abs(x) > std::abs(y))
        r = x, phi = (Pi / 4) * (y / x);
    else
        r = y, phi = Pi / 2 - (Pi / 4) * (x / y);
    return {r * std::cos(phi), r * std::sin(phi)};
}

Vector3f square_to_uniform_sphere(Point2f u) {
    float z = 1 - 2 * u.x, r = safe_sqrt(1 - z * z), phi = 2 * Pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

Vector3f square_to_uniform_hemisphere(Point2f u) {
    float z = u.x, r = safe_sqrt(1 - z * z), phi = 2 * Pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

Vector3f square_to_cosine_hemisphere(Point2f u) {
    Point2f d = square_to_uniform_disk_concentric(u);
    return {d.x, d.y, safe_sqrt(1 - d.x * d.x - d.y * d.y)};
}

Vector3f square_to_uniform_cone(Point2f u, float cos_max) {
    float z = lerp(u.x, 1.f, cos_max), r = safe_sqrt(1 - z * z), phi = 2 * Pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

Point2f square_to_uniform_triangle(Point2f u) {
    float t = safe_sqrt(1 - u.x);
    return {1 - t, t * u.y};
}

} // namespace radiant::warp
