#include "common/perturbed_frame.h"

#include <algorithm>
#include <cmath>

namespace radiant {

PerturbedFrameBSDF::PerturbedFrameBSDF(const Properties &props) {
    auto bsdfs = props.take_objects(PluginKind::BSDF);
    if (bsdfs.size() != 1)
        throw props.error("", props.plugin_name() + " takes exactly one nested <bsdf>");
    m_nested = std::static_pointer_cast<BSDF>(bsdfs[0]);
    m_flags = m_nested->flags();
    m_flip_invalid = props.get_bool("flip_invalid_normals", true);
    m_shadowing = props.get_bool("use_shadowing_function", true);
}

namespace {

/// The shadowing that Mitsuba 3.9 applies to light arriving at a bumped or normal-mapped
/// surface (Conty Estevez, Lecocq and Stein, "A Microfacet-Based Shadowing Function to Solve
/// the Bump Terminator Problem", Ray Tracing Gems, 2019): the perturbation taken as a
/// microfacet roughness alpha^2 = tan^2(d) / 8 of the angle d between the perturbed and the
/// unperturbed normals (cos_d), and Smith's shadowing of the direction wo at its angle to the
/// unperturbed normal (cos_o). It darkens only grazing light and removes the terminator.
float bump_shadowing(float cos_o, float cos_d) {
    cos_d = std::min(std::abs(cos_d), 1.f);
    float alpha2 = std::clamp(0.125f * (1 - cos_d * cos_d) / (cos_d * cos_d), 0.f, 1.f);
    cos_o = std::max(std::abs(cos_o), 1e-6f);
    float tan2_o = (1 - cos_o * cos_o) / (cos_o * cos_o);
    return 2 / (1 + std::sqrt(1 + alpha2 * tan2_o));
}

} // namespace

float PerturbedFrameBSDF::shadowing(float cos_o, const SurfaceInteraction &p,
                                    const SurfaceInteraction &si) const {
    return m_shadowing ? bump_shadowing(cos_o, dot(p.sh_frame.n, si.sh_frame.n)) : 1.f;
}

SurfaceInteraction PerturbedFrameBSDF::perturbed(const SurfaceInteraction &si) const {
    auto [n, tangent] = perturbation(si);
    // A normal on the other side of wi than the shading normal is mirrored about the latter
    // (its tangential part negated), as Mitsuba 3.9 does (Schüssler et al. 2017: shading
    // normals face the incident direction); measured on 98 such directions, where its conductor
    // reflects about that normal. wi below the shading normal (a mesh's vertex normals) counts.
    if (m_flip_invalid && si.wi.z * dot(si.wi, n) <= 0) n = Vector3f(-n.x, -n.y, n.z);
    SurfaceInteraction p = si;
    float len = norm(n);
    // Where the normal is not a usable direction (zero or NaN, e.g. a degenerate normal map
    // texel or tangents that vanish at a sphere's pole), the unperturbed frame stays.
    if (len > 0 && std::isfinite(len))
        p.sh_frame = Frame::from_tangent(si.to_world(n / len), tangent);
    p.wi = p.to_local(si.to_world(si.wi));
    return p;
}

// The nested BSDF sees the perturbed frame. As in Mitsuba, a direction on different sides of
// the perturbed and the unperturbed shading normals gives nothing (light would otherwise leak
// through the surface, or reach it from below), and the value is shadowed by bump_shadowing
// (Mitsuba 3.9 measured: its eval is the nested one times that term, to 1e-11 in a fit over
// 200 directions; its pdf is the nested one).
WeightedBSDFSample PerturbedFrameBSDF::sample(const BSDFContext &ctx, const SurfaceInteraction &si,
                                              float u1, Point2f u2) const {
    SurfaceInteraction p = perturbed(si);
    auto [bs, weight] = m_nested->sample(ctx, p, u1, u2);
    if (weight.is_black()) return {bs, {}};
    Vector3f wo = si.to_local(p.to_world(bs.wo));
    bool same_side = bs.wo.z * wo.z > 0;
    float shadow = shadowing(wo.z, p, si);
    bs.wo = wo;
    return {bs, same_side ? weight * shadow : Color()};
}

Color PerturbedFrameBSDF::eval(const BSDFContext &ctx, const SurfaceInteraction &si,
                               Vector3f wo) const {
    SurfaceInteraction p = perturbed(si);
    Vector3f pwo = p.to_local(si.to_world(wo));
    if (!(wo.z * pwo.z > 0)) return {};
    return m_nested->eval(ctx, p, pwo) * shadowing(wo.z, p, si);
}

float PerturbedFrameBSDF::pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                              Vector3f wo) const {
    SurfaceInteraction p = perturbed(si);
    Vector3f pwo = p.to_local(si.to_world(wo));
    if (!(wo.z * pwo.z > 0)) return 0;
    return m_nested->pdf(ctx, p, pwo);
}

BSDFEvalPdf PerturbedFrameBSDF::eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                                         Vector3f wo) const {
    SurfaceInteraction p = perturbed(si);
    Vector3f pwo = p.to_local(si.to_world(wo));
    if (!(wo.z * pwo.z > 0)) return {};
    auto [value, pdf] = m_nested->eval_pdf(ctx, p, pwo);
    return {value * shadowing(wo.z, p, si), pdf};
}

} // namespace radiant
