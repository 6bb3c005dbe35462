// Warps from the unit square to common domains, each with its density.
#pragma once

#include "radiant/math.h"

namespace radiant::warp {

Point2f square_to_uniform_disk_concentric(Point2f u);
Vector3f square_to_uniform_sphere(Point2f u);
inline float square_to_uniform_sphere_pdf() {
    return 0.25f * InvPi;
}
Vector3f square_to_uniform_hemisphere(Point2f u);
inline float square_to_uniform_hemisphere_pdf(Vector3f v) {
    return v.z >= 0 ? 0.5f * InvPi : 0;
}
/// Cosine-weighted hemisphere about +Z (Malley's method).
Vector3f square_to_cosine_hemisphere(Point2f u);
inline float square_to_cosine_hemisphere_pdf(Vector3f v) {
    return v.z > 0 ? v.z * InvPi : 0;
}
/// Uniform directions in the cone of half-angle acos(cos_max) about +Z.
Vector3f square_to_uniform_cone(Point2f u, float cos_max);
inline float square_to_uniform_cone_pdf(Vector3f v, float cos_max) {
    return v.z >= cos_max ? 1.f / (2 * Pi * (1 - cos_max)) : 0;
}
/// Uniform barycentrics (b1, b2) over a triangle.
Point2f square_to_uniform_triangle(Point2f u);

} // namespace radiant::warp
