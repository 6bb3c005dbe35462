// What a ray query returns: the surface point and everything shading needs there.
#pragma once

#include "radiant/color.h"
#include "radiant/ray.h"

namespace radiant {

class Shape;
class BSDF;
class Emitter;
class Medium;

struct SurfaceInteraction {
    Point3f p;
    /// Per-axis bound on the floating-point error of `p`.
    Vector3f p_error;
    /// Geometric normal, facing the side the shape's orientation (and flip_normals) gives.
    Normal3f n;
    /// Shading frame; its normal is the interpolated vertex normal where the mesh has one.
    Frame sh_frame;
    Point2f uv;
    /// Surface tangents: derivatives of `p` with respect to `uv` (bump mapping needs both; the
    /// shading frame's first axis follows dp_du, as in Mitsuba).
    Vector3f dp_du, dp_dv;
    float t = Inf;
    /// Direction towards the ray origin, in the shading frame.
    Vector3f wi;
    const Shape *shape = nullptr;
    uint32_t prim_index = 0;
    /// Barycentrics (b1, b2) of a ray hit on a mesh triangle, negative for points that did not
    /// come from one. Mesh attributes interpolate with them, which also works for hits through
    /// an instance, whose `p` is in world space while the mesh is in its group's space.
    Point2f prim_uv{-1, -1};

    bool is_valid() const { return t < Inf; }
    Vector3f to_world(Vector3f v) const { return sh_frame.to_world(v); }
    Vector3f to_local(Vector3f v) const { return sh_frame.to_local(v); }
    const BSDF *bsdf() const;
    const Emitter *emitter() const;
    /// Whether the shape separates two different media (Mitsuba's is_medium_transition).
    bool is_medium_transition() const;
    /// The medium a ray leaving in world direction `d` travels in: the shape's exterior
    /// medium on the side its geometric normal faces, the interior one on the other.
    const Medium *target_medium(const Vector3f &d) const;

    /// A ray leaving this point in direction `d`, offset so it does not hit this surface again.
    Ray spawn_ray(const Vector3f &d) const;
    /// A shadow ray from this point to `target` that stops just short of it.
    Ray spawn_ray_to(const Point3f &target) const;
};

} // namespace radiant
