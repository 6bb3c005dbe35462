#include "radiant/shape.h"
#include "radiant/bsdf.h"
#include "radiant/error.h"
#include "radiant/medium.h"
#include "radiant/sensor.h"

namespace radiant {

Shape::Shape(const Properties &props) {
    for (auto &obj : props.take_objects(PluginKind::BSDF)) {
        if (m_bsdf) throw props.error("", "a shape takes at most one <bsdf>");
        m_bsdf = std::static_pointer_cast<BSDF>(obj);
    }
    for (auto &obj : props.take_objects(PluginKind::Emitter)) {
        if (m_emitter) throw props.error("", "a shape takes at most one <emitter>");
        m_emitter = std::static_pointer_cast<Emitter>(obj);
    }
    for (auto &obj : props.take_objects(PluginKind::Sensor)) {
        if (m_sensor) throw props.error("", "a shape takes at most one <sensor>");
        m_sensor = std::static_pointer_cast<Sensor>(obj);
    }
    for (auto &[name, obj] : props.take_named_objects(PluginKind::Medium)) {
        if (name != "interior" && name != "exterior")
            throw props.error(name,
                              "a shape's <medium> must be named \"interior\" or \"exterior\"");
        (name == "interior" ? m_interior : m_exterior) = std::static_pointer_cast<Medium>(obj);
    }
}

bool SurfaceInteraction::is_medium_transition() const {
    return shape && shape->interior_medium() != shape->exterior_medium();
}

const Medium *SurfaceInteraction::target_medium(const Vector3f &d) const {
    if (!shape) return nullptr;
    return dot(d, n) > 0 ? shape->exterior_medium() : shape->interior_medium();
}

DirectionSample Shape::sample_direction(const SurfaceInteraction &ref, Point2f u) const {
    PositionSample ps = sample_position(u);
    DirectionSample ds;
    ds.p = ps.p, ds.n = ps.n, ds.uv = ps.uv;
    Vector3f d = ps.p - ref.p;
    float dist2 = squared_norm(d);
    ds.dist = std::sqrt(dist2);
    if (ds.dist == 0 || ps.pdf == 0) return ds;
    ds.d = d / ds.dist;
    float cos = absdot(ds.d, ps.n);
    ds.pdf = cos > 0 ? ps.pdf * dist2 / cos : 0;
    return ds;
}

float Shape::pdf_direction(const SurfaceInteraction &ref, const DirectionSample &ds) const {
    float area = surface_area();
    float cos = absdot(ds.d, ds.n);
    if (area <= 0 || cos == 0) return 0;
    return ds.dist * ds.dist / (cos * area);
}

const Transform &Shape::instance_to_world() const {
    static const Transform identity;
    return identity;
}

Color Shape::eval_attribute(const std::string &name, const SurfaceInteraction &, int *) const {
    fail("mesh attribute '{}' requested from a {} shape, which has no mesh attributes", name,
         plugin_name());
}

} // namespace radiant
