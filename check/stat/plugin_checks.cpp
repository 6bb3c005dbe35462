#include "stat/plugin_checks.h"

#include "radiant/compare.h"
#include "radiant/emitter.h"
#include "radiant/integrator.h"
#include "radiant/parser.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"
#include "stat/bsdf_checks.h"
#include "stat/medium_checks.h"
#include "stat/reference_scenes.h"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

#include <cmath>

namespace radiant::test {

namespace {

// Furnaces are judged by the spread of the image means of FurnaceRuns independent renders
// (sampler seeds) of FurnacePasses samples or passes each (Student's t): the variance of the
// samples within one render cannot see randomness that they all share (photonmapper's photon
// map, radiosity's form factors), nor does an integrator that does not render per sample
// (sppm) have one. No bias is allowed: in a furnace the irradiance is uniform and a sphere's
// surface within distance r of a point on it has area pi r^2, so sppm's estimate
// sum_i Phi_i / (pi R_i^2), whose radius R_i depends only on the passes before i, is unbiased
// at any pass count, and so is photonmapper's k-nearest estimate (the k-th photon, on the
// kernel's edge, weighs zero: E[(k - 1) / (pi r_k^2)] is the density). tests/test_plugin_checks.cpp
// shows that the closed sphere's runs reject sppm 0.5% too bright (its kernel 1% too large)
// at 25000 photons per pass.
constexpr int FurnaceRuns = 8, FurnacePasses = 32;

std::string pass_fail(bool ok) {
    return ok ? "pass" : "FAIL";
}

std::vector<CheckResult> check_bsdf(const std::string &name, const PluginCheckOptions &o) {
    std::vector<CheckResult> out;
    auto bsdf = make_bsdf(name, o.params);
    std::vector<float> cosines = test_cosines();
    const bool transmits = bsdf->flags() & (DiffuseTransmission | GlossyTransmission);
    if (transmits)
        for (size_t i = 0, n = cosines.size(); i < n; ++i) cosines.push_back(-cosines[i]);
    const double level = sidak(o.alpha, int(cosines.size()));
    SphereChi2Config cfg;
    cfg.sample_count = o.sample_count;
    // Fine integration of the pdf per cell: glossy lobes at grazing angles are narrow.
    cfg.sub_grid = 64;
    for (float c : cosines) {
        SurfaceInteraction si = local_interaction(c);
        std::string where = fmt::format("cos(theta_i) {:+.3f}", c);
        if (bsdf->flags() & Smooth) {
            BSDFChi2Check chk = check_sampling(*bsdf, si, cfg);
            out.push_back({"chi-square sample vs pdf, " + where, pass_fail(chk.chi2.passes(level)),
                           chk.chi2.message.empty()
                               ? fmt::format("p = {:.3g} (level {:.2g})", chk.chi2.p_value, level)
                               : chk.chi2.message});
            out.push_back({"weight = eval / pdf, " + where,
                           pass_fail(chk.weight_mismatches + chk.bad_values == 0),
                           chk.first_problem.empty() ? "all samples" : chk.first_problem});
        }
        // Energy is bounded, radiance is not: from the dense side a radiance-mode refraction
        // gains 1/eta^2. Both modes are checked, each as energy.
        int bad = 0, bad_importance = 0;
        Color a = energy_albedo(*bsdf, si, o.sample_count, bad),
              ai = energy_albedo(*bsdf, si, o.sample_count, bad_importance, 3,
                                 {TransportMode::Importance});
        out.push_back({"white furnace: albedo <= 1, " + where,
                       pass_fail(std::max(a.max_value(), ai.max_value()) <= 1.005f &&
                                 bad + bad_importance == 0),
                       fmt::format("radiance mode x eta^2 ({:.4f}, {:.4f}, {:.4f}), importance "
                                   "mode ({:.4f}, {:.4f}, {:.4f})",
                                   a.r, a.g, a.b, ai.r, ai.g, ai.b)});
    }
    if (bsdf->flags() & Smooth)
        out.push_back({"reciprocity f(wi, wo) = f(wo, wi)", "info",
                       fmt::format("max relative difference {:.3g}",
                                   reciprocity_error(*bsdf, 2000, transmits))});
    std::string mismatch = eval_pdf_mismatch(*bsdf);
    out.push_back({"eval_pdf = eval and pdf, bit for bit", pass_fail(mismatch.empty()),
                   mismatch.empty() ? "all directions" : mismatch});
    std::string bad = find_bad_values(*bsdf);
    out.push_back({"no NaN, Inf or negative values (grazing, back-facing)", pass_fail(bad.empty()),
                   bad.empty() ? "none" : bad});
    return out;
}

struct FurnaceResult {
    double mean, se, p;
};

/// Renders `body` FurnaceRuns times with the integrator under test; returns the mean of the
/// image means, its standard error and the two-sided p-value (Student's t) against `expected`.
FurnaceResult furnace(const std::string &name, const PluginCheckOptions &o, const std::string &body,
                      double expected) {
    std::vector<double> means;
    for (int run = 0; run < FurnaceRuns; ++run) {
        std::string xml = fmt::format(
            R"(<scene version="3.0.0"><integrator type="{}">{}</integrator>
        <sensor type="perspective"><float name="fov" value="20"/>
            <transform name="to_world"><lookat origin="0, 0, 0.5" target="0, 0, -1" up="0, 1, 0"/></transform>
            <sampler type="independent"><integer name="sample_count" value="{}"/>
                <integer name="seed" value="{}"/></sampler>
            <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
                <rfilter type="box"/></film></sensor>{}</scene>)",
            name, o.params, FurnacePasses, 1000 + run, body);
        Scene scene(load_scene_string(xml));
        scene.integrator().preprocess(scene, {});
        scene.integrator().render(scene, {});
        Image img = scene.sensor().film().develop();
        double sum = 0;
        for (float v : img.data) sum += v;
        means.push_back(sum / double(img.data.size()));
    }
    double mean = 0, var = 0;
    for (double m : means) mean += m / FurnaceRuns;
    for (double m : means) var += (m - mean) * (m - mean) / (FurnaceRuns - 1) / FurnaceRuns;
    const double se = std::sqrt(var), d = std::abs(mean - expected);
    using namespace boost::math;
    // A render without noise (a deterministic integrator) is judged against float rounding:
    // 1e-7 of the expected value is one standard error.
    if (!(se > 0)) return {mean, se, 2 * cdf(complement(normal(), d / (1e-7 * expected)))};
    return {mean, se, 2 * cdf(complement(students_t(FurnaceRuns - 1), d / se))};
}

std::vector<CheckResult> check_integrator(const std::string &name, const PluginCheckOptions &o) {
    std::vector<CheckResult> out;
    Transport t;
    bool per_sample = true;
    {
        Properties props(name, {});
        auto obj = PluginRegistry::instance().create(name, PluginKind::Integrator, props);
        auto integrator = std::static_pointer_cast<Integrator>(obj);
        t = integrator->transport();
        per_sample = dynamic_cast<const SamplingIntegrator *>(integrator.get()) ||
                     integrator->can_record_moments();
    }
    const char *names[] = {"full", "direct only", "Whitted's subset", "diffuse only"};
    out.push_back({"declared light transport", "info", names[int(t)]});
    // Inside a closed, emitting diffuse sphere (Le = 1, albedo 0.5): every bounce sees the same
    // radiance, so full transport gives Le / (1 - albedo) = 2, direct light alone 1.5.
    const std::string closed = R"(<shape type="sphere"><boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)";
    // A convex diffuse sphere filling the view under a uniform sky: it sees only the sky, so
    // every transport gives albedo * sky = 0.5.
    const std::string convex = R"(<shape type="sphere"><point name="center" value="0, 0, -1.5"/>
        <float name="radius" value="1"/><bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
        <emitter type="constant"><rgb name="radiance" value="1"/></emitter>)";
    struct Case {
        std::string label, body;
        double expected;
        bool applies;
    };
    bool full = t == Transport::Full || t == Transport::DiffuseOnly;
    std::vector<Case> cases = {
        {"furnace: inside an emitting sphere = 1 / (1 - albedo)", closed, 2.0, full},
        {"furnace: inside an emitting sphere = Le + albedo Le", closed, 1.5, !full},
        {"convex sphere under a uniform sky = albedo x sky", convex, 0.5, true}};
    // Reference scenes whose transport the integrator solves: all for full transport, the
    // !whitted ones for Whitted's subset; none exist for the others. Scenes that render with
    // their own integrator (!own-integrator) test that one, not the plugin checked here.
    std::vector<RefScene> refs;
    std::filesystem::path root = reference_root();
    if (o.reference_spp > 0 && !root.empty() && (t == Transport::Full || t == Transport::Whitted))
        for (const RefScene &s : read_reference_list(root))
            if ((t == Transport::Full || s.flags.count("whitted")) &&
                !s.flags.count("own-integrator"))
                refs.push_back(s);
    // The reference scenes of an integrator that does not render per sample are reported,
    // not tested (below), so they take no share of the significance.
    int applicable = per_sample ? int(refs.size()) : 0;
    for (const Case &c : cases) applicable += c.applies;
    const double level = sidak(o.alpha, applicable);
    for (const Case &c : cases) {
        if (!c.applies) continue;
        try {
            FurnaceResult r = furnace(name, o, c.body, c.expected);
            out.push_back({c.label, pass_fail(r.p >= level),
                           fmt::format("mean {:.5f} +- {:.5f}, expected {}, p = {:.3g} (level "
                                       "{:.2g})",
                                       r.mean, r.se, c.expected, r.p, level)});
        } catch (const Error &e) {
            out.push_back({c.label, "skip", std::string("refused: ") + e.what()});
        }
    }
    CompareOptions copts;
    copts.alpha = level;
    for (const RefScene &s : refs) {
        // !radiant-ref scenes use models Mitsuba 3 lacks; radiant made their references.
        std::string label = "reference scene " + s.name +
                            (s.flags.count("radiant-ref") ? " (radiant's own)" : " (Mitsuba 3)");
        // Participating media need an integrator that traces them; path would ignore them.
        if (s.flags.count("volpath") && name != scene_integrator(s)) {
            out.push_back(
                {label, "skip", "participating media: rendered by " + scene_integrator(s)});
            continue;
        }
        try {
            Estimate e = render_reference_scene(root, s, {}, integrator_tag(s),
                                                fmt::format("<integrator type=\"{}\">", name),
                                                o.reference_spp, 1, per_sample);
            Estimate ref = read_reference(root, s);
            if (per_sample) {
                CompareResult r = compare(e, ref, copts);
                out.push_back({label, pass_fail(r.passed()), r.summary()});
            } else {
                // A consistent estimator without per-sample variance (its bias shrinks with
                // the sample count): the error is reported, the suite's convergence tests judge.
                CompareResult r = compare(e, ref, copts);
                out.push_back({label, "info",
                               fmt::format("relMSE {:.3g} (reference noise subtracted), bias "
                                           "{:+.2f}%",
                                           relmse_corrected(e.mean, ref), 100 * r.bias)});
            }
        } catch (const Error &e) {
            out.push_back({label, "skip", std::string("refused: ") + e.what()});
        }
    }
    if (refs.empty() && (t == Transport::DirectOnly || t == Transport::DiffuseOnly))
        out.push_back({"reference scenes", "skip", "none exist for this transport"});
    return out;
}

std::vector<CheckResult> check_emitter(const std::string &name, const PluginCheckOptions &o) {
    std::vector<CheckResult> out;
    std::string alone = fmt::format(
        R"(<scene version="3.0.0"><emitter type="{}">{}</emitter></scene>)", name, o.params);
    // A surface emitter needs a shape: a sphere in front of the reference point.
    std::string on_shape = fmt::format(
        R"(<scene version="3.0.0"><shape type="sphere"><point name="center" value="0.3, 0.2, 2"/>
           <float name="radius" value="0.8"/><emitter type="{}">{}</emitter></shape></scene>)",
        name, o.params);
    SceneObjects objs;
    try {
        objs = load_scene_string(alone);
        if (objs.emitters.empty() || (objs.emitters[0]->flags() & EmitterSurface))
            objs = load_scene_string(on_shape);
    } catch (const Error &) {
        objs = load_scene_string(on_shape);
    }
    Scene scene(std::move(objs));
    const Emitter *em = scene.emitters().at(0).get();
    SurfaceInteraction ref;
    ref.p = {0, 0, 0}, ref.n = {0, 0, 1}, ref.sh_frame = Frame(ref.n), ref.t = 1;
    if (em->is_delta()) {
        auto [ds, w] = em->sample_direction(ref, {0.3f, 0.7f});
        out.push_back({"delta emitter: sample is finite and non-negative",
                       pass_fail(w.is_finite() && w.r >= 0 && w.g >= 0 && w.b >= 0),
                       fmt::format("weight ({:.4g}, {:.4g}, {:.4g})", w.r, w.g, w.b)});
        out.push_back(
            {"chi-square of direction sampling", "skip", "a delta emitter has no density"});
        return out;
    }
    // The emitter's point and density in direction d, found by tracing from the reference.
    auto sample_at = [&](Vector3f d, DirectionSample &ds) {
        ds = {};
        ds.d = d;
        SurfaceInteraction si = scene.ray_intersect(ref.spawn_ray(d));
        if (si.is_valid()) {
            if (si.emitter() != em) return false;
            ds.p = si.p, ds.n = si.n, ds.uv = si.uv, ds.dist = si.t;
            return true;
        }
        ds.dist = Inf;
        return bool(em->flags() & EmitterInfinite);
    };
    int mismatches = 0;
    std::string first;
    auto sampler = [&](Point2f u) -> std::optional<Vector3f> {
        auto [ds, w] = em->sample_direction(ref, u);
        if (w.is_black() || ds.pdf <= 0) return std::nullopt;
        // The weight must be the emitted radiance over the density.
        Ray ray = ref.spawn_ray(ds.d);
        SurfaceInteraction si = scene.ray_intersect(ray);
        Color Le = si.is_valid() ? (si.emitter() == em ? em->eval(si) : Color())
                                 : em->eval_environment(ray);
        Color expect = Le / ds.pdf;
        if (!(std::abs(expect.g - w.g) <= 1e-3f * std::max(1.f, expect.g))) {
            if (first.empty())
                first =
                    fmt::format("weight {} but radiance/pdf {} towards ({:.3f}, {:.3f}, {:.3f})",
                                w.g, expect.g, ds.d.x, ds.d.y, ds.d.z);
            ++mismatches;
        }
        return ds.d;
    };
    auto pdf = [&](Vector3f d) {
        DirectionSample ds;
        return sample_at(d, ds) ? em->pdf_direction(ref, ds) : 0.f;
    };
    SphereChi2Config cfg;
    cfg.sample_count = o.sample_count;
    cfg.sub_grid = 64;
    Chi2Result r = sphere_chi2_test(sampler, pdf, cfg);
    out.push_back({"chi-square of direction sampling vs pdf", pass_fail(r.passes(o.alpha)),
                   r.message.empty() ? fmt::format("p = {:.3g}", r.p_value) : r.message});
    out.push_back({"sample weight = radiance / pdf", pass_fail(mismatches == 0),
                   first.empty() ? "all samples" : first});
    return out;
}

} // namespace

CheckSummary summarise(const std::vector<CheckResult> &results) {
    CheckSummary s;
    for (const CheckResult &r : results) {
        s.passed += r.status == "pass";
        s.failed += r.status == "FAIL";
        s.skipped += r.status == "skip";
    }
    return s;
}

std::vector<CheckResult> check_plugin(const std::string &name, const PluginCheckOptions &opts) {
    const PluginKind kind = PluginRegistry::instance().find(name).kind;
    switch (kind) {
    case PluginKind::BSDF:
        return check_bsdf(name, opts);
    case PluginKind::Integrator:
        return check_integrator(name, opts);
    case PluginKind::Emitter:
        return check_emitter(name, opts);
    case PluginKind::Medium:
        return check_medium_plugin(name, opts);
    case PluginKind::PhaseFunction:
        return check_phase_plugin(name, opts);
    default:
        return {{"checks for this kind of plugin", "skip",
                 std::string("none yet for <") + kind_tag(kind) + ">"}};
    }
}

} // namespace radiant::test
