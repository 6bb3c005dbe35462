// Directional area light (Mitsuba 3 `directionalarea`): each point of its shape emits
// `radiance` along the surface normal only, a beam of parallel light the shape's size. The
// emission is a delta in direction, so no ray from a reference point can find it (its
// sample_direction, pdf and eval are zero, as in Mitsuba): only light tracing renders it
// (`ptracer`; `path` and the others see nothing of it, as in Mitsuba).
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "radiant/texture.h"

namespace radiant {

class DirectionalAreaLight final : public Emitter {
public:
    explicit DirectionalAreaLight(const Properties &props) {
        m_radiance = props.get_texture("radiance", Color(1.f));
        m_flags = EmitterSurface | EmitterDeltaDirection;
    }

    void set_shape(const Shape *shape) override { m_shape = shape; }

    /// No connection: the one point that lights `ref` lies along -n and would have to be found
    /// exactly (Mitsuba makes no connection either).
    WeightedDirectionSample sample_direction(const SurfaceInteraction &, Point2f) const override {
        return {{}, {}};
    }
    float pdf_direction(const SurfaceInteraction &, const DirectionSample &) const override {
        return 0;
    }

    /// A uniform point of the shape and its normal; the weight is radiance / pdf_area, the
    /// flux of the beam through that point per unit of its cross-section.
    EmitterRaySample sample_ray(Point2f u1, Point2f) const override {
        PositionSample ps = m_shape->sample_position(u1);
        if (ps.pdf <= 0) return {{}, {}};
        SurfaceInteraction at;
        at.p = ps.p, at.n = ps.n, at.uv = ps.uv, at.shape = m_shape;
        SurfaceInteraction origin;
        origin.p = ps.p, origin.n = ps.n;
        origin.p_error = abs(ps.p) * gamma_bound(8);
        return {origin.spawn_ray(ps.n), m_radiance->eval(at) / ps.pdf};
    }

    /// Radiance times area: the beam's flux.
    float power() const override { return m_shape->surface_area() * m_radiance->mean().mean(); }

private:
    std::shared_ptr<Texture> m_radiance;
    const Shape *m_shape = nullptr;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::DirectionalAreaLight, "Area light emitting along its normal only")
