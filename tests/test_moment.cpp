// The moment integrator: its second moments predict the spread of independent renders, and
// the program writes them as m2.R, m2.G, m2.B.
#include "common.h"
#include "radiant/image_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace radiant;

namespace {
const char *Body =
    R"(<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf></shape>
<shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-1.2"/></transform></shape>
<emitter type="point"><point name="position" value="2, 2, 3"/><rgb name="intensity" value="10"/></emitter>
<emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>)";
const char *Moment = R"(<integrator type="moment"><integrator type="path"/></integrator>)";
} // namespace

TEST(Moment, VariancePredictsSpreadAcrossSeeds) {
    constexpr int res = 16, spp = 8, seeds = 24;
    std::string xml = test::scene_xml(Body, res, spp, Moment);
    std::vector<double> sum(res * res * 3), sum2(res * res * 3);
    double predicted = 0;
    for (int s = 0; s < seeds; ++s) {
        ParserOptions opts;
        opts.seed = s;
        Image img = test::render_string(xml, 0, opts);
        for (int i = 0; i < res * res; ++i)
            for (int c = 0; c < 3; ++c) {
                double m = img.data[i * 6 + c], m2 = img.data[i * 6 + 3 + c];
                sum[i * 3 + c] += m, sum2[i * 3 + c] += m * m;
                EXPECT_GE(m2, m * m * (1 - 1e-5));
                predicted += (m2 - m * m) / spp;
            }
    }
    predicted /= seeds;
    double observed = 0;
    for (size_t i = 0; i < sum.size(); ++i) {
        double mean = sum[i] / seeds;
        observed += (sum2[i] / seeds - mean * mean) * seeds / (seeds - 1);
    }
    // The variance of a pixel mean over spp samples is the per-sample variance / spp. The
    // per-sample estimate from m2 is biased low by (spp - 1) / spp.
    predicted *= double(spp) / (spp - 1);
    EXPECT_NEAR(predicted / observed, 1.0, 0.15) << predicted << " vs " << observed;
    // The same bound rejects a variance 30% off, and one that forgets to subtract mean^2.
    EXPECT_GT(std::abs(1.3 * predicted / observed - 1.0), 0.15);
    double without_mean = 0;
    for (size_t i = 0; i < sum.size(); ++i) without_mean += sum2[i] / seeds / spp;
    without_mean *= double(spp) / (spp - 1);
    EXPECT_GT(std::abs((predicted + without_mean) / observed - 1.0), 0.15);
}

TEST(Moment, ProgramWritesMeanAndSecondMomentChannels) {
    std::string file = test::write_temp("m.xml", test::scene_xml(Body, 8, 4, Moment));
    std::string out = std::filesystem::path(file).parent_path() / "m.exr";
    auto r = test::run_radiant("render " + file + " -o " + out + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    Image img = read_image(out);
    EXPECT_EQ(img.channels, (std::vector<std::string>{"R", "G", "B", "m2.R", "m2.G", "m2.B"}));
}

TEST(Moment, NeedsOneSamplingIntegrator) {
    EXPECT_THROW(load_scene_string(test::scene_xml("", 4, 1, "<integrator type=\"moment\"/>")),
                 Error);
}
