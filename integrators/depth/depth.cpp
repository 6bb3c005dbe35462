// Depth (Mitsuba 3 `depth`): each camera ray's distance to the first surface it hits, on all
// three channels, and 0 where it escapes. As in Mitsuba the distance is measured from where the
// sensor starts the ray, the near clipping plane (a perspective camera at near_clip 0.5 sees a
// wall 2 away at depth 1.5), not from the camera's origin.
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"

namespace radiant {

class DepthIntegrator final : public SamplingIntegrator {
public:
    explicit DepthIntegrator(const Properties &props) {
        // Mitsuba's SamplingIntegrator reads it; no emitter shows in a depth image.
        props.ignore({"hide_emitters"});
    }
    /// The hit distance beyond the ray's start (its tmin: sensors start rays at near_clip).
    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        return Li_hit(scene, sampler, ray, scene.ray_intersect(ray));
    }
    std::optional<RayVisibility> camera_ray_visibility() const override {
        return RayVisibility::All;
    }
    /// Only the distance: no surface interaction is computed for the camera rays' hits.
    HitDetail camera_hit_detail() const override { return HitDetail::Preliminary; }
    Color Li_hit(const Scene &, Sampler &, const Ray &ray, SurfaceInteraction si) const override {
        return Color(si.is_valid() ? si.t - ray.tmin : 0.f);
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::DepthIntegrator, "Distance to the first surface seen (depth)")
