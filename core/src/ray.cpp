#include "radiant/ray.h"
#include "radiant/bsdf.h"
#include "radiant/interaction.h"
#include "radiant/ray_offset.h"
#include "radiant/shape.h"

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace radiant {

static std::atomic<float> g_fixed_epsilon{0.f};

void set_ray_offset(RayOffset mode, float epsilon) {
    g_fixed_epsilon = mode == RayOffset::FixedEpsilon ? epsilon : 0.f;
}

namespace {

/// std::nextafter(v, up ? Inf : -Inf) without the library call (this runs for every ray
/// spawned): the neighbouring float, zeros of either sign stepping to the smallest denormal;
/// infinities towards themselves and NaN stay.
float next_float(float v, bool up) {
    if (std::isnan(v) || v == (up ? Inf : -Inf)) return v;
    if (v == 0)
        return up ? std::numeric_limits<float>::denorm_min()
                  : -std::numeric_limits<float>::denorm_min();
    uint32_t bits = std::bit_cast<uint32_t>(v);
    bits = (v > 0) == up ? bits + 1 : bits - 1;
    return std::bit_cast<float>(bits);
}

} // namespace

Point3f offset_ray_origin(Point3f p, Vector3f p_error, Normal3f n, Vector3f w) {
    float fixed = g_fixed_epsilon.load(std::memory_order_relaxed);
    float d = fixed > 0 ? fixed : dot(abs(n), p_error);
    Normal3f side = dot(w, n) < 0 ? -n : n;
    Point3f po = p + side * d;
    // Round away from p so that the offset survives the addition's rounding, and move at least
    // one ulp even when the bound is zero (a point exactly on an axis plane).
    for (int i = 0; i < 3; ++i) {
        if (side[i] > 0)
            po[i] = next_float(po[i], true);
        else if (side[i] < 0)
            po[i] = next_float(po[i], false);
    }
    return po;
}

const BSDF *SurfaceInteraction::bsdf() const {
    return shape ? shape->bsdf() : nullptr;
}
const Emitter *SurfaceInteraction::emitter() const {
    return shape ? shape->emitter() : nullptr;
}

Ray SurfaceInteraction::spawn_ray(const Vector3f &d) const {
    return Ray(offset_ray_origin(p, p_error, n, d), d);
}

Ray SurfaceInteraction::spawn_ray_to(const Point3f &target) const {
    Point3f o = offset_ray_origin(p, p_error, n, target - p);
    Vector3f d = target - o;
    // The shadow ray stops slightly before the target so it does not hit the target's surface.
    return Ray(o, d, 0, 1 - 1e-4f);
}

} // namespace radiant
