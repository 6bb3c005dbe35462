// Radiance meter (Mitsuba 3 `radiancemeter`): the radiance arriving at one point from one
// direction, recorded into a 1x1 film. The ray starts at `origin` and looks along `direction`
// (both given, or neither), or at to_world's origin along its +Z axis. Every film sample is the
// same ray, so the reconstruction filter cannot change the value; light tracers cannot
// connect to it (a delta in position and direction), as in Mitsuba.
#include "radiant/plugin.h"
#include "radiant/sensor.h"

namespace radiant {

class RadianceMeter final : public Sensor {
public:
    explicit RadianceMeter(const Properties &props) : Sensor(props) {
        if (m_film->width() != 1 || m_film->height() != 1)
            throw props.error("", "the film must be 1x1 pixels (as in Mitsuba)");
        bool origin = props.has("origin"), direction = props.has("direction");
        if (origin != direction)
            throw props.error(origin ? "origin" : "direction",
                              "give both origin and direction, or to_world");
        if (origin && props.has("to_world"))
            throw props.error("to_world", "give origin and direction or to_world, "
                                          "not both");
        props.ignore({"srf"});
        if (origin) {
            m_origin = props.get_point("origin");
            Vector3f d = props.get_vector("direction");
            if (!(norm(d) > 0)) throw props.error("direction", "direction must not be zero");
            m_dir = normalize(d);
        } else {
            Transform t = props.get_transform("to_world", Transform());
            m_origin = t.apply_point({0, 0, 0});
            Vector3f d = t.apply_vector({0, 0, 1});
            if (!(norm(d) > 0)) throw props.error("to_world", "to_world flattens the view axis");
            m_dir = normalize(d);
        }
    }

    /// The one ray, whatever the film position and aperture sample.
    SensorRaySample sample_ray(Point2f, Point2f) const override {
        return {Ray(m_origin, m_dir), Color(1.f)};
    }

private:
    Point3f m_origin;
    Vector3f m_dir;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RadianceMeter, "Radiance meter: one ray into a 1x1 film")
