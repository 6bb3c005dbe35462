// Fresnel reflectance of dielectric and conductor interfaces (unpolarized light).
#pragma once

#include "radiant/color.h"
#include "radiant/math.h"

namespace radiant {

struct DielectricFresnel {
    /// Reflected fraction in [0, 1]; 1 under total internal reflection.
    float reflectance;
    /// Cosine of the refracted direction, with the sign of the side it leaves on; 0 under TIR.
    float cos_theta_t;
    /// Relative IOR across the interface in the direction of travel (n_t / n_i), and its inverse.
    float eta_it, eta_ti;
};

/// Fresnel equations for light arriving at cosine `cos_theta_i` (negative: from inside) on an
/// interface of relative IOR `eta` = n_inside / n_outside.
DielectricFresnel fresnel_dielectric(float cos_theta_i, float eta);

/// Reflectance of a conductor of complex relative IOR eta + i k, per channel, at |cos_theta_i|.
Color fresnel_conductor(float cos_theta_i, const Color &eta, const Color &k);

/// Hemispherical average of the dielectric Fresnel reflectance for light arriving from the side
/// where the relative IOR across the interface is `eta`, as Mitsuba 3 approximates it (Egan and
/// Hilgeman 1973 for eta < 1, d'Eon and Irving 2011 otherwise; under 0.6% error for eta < 2).
float fresnel_diffuse_reflectance(float eta);

/// Mirror direction of `wi` about +Z (local shading frame).
inline Vector3f reflect(Vector3f wi) {
    return {-wi.x, -wi.y, wi.z};
}
/// Refracted direction of `wi` about +Z, given the refracted cosine and eta_ti.
inline Vector3f refract(Vector3f wi, float cos_theta_t, float eta_ti) {
    return {-eta_ti * wi.x, -eta_ti * wi.y, cos_theta_t};
}
/// Mirror direction of `wi` about the microfacet normal `m`.
inline Vector3f reflect(Vector3f wi, Vector3f m) {
    return m * (2 * dot(wi, m)) - wi;
}
/// Refracted direction of `wi` through the microfacet normal `m`, given the refracted cosine
/// and eta_ti that `fresnel_dielectric(dot(wi, m), eta)` returns.
inline Vector3f refract(Vector3f wi, Vector3f m, float cos_theta_t, float eta_ti) {
    return m * (dot(wi, m) * eta_ti + cos_theta_t) - wi * eta_ti;
}

} // namespace radiant
