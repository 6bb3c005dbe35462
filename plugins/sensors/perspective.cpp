// Pinhole camera (Mitsuba 3 `perspective`). Camera space looks down +Z with +Y up and +X to
// the left, so the left edge of the image sees +X.
#include "radiant/plugin.h"
#include "radiant/sensor.h"

#include <cmath>

namespace radiant {

class Perspective final : public Sensor {
public:
    explicit Perspective(const Properties &props) : Sensor(props) {
        m_to_world = props.get_transform("to_world", Transform());
        m_near = props.get_float("near_clip", 1e-2f);
        m_far = props.get_float("far_clip", 1e4f);
        if (!(m_near > 0) || !(m_far > m_near))
            throw props.error("near_clip", "need 0 < near_clip < far_clip");
        props.ignore({"srf"});
        props.unsupported({"principal_point_offset_x", "principal_point_offset_y"});

        float w = float(m_film->width()), h = float(m_film->height());
        std::string axis = props.get_string("fov_axis", "x");
        float fov;
        if (props.has("fov")) {
            if (props.has("focal_length"))
                throw props.error("focal_length", "give either fov or focal_length, not both");
            fov = props.get_float("fov");
        } else {
            // 35 mm film equivalent, measured along the diagonal as Mitsuba does.
            std::string fl = props.get_string("focal_length", "50mm");
            float f = std::strtof(fl.c_str(), nullptr);
            if (!(f > 0)) throw props.error("focal_length", "focal_length must be like '50mm'");
            fov = degrees(2 * std::atan(std::sqrt(36.f * 36.f + 24.f * 24.f) / (2 * f)));
            axis = "diagonal";
        }
        if (!(fov > 0 && fov < 180)) throw props.error("fov", "fov must be in (0, 180) degrees");
        float t = std::tan(radians(fov) / 2);
        if (axis == "smaller")
            axis = w <= h ? "x" : "y";
        else if (axis == "larger")
            axis = w >= h ? "x" : "y";
        if (axis == "x")
            m_tan_x = t, m_tan_y = t * h / w;
        else if (axis == "y")
            m_tan_y = t, m_tan_x = t * w / h;
        else if (axis == "diagonal") {
            float d = std::sqrt(w * w + h * h);
            m_tan_x = t * w / d, m_tan_y = t * h / d;
        } else
            throw props.error("fov_axis", fmt::format("fov_axis '{}' is not one of x, y, "
                                                      "diagonal, smaller, larger",
                                                      axis));
        m_origin = m_to_world.apply_point({0, 0, 0});
    }

    std::pair<Ray, Color> sample_ray(Point2f pos, Point2f) const override {
        Point3f near_cam((1 - 2 * pos.x) * m_tan_x * m_near, (1 - 2 * pos.y) * m_tan_y * m_near,
                         m_near);
        // Transform the offset from the origin, not the near point: subtracting the origin
        // from a transformed point would cancel most of the direction's precision.
        Vector3f d = m_to_world.apply_vector(near_cam);
        float dist = norm(d);
        return {Ray(m_origin, d / dist, dist, dist * (m_far / m_near)), Color(1.f)};
    }

private:
    Transform m_to_world;
    Point3f m_origin;
    float m_near, m_far, m_tan_x = 0, m_tan_y = 0;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Perspective, "Pinhole perspective camera")
