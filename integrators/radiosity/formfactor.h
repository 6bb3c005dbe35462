// Form factors by ray casting through the scene's BVH: points stratified over the receiving
// element, and for each one a direction sampled uniformly in the solid angle the source
// triangle subtends (Arvo 1995), tested for visibility with Embree. The point-to-triangle
// estimate (solid angle / pi) * cos(theta_receiver) is bounded by 1, so the estimator has a
// finite variance even for elements sharing an edge (area sampling's 1/r^2 has not).
#pragma once

#include "radiant/math.h"

#include <cstdint>

namespace radiant {
class Scene;
}

namespace radiant::radiosity {

/// A small PCG32 generator (O'Neill 2014) for the solver's deterministic sampling.
class Rng {
public:
    explicit Rng(uint64_t seq, uint64_t seed = 0x853c49e6748fea9bULL);
    uint32_t next_u32();
    float next() { return float(next_u32() >> 8) * 0x1p-24f; }

private:
    uint64_t m_state, m_inc;
};

/// Solid angle of triangle p seen from x (Van Oosterom and Strackee 1983).
float solid_angle(Point3f x, const Point3f p[3]);

struct FormFactorOptions {
    /// Rays per estimate.
    uint32_t samples = 16;
    /// Tests visibility (off for closed-form checks of unoccluded geometry).
    bool visibility = true;
    /// Drops the cosine at the receiving triangle (dividing the solid-angle estimate by it): a
    /// deliberate error the tests must catch.
    bool drop_receiver_cosine = false;
};

struct FormFactorEstimate {
    /// Mean and the sample standard deviation of the per-ray contributions.
    double value = 0, ray_stddev = 0;
    /// Some rays towards the source were blocked and some were not.
    bool partial = false;
};

/// Point-to-triangle form factor from x with normal n to triangle p (one-sided: zero when x
/// is behind it).
FormFactorEstimate point_form_factor(const Scene *scene, Point3f x, Normal3f n, const Point3f p[3],
                                     Rng &rng, const FormFactorOptions &o);

/// Element-to-element form factor F(a -> b): the fraction of a's outgoing diffuse power that
/// reaches b, averaged over points stratified over a.
FormFactorEstimate form_factor(const Scene *scene, const Point3f a[3], Normal3f na,
                               const Point3f b[3], Rng &rng, const FormFactorOptions &o);

/// Whether any part of triangle b lies in front of the plane of a and vice versa.
bool may_see(const Point3f a[3], Normal3f na, const Point3f b[3], Normal3f nb);

} // namespace radiant::radiosity
