// Reconstruction filters: `mitchell`, `catmullrom` and `lanczos` give the weights of Mitsuba
// 3.9.1's (its llvm variants, which make the references, evaluate the filter itself; its
// scalar variants use a table looked up by floor, which differs by up to 5%), their radii,
// parameters and errors. Their images are checked against Mitsuba in the reference scene
// `filters`. The box's weights, which the film takes without calling the filter, equal the
// calls' bit for bit.
#include "common.h"
#include "radiant/compare.h"
#include "radiant/parser.h"
#include "radiant/sensor.h"

#include <gtest/gtest.h>

using namespace radiant;

namespace {

SceneObjects load(const std::string &rfilter) {
    return load_scene_string(fmt::format(R"(<scene version="3.0.0"><sensor type="perspective">
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
        {}</film></sensor></scene>)",
                                         rfilter));
}

std::string error(const std::string &rfilter) {
    try {
        load(rfilter);
    } catch (const Error &e) {
        return e.what();
    }
    return {};
}

const float Offsets[] = {0, 0.3f, 0.5f, 1, 1.3f, 1.9f, 2, 2.5f, 2.99f};

/// `filter`'s radius and weights at Offsets (and at their negatives) against Mitsuba's.
void expect_weights(const std::string &filter, float radius, const std::vector<double> &mitsuba) {
    auto objs = load(filter);
    const ReconstructionFilter &f = *objs.sensor->film().filter();
    EXPECT_EQ(f.radius(), radius) << filter;
    // Near x = 2 the cubic's terms (about 10) cancel to 1e-3: float rounding of each term,
    // 10 x 6e-8, in whichever order they are added, is the tolerance.
    for (size_t i = 0; i < mitsuba.size(); ++i) {
        EXPECT_NEAR(f.eval(Offsets[i]), mitsuba[i], 1e-6) << filter << " at " << Offsets[i];
        EXPECT_EQ(f.eval(-Offsets[i]), f.eval(Offsets[i])) << filter << " at " << Offsets[i];
    }
}

} // namespace

// The values are Mitsuba 3.9.1's `ReconstructionFilter.eval` (scalar_rgb) at Offsets.
TEST(Filters, MitchellMatchesMitsuba) {
    expect_weights(R"(<rfilter type="mitchell"/>)", 2,
                   {0.888888955116272, 0.7403889894485474, 0.5347222685813904, 0.05555562302470207,
                    -0.029944485053420067, -0.0029442464001476765, 0, 0, 0});
    expect_weights(R"(<rfilter type="mitchell"><float name="B" value="0.2"/>
                      <float name="C" value="0.4"/></rfilter>)",
                   2,
                   {0.9333333373069763, 0.7704333066940308, 0.5458332896232605, 0.0333331823348999,
                    -0.04736695438623428, -0.0035669850185513496, 0, 0, 0});
}

TEST(Filters, CatmullRomMatchesMitsuba) {
    expect_weights(
        R"(<rfilter type="catmullrom"/>)", 2,
        {1, 0.815500020980835, 0.5625, 0, -0.07350032031536102, -0.004500230308622122, 0, 0, 0});
}

TEST(Filters, LanczosMatchesMitsuba) {
    expect_weights(R"(<rfilter type="lanczos"/>)", 3,
                   {1, 0.8443431258201599, 0.6079270839691162, 0, -0.1423301249742508,
                    -0.023769866675138474, 0, 0.024317074567079544, 1.1183505193912424e-05});
    expect_weights(R"(<rfilter type="lanczos"><integer name="lobes" value="2"/></rfilter>)", 2,
                   {1, 0.8269745707511902, 0.5731591582298279, 0, -0.08643349260091782,
                    -0.002713549416512251, 0, 0, 0});
}

TEST(Filters, MitchellTranslatesSumToOneWhereBPlusTwoCIsOne) {
    // B + 2C = 1 (the default 1/3, 1/3 and Catmull-Rom's 0, 1/2) makes the filter a partition
    // of unity: a flat image stays flat wherever the samples fall, before any normalisation.
    for (const char *f : {R"(<rfilter type="mitchell"/>)", R"(<rfilter type="catmullrom"/>)"}) {
        auto objs = load(f);
        const ReconstructionFilter &r = *objs.sensor->film().filter();
        for (float x : {0.f, 0.17f, 0.5f, 0.93f}) {
            double sum = 0;
            for (int k = -3; k <= 3; ++k) sum += r.eval(x + float(k));
            EXPECT_NEAR(sum, 1, 1e-6) << f << " at " << x;
        }
    }
}

TEST(Filters, ParametersAreCheckedAtTheirLocation) {
    // Errors name the entry's line:column, the plugin and the parameter; B and C are
    // case-sensitive as in Mitsuba, and catmullrom takes neither.
    const std::pair<const char *, const char *> cases[] = {
        {R"(<rfilter type="lanczos"><integer name="lobes" value="0"/></rfilter>)",
         "lanczos: lobes must be in [1, 15]"},
        {R"(<rfilter type="lanczos"><float name="radius" value="2"/></rfilter>)",
         "lanczos: unknown parameter 'radius'"},
        {R"(<rfilter type="catmullrom"><float name="B" value="0"/></rfilter>)",
         "catmullrom: unknown parameter 'B'"},
        {R"(<rfilter type="mitchell"><float name="b" value="0"/></rfilter>)",
         "mitchell: unknown parameter 'b'"}};
    for (auto [xml, message] : cases) {
        std::string e = error(xml);
        EXPECT_NE(e.find(message), std::string::npos) << e;
        EXPECT_NE(e.find(":3:"), std::string::npos) << e;
    }
}

TEST(Filters, ReferenceScenesRejectTheWrongFilter) {
    // test_reference renders each filter scene with its own filter and passes; the nearest
    // other filter (Catmull-Rom for Mitchell, Lanczos of 2 lobes for Catmull-Rom, Catmull-Rom
    // for Lanczos) and the film's default, the Gaussian that a film ignoring the rfilter
    // would use, must fail.
    const std::pair<const char *, const char *> wrong[] = {
        {"filter-mitchell", "catmullrom"}, {"filter-catmullrom", "lanczos"},
        {"filter-lanczos", "catmullrom"},  {"filter-mitchell", "gaussian"},
        {"filter-catmullrom", "gaussian"}, {"filter-lanczos", "gaussian"}};
    for (auto [scene, filter] : wrong) {
        CompareResult r = test::compare_with_reference(scene, {{"filter", filter}});
        EXPECT_FALSE(r.passed()) << scene << " with " << filter << ": " << r.summary();
    }
}

namespace {

/// The box's weights by calls to eval, without the flag that lets the film skip them.
class CalledBox final : public ReconstructionFilter {
public:
    CalledBox() { m_radius = 0.5f; }
    float eval(float x) const override { return std::abs(x) <= 0.5f ? 1.f : 0.f; }
};

} // namespace

TEST(Filters, BoxFastPathMatchesTheFilterCalls) {
    // The film gives a box sample weight 1 in each pixel it reaches without calling eval
    // (is_constant). Against the same filter without the flag: the same sums bit for bit, at
    // pixel interiors, exact pixel boundaries (a sample there reaches both pixels), the ulps
    // around them and the block's edges.
    auto objs = load(R"(<rfilter type="box"/>)");
    const ReconstructionFilter &box = *objs.sensor->film().filter();
    ASSERT_TRUE(box.is_constant());
    CalledBox called;
    ASSERT_FALSE(called.is_constant());
    ImageBlock fast(0, 0, 8, 8, &box, true), slow(0, 0, 8, 8, &called, true);
    std::vector<float> coords;
    for (float c : {0.f, 0.25f, 1.f, 2.5f, 3.f, 7.f, 7.75f, 8.f})
        for (float d : {std::nextafter(c, -1.f), c, std::nextafter(c, 9.f)}) coords.push_back(d);
    float v = 1;
    for (float x : coords)
        for (float y : coords) {
            fast.put({x, y}, Color(v, 2 * v, 3 * v));
            slow.put({x, y}, Color(v, 2 * v, 3 * v));
            v += 0.125f;
        }
    ASSERT_EQ(fast.sums().size(), slow.sums().size());
    EXPECT_TRUE(fast.sums() == slow.sums());
    // The pixel range itself: a sample at x = 2 exactly reaches pixels 1 and 2.
    ImageBlock edge(0, 0, 8, 8, &box, false);
    edge.put({2.f, 4.5f}, Color(1.f));
    EXPECT_EQ(edge.color_sum(1, 4)[0], 1.0);
    EXPECT_EQ(edge.color_sum(2, 4)[0], 1.0);
    EXPECT_EQ(edge.color_sum(3, 4)[0], 0.0);
}
