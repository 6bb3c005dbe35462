// What a ray query sees and returns: the options of `Scene::ray_intersect` and its packet
// form, which integrators also name (integrator.h).
#pragma once

namespace radiant {

/// Which shapes a ray can hit.
enum class RayVisibility {
    All,
    /// Shapes that carry an area emitter are passed through: the camera rays of an integrator
    /// with `hide_emitters`, which (as in Mitsuba 3.9) see whatever lies behind a light.
    SkipEmitters,
};

/// How much of a hit a ray query fills in.
enum class HitDetail {
    /// The whole surface interaction.
    Full,
    /// Only `t`, `shape`, `prim_index` and `prim_uv` (for a hit through an instance, `shape`
    /// is the instanced group's shape): Mitsuba's preliminary intersection, for integrators
    /// that shade nothing (`depth`).
    Preliminary,
};

/// How a ray of an integrator with `hide_emitters` sees the scene while it is still the camera
/// ray (`camera`): through emitting shapes.
inline RayVisibility camera_visibility(bool hide_emitters, bool camera) {
    return hide_emitters && camera ? RayVisibility::SkipEmitters : RayVisibility::All;
}

} // namespace radiant
