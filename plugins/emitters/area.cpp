// Diffuse area light (Mitsuba 3 `area`): uniform radiance from the front side of its shape.
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "radiant/texture.h"
#include "radiant/warp.h"

#include <optional>

namespace radiant {

class AreaLight final : public Emitter {
public:
    explicit AreaLight(const Properties &props) {
        m_radiance = props.get_texture("radiance", Color(1.f));
        if (std::dynamic_pointer_cast<ConstantTexture>(m_radiance))
            m_constant = m_radiance->maximum();
        m_flags = EmitterSurface;
    }

    void set_shape(const Shape *shape) override { m_shape = shape; }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f u) const override {
        DirectionSample ds = m_shape->sample_direction(ref, u);
        if (ds.pdf <= 0 || dot(ds.d, ds.n) >= 0) return {ds, {}};
        if (m_constant) return {ds, *m_constant / ds.pdf};
        SurfaceInteraction at;
        at.p = ds.p, at.n = ds.n, at.shape = m_shape;
        at.uv = ds.uv;
        return {ds, m_radiance->eval(at) / ds.pdf};
    }

    float pdf_direction(const SurfaceInteraction &ref, const DirectionSample &ds) const override {
        if (dot(ds.d, ds.n) >= 0) return 0;
        return m_shape->pdf_direction(ref, ds);
    }

    Color eval(const SurfaceInteraction &si) const override {
        if (!(si.wi.z > 0)) return {};
        return m_constant ? *m_constant : m_radiance->eval(si);
    }

    EmitterRaySample sample_ray(Point2f u1, Point2f u2) const override {
        PositionSample ps = m_shape->sample_position(u1);
        if (ps.pdf <= 0) return {{}, {}};
        Frame frame(ps.n);
        Vector3f d = frame.to_world(warp::square_to_cosine_hemisphere(u2));
        SurfaceInteraction at;
        at.p = ps.p, at.n = ps.n, at.uv = ps.uv, at.shape = m_shape;
        // Le * cos / (pdf_area * cos / pi).
        Color w = m_radiance->eval(at) * (Pi / ps.pdf);
        SurfaceInteraction origin;
        origin.p = ps.p, origin.n = ps.n;
        origin.p_error = abs(ps.p) * gamma_bound(8);
        return {origin.spawn_ray(d), w};
    }

    float power() const override {
        return Pi * m_shape->surface_area() * m_radiance->mean().mean();
    }

private:
    std::shared_ptr<Texture> m_radiance;
    /// The radiance where it is a constant: a light sample then builds no interaction for the
    /// texture's virtual call.
    std::optional<Color> m_constant;
    const Shape *m_shape = nullptr;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::AreaLight, "Diffuse area light on a shape")
