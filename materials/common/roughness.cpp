#include "common/roughness.h"

#include "radiant/texture.h"

#include <algorithm>

namespace radiant {

Roughness::Roughness(const Properties &props, float default_alpha) {
    std::string dist = props.get_string("distribution", "beckmann");
    if (dist != "beckmann" && dist != "ggx")
        throw props.error("distribution", "distribution must be beckmann or ggx");
    m_type =
        dist == "ggx" ? MicrofacetDistribution::Type::GGX : MicrofacetDistribution::Type::Beckmann;
    for (const char *name : {"alpha", "alpha_u", "alpha_v"})
        if (props.has(name) && props.type_of(name) != PropertyType::Object &&
            !(props.get_float(name) > 0))
            throw props.error(name, "roughness must be positive");
    if (props.has("alpha")) {
        if (props.has("alpha_u") || props.has("alpha_v"))
            throw props.error("alpha", "give either alpha or alpha_u and alpha_v");
        m_alpha_u = m_alpha_v = props.get_float_texture("alpha");
    } else {
        m_alpha_u = props.get_float_texture("alpha_u", default_alpha);
        m_alpha_v = props.has("alpha_v") ? props.get_float_texture("alpha_v") : m_alpha_u;
    }
    m_visible = props.get_bool("sample_visible", true);
}

MicrofacetDistribution Roughness::at(const SurfaceInteraction &si) const {
    return {m_type, std::max(m_alpha_u->eval_1(si), 1e-4f), std::max(m_alpha_v->eval_1(si), 1e-4f),
            m_visible};
}

} // namespace radiant
