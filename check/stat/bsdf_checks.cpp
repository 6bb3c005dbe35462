#include "stat/bsdf_checks.h"

#include "radiant/parser.h"
#include "radiant/shape.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace radiant::test {

namespace {

bool good(const Color &c) {
    return c.is_finite() && c.r >= 0 && c.g >= 0 && c.b >= 0;
}

/// Uniform floats in [0, 1) from mt19937_64, identical on every standard library.
struct Uniform {
    std::mt19937_64 rng;
    explicit Uniform(std::uint64_t seed) : rng(seed) {}
    float operator()() { return float(rng() >> 40) * 0x1p-24f; }
};

Vector3f direction(float cos_theta, float phi) {
    float s = safe_sqrt(1 - cos_theta * cos_theta);
    return {s * std::cos(phi), s * std::sin(phi), cos_theta};
}

} // namespace

std::shared_ptr<BSDF> make_bsdf(const std::string &type, const std::string &params) {
    auto objs = load_scene_string(fmt::format(
        R"(<scene version="3.0.0"><shape type="rectangle"><bsdf type="{}">{}</bsdf></shape></scene>)",
        type, params));
    const std::shared_ptr<Shape> &shape = objs.shapes.at(0);
    return std::const_pointer_cast<BSDF>(std::shared_ptr<const BSDF>(shape, shape->bsdf()));
}

SurfaceInteraction local_interaction(float cos_theta, float phi, Point2f uv) {
    SurfaceInteraction si;
    si.wi = direction(cos_theta, phi);
    si.uv = uv;
    si.dp_du = {1, 0, 0}, si.dp_dv = {0, 1, 0};
    si.t = 1;
    return si;
}

std::vector<float> test_cosines(std::uint64_t seed) {
    Uniform u(seed);
    std::vector<float> c;
    for (int i = 0; i < 5; ++i) c.push_back(0.05f + 0.9f * u());
    c.push_back(std::cos(radians(89)));
    return c;
}

BSDFChi2Check check_sampling(const BSDF &bsdf, const SurfaceInteraction &si,
                             const SphereChi2Config &config, const DirectionPdf &pdf_override,
                             const BSDFContext &ctx) {
    BSDFChi2Check out;
    Uniform u1(config.seed + 1000);
    auto note = [&](std::string msg) {
        if (out.first_problem.empty()) out.first_problem = std::move(msg);
    };
    auto sampler = [&](Point2f u) -> std::optional<Vector3f> {
        float lobe = u1();
        auto [bs, w] = bsdf.sample(ctx, si, lobe, u);
        if (!good(w)) {
            ++out.bad_values;
            note(fmt::format("sample weight ({}, {}, {})", w.r, w.g, w.b));
            return std::nullopt;
        }
        if (w.is_black() || (bs.sampled_flags & Delta)) return std::nullopt;
        float pdf = bsdf.pdf(ctx, si, bs.wo);
        Color expect = bsdf.eval(ctx, si, bs.wo) / pdf;
        for (int k = 0; k < 3; ++k)
            if (!(std::abs(w[k] - expect[k]) <= 1e-3f * std::max(1.f, expect[k]))) {
                ++out.weight_mismatches;
                note(fmt::format("weight {} but eval/pdf {} at wo ({}, {}, {})", w[k], expect[k],
                                 bs.wo.x, bs.wo.y, bs.wo.z));
                break;
            }
        return bs.wo;
    };
    DirectionPdf pdf = pdf_override;
    if (!pdf) pdf = [&](Vector3f wo) { return bsdf.pdf(ctx, si, wo); };
    out.chi2 = sphere_chi2_test(sampler, pdf, config);
    return out;
}

namespace {

/// Mean sample weight, each weight times its sample's eta^2 when `undo_eta2`.
Color mean_weight(const BSDF &bsdf, const SurfaceInteraction &si, int n, int &bad_values,
                  std::uint64_t seed, const BSDFContext &ctx, bool undo_eta2) {
    Uniform u(seed);
    double sum[3] = {0, 0, 0};
    bad_values = 0;
    for (int i = 0; i < n; ++i) {
        float lobe = u(), a = u(), b = u();
        auto [bs, w] = bsdf.sample(ctx, si, lobe, {a, b});
        if (!good(w)) {
            ++bad_values;
            continue;
        }
        if (undo_eta2) w *= bs.eta * bs.eta;
        for (int k = 0; k < 3; ++k) sum[k] += w[k];
    }
    return Color(float(sum[0] / n), float(sum[1] / n), float(sum[2] / n));
}

} // namespace

Color directional_albedo(const BSDF &bsdf, const SurfaceInteraction &si, int n, int &bad_values,
                         std::uint64_t seed, const BSDFContext &ctx) {
    return mean_weight(bsdf, si, n, bad_values, seed, ctx, false);
}

Color energy_albedo(const BSDF &bsdf, const SurfaceInteraction &si, int n, int &bad_values,
                    std::uint64_t seed, const BSDFContext &ctx) {
    return mean_weight(bsdf, si, n, bad_values, seed, ctx, ctx.mode == TransportMode::Radiance);
}

double reciprocity_error(const BSDF &bsdf, int pairs, bool transmission, std::uint64_t seed) {
    Uniform u(seed);
    const BSDFContext ctx;
    double worst = 0;
    for (int i = 0; i < pairs; ++i) {
        float c1 = 0.05f + 0.95f * u(), c2 = 0.05f + 0.95f * u();
        if (transmission && u() < 0.5f) c2 = -c2;
        Vector3f a = direction(c1, 2 * Pi * u()), b = direction(c2, 2 * Pi * u());
        SurfaceInteraction sa = local_interaction(c1), sb = local_interaction(c2);
        sa.wi = a, sb.wi = b;
        Color fab = bsdf.eval(ctx, sa, b) / std::abs(b.z),
              fba = bsdf.eval(ctx, sb, a) / std::abs(a.z);
        for (int k = 0; k < 3; ++k) {
            double scale = std::max({double(fab[k]), double(fba[k]), 1e-6});
            worst = std::max(worst, std::abs(double(fab[k]) - fba[k]) / scale);
        }
    }
    return worst;
}

std::string eval_pdf_mismatch(const BSDF &bsdf, int n, const BSDFContext &ctx) {
    std::vector<float> cosines = test_cosines();
    for (size_t i = 0, m = cosines.size(); i < m; ++i) cosines.push_back(-cosines[i]);
    cosines.insert(cosines.end(), {1e-3f, -1e-7f});
    // Equal floats, or NaN in both: eval_pdf must be the two calls, not a close value.
    auto same = [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    Uniform u(23);
    for (float ci : cosines) {
        SurfaceInteraction si = local_interaction(ci, 2 * Pi * u());
        for (int i = 0; i < n; ++i) {
            Vector3f wo = direction(2 * u() - 1, 2 * Pi * u());
            auto [value, pdf] = bsdf.eval_pdf(ctx, si, wo);
            Color f = bsdf.eval(ctx, si, wo);
            float p = bsdf.pdf(ctx, si, wo);
            if (!same(value.r, f.r) || !same(value.g, f.g) || !same(value.b, f.b) || !same(pdf, p))
                return fmt::format("cos_i {} wo ({}, {}, {}): eval_pdf ({}, {}, {}) pdf {}, eval "
                                   "({}, {}, {}) pdf {}",
                                   ci, wo.x, wo.y, wo.z, value.r, value.g, value.b, pdf, f.r, f.g,
                                   f.b, p);
        }
    }
    return "";
}

std::string find_bad_values(const BSDF &bsdf, const BSDFContext &ctx) {
    std::vector<float> cosines = {1, 0.5f, 1e-3f, 1e-7f, 0, -1e-7f, -0.5f, -1};
    Uniform u(17);
    for (float ci : cosines)
        for (float co : cosines) {
            SurfaceInteraction si = local_interaction(ci, 0.4f);
            Vector3f wo = direction(co, 2.5f);
            Color f = bsdf.eval(ctx, si, wo);
            float pdf = bsdf.pdf(ctx, si, wo);
            if (!good(f) || !std::isfinite(pdf) || pdf < 0)
                return fmt::format("eval/pdf at cos_i {} cos_o {}: ({}, {}, {}) pdf {}", ci, co,
                                   f.r, f.g, f.b, pdf);
            for (int i = 0; i < 16; ++i) {
                auto [bs, w] = bsdf.sample(ctx, si, u(), {u(), u()});
                if (!good(w) || !std::isfinite(bs.pdf) || bs.pdf < 0 ||
                    (!w.is_black() && !all_finite(bs.wo)))
                    return fmt::format("sample at cos_i {}: weight ({}, {}, {}) pdf {}", ci, w.r,
                                       w.g, w.b, bs.pdf);
            }
        }
    return "";
}

} // namespace radiant::test
