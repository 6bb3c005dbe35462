#include "common/roughness.h"

#include "radiant/texture.h"

#include <algorithm>
#include <string>

namespace radiant {

namespace {

MicrofacetDistribution::Type read_type(const Properties &props) {
    std::string dist = props.get_string("distribution", "beckmann");
    if (dist != "beckmann" && dist != "ggx")
        throw props.error("distribution", "distribution must be beckmann or ggx");
    return dist == "ggx" ? MicrofacetDistribution::Type::GGX
                         : MicrofacetDistribution::Type::Beckmann;
}

} // namespace

Roughness::Roughness(const Properties &props, float default_alpha) {
    m_type = read_type(props);
    for (const char *name : {"alpha", "alpha_u", "alpha_v"})
        if (props.has(name) && props.type_of(name) != PropertyType::Object &&
            !(props.get_float_texture(name)->mean().r > 0))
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

MicrofacetDistribution read_isotropic_roughness(const Properties &props, float default_alpha,
                                                const char *who) {
    MicrofacetDistribution::Type type = read_type(props);
    float alpha = default_alpha;
    if (props.has("alpha")) {
        if (props.has("alpha_u") || props.has("alpha_v"))
            throw props.error("alpha", "give either alpha or alpha_u and alpha_v");
        alpha = props.get_float("alpha");
    } else if (props.has("alpha_u") || props.has("alpha_v")) {
        alpha = props.get_float("alpha_u");
        if (props.get_float("alpha_v") != alpha)
            throw props.error("alpha_v", std::string(who) +
                                             " does not support anisotropic roughness (as in "
                                             "Mitsuba)");
    }
    if (!(alpha > 0)) throw props.error("alpha", "roughness must be positive");
    // Below 1e-4 the lobe is narrower than float directions resolve (Mitsuba's clamp).
    alpha = std::max(alpha, 1e-4f);
    return {type, alpha, alpha, props.get_bool("sample_visible", true)};
}

} // namespace radiant
