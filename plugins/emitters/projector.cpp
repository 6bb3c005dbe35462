// Projection light (Mitsuba 3 `projector`): the reciprocal of a perspective camera. A pinhole at
// the origin of to_world looks along +Z and projects the `irradiance` texture, whose [0, 1]^2
// fills the image plane at z = 1 (Mitsuba's pixel-to-direction mapping, +X to the left). As in
// Mitsuba, the intensity carries the inverse of a camera's importance, pi / (z^2 cos), so that a
// constant texture lights a plane facing the projector evenly.
#include "radiant/emitter.h"
#include "radiant/plugin.h"
#include "radiant/projective.h"
#include "radiant/texture.h"
#include "radiant/transform.h"

namespace radiant {

class Projector final : public Emitter {
public:
    explicit Projector(const Properties &props) {
        m_irradiance = props.get_texture("irradiance");
        m_scale = props.get_float("scale", 1.f);
        if (!(m_scale >= 0) || !std::isfinite(m_scale))
            throw props.error("scale", "scale must be finite and non-negative");
        auto [w, h] = m_irradiance->resolution();
        FovTangents tan = read_fov(props, float(w), float(h));
        m_tan_x = tan.x, m_tan_y = tan.y;
        m_sensor_area = 4 * m_tan_x * m_tan_y;
        m_to_world = props.get_transform("to_world", Transform());
        m_local = m_to_world.inverse();
        m_position = m_to_world.apply_point({0, 0, 0});
        // Not normalized, as in Mitsuba (the cosine below then scales with to_world).
        m_axis = m_to_world.apply_vector({0, 0, 1});
        m_flags = EmitterDeltaPosition;
    }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f) const override {
        DirectionSample ds = point_direction_sample(ref, m_position);
        Point3f local = m_local.apply_point(ref.p);
        if (ds.dist == 0 || !(local.z > 0)) return {ds, {}};
        Point2f uv = uv_of(Vector3f(local));
        if (!(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1)) return {ds, {}};
        float cos = -dot(m_axis, ds.d);
        return {ds, irradiance(uv) * (Pi * m_scale / (local.z * local.z * cos))};
    }

    float pdf_direction(const SurfaceInteraction &, const DirectionSample &) const override {
        return 0;
    }

    /// Uniform over the image (Mitsuba samples the texture by its values: same expectation).
    EmitterRaySample sample_ray(Point2f, Point2f u2) const override {
        Vector3f near((1 - 2 * u2.x) * m_tan_x, (1 - 2 * u2.y) * m_tan_y, 1);
        Vector3f d = normalize(m_to_world.apply_vector(normalize(near)));
        return {Ray(m_position, d), irradiance(u2) * (m_scale * Pi * m_sensor_area)};
    }

    float power() const override {
        return m_irradiance->mean().mean() * m_scale * Pi * m_sensor_area;
    }

private:
    /// Mitsuba's image coordinates of a local direction (z > 0).
    Point2f uv_of(Vector3f d) const {
        return {0.5f - 0.5f * d.x / (d.z * m_tan_x), 0.5f - 0.5f * d.y / (d.z * m_tan_y)};
    }

    Color irradiance(Point2f uv) const {
        SurfaceInteraction si;
        si.p = m_position, si.uv = uv;
        return m_irradiance->eval(si);
    }

    std::shared_ptr<Texture> m_irradiance;
    float m_scale;
    float m_tan_x, m_tan_y, m_sensor_area;
    Transform m_to_world, m_local;
    Point3f m_position;
    Vector3f m_axis;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Projector, "Projection light: a textured pinhole projector")
