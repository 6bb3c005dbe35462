// Pinhole camera (Mitsuba 3 `perspective`). Camera space looks down +Z with +Y up and +X to
// the left, so the left edge of the image sees +X.
#include "radiant/plugin.h"
#include "radiant/projective.h"
#include "radiant/sensor.h"

#include <cmath>

namespace radiant {

class Perspective final : public Sensor {
public:
    explicit Perspective(const Properties &props) : Sensor(props) {
        m_to_world = props.get_transform("to_world", Transform());
        require_rigid(props, m_to_world);
        m_near = props.get_float("near_clip", 1e-2f);
        m_far = props.get_float("far_clip", 1e4f);
        if (!(m_near > 0) || !(m_far > m_near))
            throw props.error("near_clip", "need 0 < near_clip < far_clip");
        props.ignore({"srf"});
        props.unsupported({"principal_point_offset_x", "principal_point_offset_y"});
        m_fov = read_field_of_view(props);
        set_film_aspect(m_film->width(), m_film->height());
        m_origin = m_to_world.apply_point({0, 0, 0});
    }

    void set_film_aspect(int width, int height) override {
        m_tan = m_fov.tangents(float(width), float(height));
    }

    SensorRaySample sample_ray(Point2f pos, Point2f) const override {
        Point3f near_cam((1 - 2 * pos.x) * m_tan.x * m_near, (1 - 2 * pos.y) * m_tan.y * m_near,
                         m_near);
        // Transform the offset from the origin, not the near point: subtracting the origin
        // from a transformed point would cancel most of the direction's precision.
        Vector3f d = m_to_world.apply_vector(near_cam);
        float dist = norm(d);
        return {Ray(m_origin, d / dist, dist, dist * (m_far / m_near)), Color(1.f)};
    }

    WeightedSensorDirectionSample sample_direction(const SurfaceInteraction &ref,
                                                   Point2f) const override {
        Vector3f v = m_to_world.inverse().apply_vector(ref.p - m_origin);
        float dist = norm(v);
        if (!(v.z >= m_near && v.z <= m_far) || !(dist > 0)) return {{}, {}};
        Point2f film((1 - v.x / (v.z * m_tan.x)) / 2, (1 - v.y / (v.z * m_tan.y)) / 2);
        if (!(film.x >= 0 && film.x < 1 && film.y >= 0 && film.y < 1)) return {{}, {}};
        SensorDirectionSample s;
        s.film_pos = film, s.p = m_origin;
        Vector3f d = m_origin - ref.p;
        s.dist = norm(d);
        s.d = d / s.dist;
        return {s, Color(projective_importance(m_tan, v.z / dist, dist))};
    }

private:
    Transform m_to_world;
    Point3f m_origin;
    float m_near, m_far;
    FieldOfView m_fov;
    FovTangents m_tan;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Perspective, "Pinhole perspective camera")
