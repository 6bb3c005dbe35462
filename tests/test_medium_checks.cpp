// `radiant test-plugin` on media and phase functions: radiant's own pass, a medium whose
// majorant is 30% below its extinction fails both medium checks, and a blend of phase functions
// that picks its lobes with swapped probabilities fails the chi-square test.
#include "radiant/parser.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "stat/medium_checks.h"

#include <gtest/gtest.h>

using namespace radiant;

namespace {

/// sigma_t 1 and albedo 0.5 in the unit cube, with a majorant of 0.7 instead of at least 1.
class LowMajorant final : public Medium {
public:
    LowMajorant() : Medium(Properties("low_majorant", {})) {}
    Color get_majorant(const MediumInteraction &) const override { return Color(0.7f); }
    ScatteringCoefficients get_scattering_coefficients(const MediumInteraction &mi) const override {
        return {Color(0.5f), get_majorant(mi) - Color(1.f), Color(1.f)};
    }
    RayInterval intersect_aabb(const Ray &ray) const override {
        float t0 = ray.tmin, t1 = ray.tmax;
        for (int a = 0; a < 3; ++a) {
            float inv = 1 / ray.d[a], n = -ray.o[a] * inv, f = (1 - ray.o[a]) * inv;
            if (n > f) std::swap(n, f);
            t0 = std::max(t0, n), t1 = std::min(t1, f);
        }
        return {t0 <= t1, t0, t1};
    }
};

/// 0.3 isotropic + 0.7 hg(0.8) by its value and density, but sampled picking the isotropic lobe
/// with probability 0.7: the error of a blend whose weight is read the wrong way round.
class SwappedBlend final : public PhaseFunction {
public:
    SwappedBlend()
        : m_scene(load_scene_string(R"(<scene version="3.0.0">
            <shape type="sphere"><bsdf type="null"/><medium type="homogeneous" name="interior">
                <phase type="isotropic"/></medium></shape>
            <shape type="sphere"><bsdf type="null"/><medium type="homogeneous" name="interior">
                <phase type="hg"><float name="g" value="0.8"/></phase></medium></shape>
            </scene>)")),
          m_iso(&m_scene.shapes().at(0)->interior_medium()->phase_function()),
          m_hg(&m_scene.shapes().at(1)->interior_medium()->phase_function()) {}
    PhaseFunctionSample sample(const PhaseFunctionContext &ctx, const MediumInteraction &mi,
                               float u1, Point2f u2) const override {
        PhaseFunctionSample s = (u1 < 0.7f ? m_iso : m_hg)->sample(ctx, mi, 0.5f, u2);
        PhaseFunctionEval e = eval_pdf(ctx, mi, s.wo);
        return {s.wo, e.value / e.pdf, e.pdf};
    }
    PhaseFunctionEval eval_pdf(const PhaseFunctionContext &ctx, const MediumInteraction &mi,
                               Vector3f wo) const override {
        PhaseFunctionEval a = m_iso->eval_pdf(ctx, mi, wo), b = m_hg->eval_pdf(ctx, mi, wo);
        return {0.3f * a.value + 0.7f * b.value, 0.3f * a.pdf + 0.7f * b.pdf};
    }

private:
    Scene m_scene;
    const PhaseFunction *m_iso, *m_hg;
};

void expect_all_pass(const std::string &name, const std::string &params = "") {
    test::PluginCheckOptions o;
    o.params = params;
    o.sample_count = 20000;
    auto results = test::check_plugin(name, o);
    ASSERT_FALSE(results.empty());
    for (const auto &r : results) EXPECT_EQ(r.status, "pass") << name << ": " << r.name << r.value;
}

} // namespace

TEST(MediumChecks, RadiantsMediaAndPhaseFunctionsPass) {
    expect_all_pass("homogeneous", R"(<rgb name="sigma_t" value="0.5, 1, 2"/>)");
    expect_all_pass("heterogeneous", R"(<float name="scale" value="3"/>)");
    expect_all_pass("isotropic");
    expect_all_pass("hg", R"(<float name="g" value="0.7"/>)");
    expect_all_pass("rayleigh");
    // Strongly forward, with a zero entry and a back lobe.
    expect_all_pass("tabphase", R"(<string name="values" value="0.5, 0.2, 0, 1, 3, 12"/>)");
    expect_all_pass("tabphase", R"(<string name="values" value="1 1"/>)");
    expect_all_pass("blendphase", R"(<float name="weight" value="0.7"/>
        <phase type="isotropic" name="a"/><phase type="hg" name="b"><float name="g" value="0.8"/></phase>)");
}

TEST(MediumChecks, ABlendSampledWithSwappedWeightsFails) {
    test::PluginCheckOptions o;
    o.sample_count = 20000;
    SwappedBlend phase;
    auto results = test::check_phase(phase, o);
    int failed = 0;
    for (const auto &r : results) failed += r.status == "FAIL";
    EXPECT_EQ(failed, 3) << "every chi-square test (one per wi) must reject it";
}

TEST(MediumChecks, AMajorantBelowTheExtinctionFails) {
    test::PluginCheckOptions o;
    o.sample_count = 20000;
    LowMajorant m;
    auto results = test::check_medium(m, o);
    ASSERT_EQ(results.size(), 2u);
    for (const auto &r : results) EXPECT_EQ(r.status, "FAIL") << r.name << ": " << r.value;
}
