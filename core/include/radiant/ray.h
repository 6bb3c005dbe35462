// Rays, and the robust spawning of rays from surfaces.
#pragma once

#include "radiant/math.h"

namespace radiant {

struct Ray {
    Point3f o;
    Vector3f d;
    float tmin = 0, tmax = Inf;
    Ray() = default;
    Ray(Point3f o, Vector3f d, float tmin = 0, float tmax = Inf)
        : o(o), d(d), tmin(tmin), tmax(tmax) {}
    Point3f operator()(float t) const { return o + d * t; }
};

/// Moves `p`, known to within `p_error` per axis, along the normal `n` to the side of `w`,
/// far enough that a ray leaving it cannot hit the surface it came from (pbrt-v4's
/// OffsetRayOrigin). Works at any scene scale, unlike a fixed epsilon.
Point3f offset_ray_origin(Point3f p, Vector3f p_error, Normal3f n, Vector3f w);

/// How spawned rays leave surfaces. ErrorBound is the default and the only robust choice;
/// FixedEpsilon (a constant distance along the normal, as many renderers do) exists so that
/// robustness tests and studies can show what the error bounds buy.
enum class RayOffset { ErrorBound, FixedEpsilon };
void set_ray_offset(RayOffset mode, float epsilon = 1e-4f);

} // namespace radiant
