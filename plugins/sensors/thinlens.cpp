// Perspective camera with a thin lens (Mitsuba 3 `thinlens`): rays leave a point of the
// circular aperture towards the point of the focal plane that the pinhole camera would see,
// so only the plane at focus_distance is sharp.
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "radiant/projective.h"
#include "radiant/sensor.h"
#include "radiant/warp.h"

#include <cmath>
#include <limits>

namespace radiant {

class ThinLens final : public Sensor {
public:
    explicit ThinLens(const Properties &props) : Sensor(props) {
        m_to_world = props.get_transform("to_world", Transform());
        m_near = props.get_float("near_clip", 1e-2f);
        m_far = props.get_float("far_clip", 1e4f);
        if (!(m_near > 0) || !(m_far > m_near))
            throw props.error("near_clip", "need 0 < near_clip < far_clip");
        m_radius = props.get_float("aperture_radius");
        // Mitsuba's default focal plane is the far clip plane.
        m_focus = props.get_float("focus_distance", m_far);
        if (!(m_radius >= 0)) throw props.error("aperture_radius", "must not be negative");
        if (m_radius == 0) {
            warn("thinlens: aperture_radius 0 is replaced by {} (as Mitsuba does); use "
                 "perspective for a pinhole",
                 std::numeric_limits<float>::epsilon());
            m_radius = std::numeric_limits<float>::epsilon();
        }
        if (!(m_focus > 0)) throw props.error("focus_distance", "must be positive");
        require_rigid(props, m_to_world);
        props.ignore({"srf"});
        m_fov = read_field_of_view(props);
        set_film_aspect(m_film->width(), m_film->height());
    }

    void set_film_aspect(int width, int height) override {
        m_tan = m_fov.tangents(float(width), float(height));
    }

    SensorRaySample sample_ray(Point2f pos, Point2f aperture) const override {
        Point2f a = warp::square_to_uniform_disk_concentric(aperture);
        Vector3f lens(a.x * m_radius, a.y * m_radius, 0);
        Vector3f focus((1 - 2 * pos.x) * m_tan.x * m_focus, (1 - 2 * pos.y) * m_tan.y * m_focus,
                       m_focus);
        Vector3f d = normalize(focus - lens);
        // The clip planes are planes of camera space, as in Mitsuba.
        float inv_z = 1 / d.z;
        return {Ray(m_to_world.apply_point(Point3f(lens.x, lens.y, 0)),
                    normalize(m_to_world.apply_vector(d)), m_near * inv_z, m_far * inv_z),
                Color(1.f)};
    }

    WeightedSensorDirectionSample sample_direction(const SurfaceInteraction &ref,
                                                   Point2f u) const override {
        Point2f a = warp::square_to_uniform_disk_concentric(u);
        Point3f lens(a.x * m_radius, a.y * m_radius, 0);
        Vector3f v = m_to_world.inverse().apply_point(ref.p) - lens;
        float dist = norm(v);
        if (!(v.z >= m_near && v.z <= m_far) || !(dist > 0)) return {{}, {}};
        // The pinhole sees the point where this ray crosses the focal plane at the same film
        // position as the lens point does.
        Vector3f focus = Vector3f(lens.x, lens.y, 0) + v * (m_focus / v.z);
        Point2f film((1 - focus.x / (m_focus * m_tan.x)) / 2,
                     (1 - focus.y / (m_focus * m_tan.y)) / 2);
        if (!(film.x >= 0 && film.x < 1 && film.y >= 0 && film.y < 1)) return {{}, {}};
        SensorDirectionSample s;
        s.film_pos = film, s.p = m_to_world.apply_point(lens);
        Vector3f d = s.p - ref.p;
        s.dist = norm(d);
        s.d = d / s.dist;
        // The lens point's density 1/area cancels the lens area in the importance.
        return {s, Color(projective_importance(m_tan, v.z / dist, dist))};
    }

private:
    Transform m_to_world;
    float m_near, m_far, m_radius, m_focus;
    FieldOfView m_fov;
    FovTangents m_tan;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ThinLens, "Perspective camera with a thin lens (depth of field)")
