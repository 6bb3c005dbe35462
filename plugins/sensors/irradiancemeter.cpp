// Irradiance meter (Mitsuba 3 `irradiancemeter`): nested in a shape, it measures the irradiance
// averaged over the shape's surface, the power arriving per unit area. A ray starts at a point
// drawn uniformly by area on the shape and leaves along a cosine-weighted direction about its
// normal; its weight pi makes the radiance it brings back an estimate of irradiance there, and
// the uniform point makes the pixel the average over the surface. Meant for a 1x1 film (every
// pixel is the same estimate). Light tracers do not connect to it.
#include "radiant/error.h"
#include "radiant/plugin.h"
#include "radiant/sensor.h"
#include "radiant/shape.h"
#include "radiant/warp.h"

namespace radiant {

class IrradianceMeter final : public Sensor {
public:
    explicit IrradianceMeter(const Properties &props) : Sensor(props), m_loc(props.location()) {
        if (props.has("to_world"))
            throw props.error("to_world", "irradiancemeter takes its placement from the shape it "
                                          "is nested in, not a to_world");
        props.ignore({"srf"});
    }

    void set_shape(const Shape *shape) override { m_shape = shape; }

    void set_scene(const Scene &) override {
        if (!m_shape) throw Error("irradiancemeter must be nested in a <shape>", m_loc);
    }

    SensorRaySample sample_ray(Point2f pos, Point2f aperture) const override {
        PositionSample ps = m_shape->sample_position(pos);
        if (!(ps.pdf > 0)) return {Ray(ps.p, ps.n), Color(0.f)};
        SurfaceInteraction at;
        at.p = ps.p, at.n = ps.n, at.uv = ps.uv, at.shape = m_shape;
        at.sh_frame = Frame(ps.n);
        at.p_error = abs(ps.p) * gamma_bound(8);
        Vector3f d = at.sh_frame.to_world(warp::square_to_cosine_hemisphere(aperture));
        return {at.spawn_ray(d), Color(Pi)};
    }

private:
    SourceLocation m_loc;
    const Shape *m_shape = nullptr;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::IrradianceMeter,
                      "Irradiance meter: the irradiance averaged over the shape it is nested in")
