// Orthographic camera (Mitsuba 3 `orthographic`): parallel rays along +Z of camera space from
// the rectangle [-1, 1] x [-1/aspect, 1/aspect] of the near plane; to_world may scale it.
#include "radiant/plugin.h"
#include "radiant/sensor.h"

#include <cmath>

namespace radiant {

class Orthographic final : public Sensor {
public:
    explicit Orthographic(const Properties &props) : Sensor(props) {
        m_to_world = props.get_transform("to_world", Transform());
        m_near = props.get_float("near_clip", 1e-2f);
        m_far = props.get_float("far_clip", 1e4f);
        if (!(m_near >= 0) || !(m_far > m_near))
            throw props.error("near_clip", "need 0 <= near_clip < far_clip");
        props.ignore({"srf"});
        set_film_aspect(m_film->width(), m_film->height());
        Vector3f axis = m_to_world.apply_vector({0, 0, 1});
        m_z_scale = norm(axis);
        if (!(m_z_scale > 0)) throw props.error("to_world", "to_world flattens the view axis");
        m_dir = axis / m_z_scale;
        if (!(norm(m_to_world.column(0)) * norm(m_to_world.column(1)) > 0))
            throw props.error("to_world", "to_world flattens the sensor plane");
    }

    void set_film_aspect(int width, int height) override {
        m_aspect = float(width) / float(height);
        m_area = 4 / m_aspect * norm(m_to_world.column(0)) * norm(m_to_world.column(1));
    }

    SensorRaySample sample_ray(Point2f pos, Point2f) const override {
        Point3f near_cam(1 - 2 * pos.x, (1 - 2 * pos.y) / m_aspect, m_near);
        return {Ray(m_to_world.apply_point(near_cam), m_dir, 0, m_far - m_near), Color(1.f)};
    }

    /// The one sensor point that sees `ref`: its projection on the near plane (a delta in
    /// direction, so the weight has no distance term). Mitsuba 3.6's orthographic camera has no
    /// such connection, so its `ptracer` cannot render through it.
    WeightedSensorDirectionSample sample_direction(const SurfaceInteraction &ref,
                                                   Point2f) const override {
        Point3f c = m_to_world.inverse().apply_point(ref.p);
        float depth = (c.z - m_near) * m_z_scale;
        if (!(depth >= 0 && depth <= m_far - m_near)) return {{}, {}};
        Point2f film((1 - c.x) / 2, (1 - c.y * m_aspect) / 2);
        if (!(film.x >= 0 && film.x < 1 && film.y >= 0 && film.y < 1)) return {{}, {}};
        SensorDirectionSample s;
        s.film_pos = film, s.p = m_to_world.apply_point({c.x, c.y, m_near});
        s.d = -m_dir, s.dist = depth;
        return {s, Color(1 / m_area)};
    }

private:
    Transform m_to_world;
    Vector3f m_dir;
    float m_near, m_far, m_aspect, m_z_scale, m_area;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Orthographic, "Orthographic camera (parallel projection)")
