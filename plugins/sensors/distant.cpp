// Distant radiance meter (Mitsuba 3 `distant`): the radiance leaving the scene along one
// direction, averaged over a target, in a 1x1 film. Rays travel along to_world's +Z (or
// `direction`, exclusive with to_world) and start two bounding-sphere radii before their
// target: a point (`target` as a point), a point drawn uniformly by area on a nested shape
// (`target` as a shape, which is not part of the scene), or without a target a point drawn
// uniformly on the cross section of the scene's bounding sphere. The aperture sample draws
// the target point. Light tracers do not connect to it.
#include "radiant/error.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "radiant/sensor.h"
#include "radiant/shape.h"
#include "radiant/warp.h"

namespace radiant {

class DistantSensor final : public Sensor {
public:
    explicit DistantSensor(const Properties &props) : Sensor(props) {
        if (m_film->width() != 1 || m_film->height() != 1)
            throw props.error("", "the film must be 1x1 pixels (as in Mitsuba)");
        props.ignore({"srf"});
        if (props.has("direction")) {
            if (props.has("to_world"))
                throw props.error("direction", "give direction or to_world, not both");
            Vector3f d = props.get_vector("direction");
            if (!(norm(d) > 0)) throw props.error("direction", "direction must not be zero");
            m_dir = normalize(d);
        } else {
            Vector3f d = props.get_transform("to_world", Transform()).apply_vector({0, 0, 1});
            if (!(norm(d) > 0)) throw props.error("to_world", "to_world flattens the view axis");
            m_dir = normalize(d);
        }
        for (auto &[name, obj] : props.take_named_objects(PluginKind::Shape)) {
            if (name != "target" || m_target_shape)
                throw props.error(name, "takes one nested <shape>, named \"target\"");
            m_target_shape = std::static_pointer_cast<Shape>(obj);
        }
        if (!m_target_shape && props.has("target")) m_target_point = props.get_point("target");
    }

    void set_scene(const Scene &scene) override {
        m_sphere = scene.bounding_sphere();
        m_sphere.radius = std::max(m_sphere.radius * (1 + 1e-4f), 1e-4f);
    }

    SensorRaySample sample_ray(Point2f, Point2f aperture) const override {
        Point3f target;
        if (m_target_shape) {
            PositionSample ps = m_target_shape->sample_position(aperture);
            // The average over the target: 1 / (pdf area), which is 1 for uniform sampling.
            float w = ps.pdf > 0 ? 1 / (ps.pdf * m_target_shape->surface_area()) : 0.f;
            return {Ray(ps.p - m_dir * (2 * m_sphere.radius), m_dir), Color(w)};
        }
        if (m_target_point) {
            target = *m_target_point;
        } else {
            Point2f o = warp::square_to_uniform_disk_concentric(aperture);
            Frame f(m_dir);
            target = m_sphere.center + (f.s * o.x + f.t * o.y) * m_sphere.radius;
        }
        return {Ray(target - m_dir * (2 * m_sphere.radius), m_dir), Color(1.f)};
    }

private:
    Vector3f m_dir;
    std::shared_ptr<Shape> m_target_shape;
    std::optional<Point3f> m_target_point;
    BoundingSphere m_sphere;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::DistantSensor,
                      "Distant radiance meter: radiance leaving the scene along one direction")
