// Isotropic point light (Mitsuba 3 `point`).
#include "radiant/emitter.h"
#include "radiant/plugin.h"
#include "radiant/warp.h"

namespace radiant {

class PointLight final : public Emitter {
public:
    explicit PointLight(const Properties &props) {
        m_intensity = props.get_color("intensity", Color(1.f));
        if (props.has("position")) {
            if (props.has("to_world"))
                throw props.error("position", "give either position or to_world, not both");
            m_position = props.get_point("position");
        } else {
            m_position = props.get_transform("to_world", Transform()).apply_point({0, 0, 0});
        }
        m_flags = EmitterDeltaPosition;
    }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f) const override {
        DirectionSample ds = point_direction_sample(ref, m_position);
        if (ds.dist == 0) return {ds, {}};
        return {ds, m_intensity / (ds.dist * ds.dist)};
    }

    float pdf_direction(const SurfaceInteraction &, const DirectionSample &) const override {
        return 0;
    }

    EmitterRaySample sample_ray(Point2f, Point2f u2) const override {
        return {Ray(m_position, warp::square_to_uniform_sphere(u2)), m_intensity * (4 * Pi)};
    }

    float power() const override { return 4 * Pi * m_intensity.mean(); }

private:
    Color m_intensity;
    Point3f m_position;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PointLight, "Isotropic point light")
