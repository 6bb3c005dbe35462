// Scale invariance: a Cornell-style box scaled by 1e-3 and 1e4 renders the same image, thanks
// to ray offsets from floating-point error bounds; a fixed epsilon offset breaks it.
#include "common.h"
#include "radiant/ray_offset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

using namespace radiant;

namespace {

/// A closed Cornell-like box (walls, two blocks, a ceiling light) with everything, the camera
/// and its clip planes included, scaled by `s`.
std::string box() {
    std::string body = R"(
<bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.73, 0.71, 0.68"/></bsdf>
<bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.63, 0.07, 0.05"/></bsdf>
<bsdf type="diffuse" id="green"><rgb name="reflectance" value="0.14, 0.45, 0.09"/></bsdf>
<shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="$s"/></transform><ref id="white"/></shape>
<shape type="rectangle"><transform name="to_world"><rotate x="1" angle="90"/><translate y="2"/><scale value="$s"/></transform><ref id="white"/></shape>
<shape type="rectangle"><transform name="to_world"><translate y="1" z="-1"/><scale value="$s"/></transform><ref id="white"/></shape>
<shape type="rectangle"><transform name="to_world"><rotate y="1" angle="90"/><translate x="-1" y="1"/><scale value="$s"/></transform><ref id="red"/></shape>
<shape type="rectangle"><transform name="to_world"><rotate y="1" angle="-90"/><translate x="1" y="1"/><scale value="$s"/></transform><ref id="green"/></shape>
<shape type="cube"><transform name="to_world"><scale value="0.3"/><rotate y="1" angle="-17"/><translate x="0.33" y="0.3" z="0.37"/><scale value="$s"/></transform><ref id="white"/></shape>
<shape type="cube"><transform name="to_world"><scale x="0.3" y="0.6" z="0.3"/><rotate y="1" angle="18"/><translate x="-0.34" y="0.6" z="-0.29"/><scale value="$s"/></transform><ref id="white"/></shape>
<shape type="rectangle"><transform name="to_world"><scale value="0.23"/><rotate x="1" angle="90"/><translate y="1.99"/><scale value="$s"/></transform>
    <emitter type="area"><rgb name="radiance" value="17, 12, 4"/></emitter></shape>
<sensor type="perspective">
    <float name="fov" value="39.3"/>
    <float name="near_clip" value="$near"/><float name="far_clip" value="$far"/>
    <transform name="to_world"><lookat origin="0, $s, $z" target="0, $s, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="64"/><rfilter type="box"/></film>
    <sampler type="independent"><integer name="sample_count" value="8"/></sampler>
</sensor>)";
    std::string xml =
        "<scene version=\"3.0.0\">\n<default name=\"s\" value=\"1\"/><default name=\"z\" "
        "value=\"3.9\"/>\n<default name=\"near\" value=\"0.01\"/><default name=\"far\" "
        "value=\"100\"/>\n"
        "<integrator type=\"path\"><integer name=\"max_depth\" value=\"5\"/></integrator>" +
        body + "\n</scene>";
    return xml;
}

Image render_scaled(double s) {
    ParserOptions opts;
    // A camera must not scale (as in Mitsuba): its position and clip planes scale instead.
    opts.defines["s"] = fmt::format("{:.9g}", s);
    opts.defines["z"] = fmt::format("{:.9g}", 3.9 * s);
    opts.defines["near"] = fmt::format("{:.9g}", 0.01 * s);
    opts.defines["far"] = fmt::format("{:.9g}", 100 * s);
    return test::render_string(box(), 0, opts);
}

/// Fraction of pixels whose every channel is within `rel` relative difference of `ref`.
double fraction_close(const Image &a, const Image &ref, double rel) {
    size_t close = 0, n = size_t(ref.width) * ref.height;
    for (size_t i = 0; i < n; ++i) {
        bool ok = true;
        for (size_t c = 0; c < 3; ++c) {
            double r = ref.data[3 * i + c], d = std::abs(double(a.data[3 * i + c]) - r);
            ok &= d <= rel * std::max(std::abs(r), 1e-6);
        }
        close += ok;
    }
    return double(close) / double(n);
}

} // namespace

TEST(Scale, ErrorBoundOffsetsAreScaleInvariantAndFixedEpsilonIsNot) {
    Image ref = render_scaled(1);
    for (double s : {1e-3, 1e4}) {
        double f = fraction_close(render_scaled(s), ref, 1e-3);
        EXPECT_GE(f, 0.999) << "scale " << s;
    }
    set_ray_offset(RayOffset::FixedEpsilon, 1e-4f);
    Image fixed_ref = render_scaled(1);
    double worst = 1;
    for (double s : {1e-3, 1e4})
        worst = std::min(worst, fraction_close(render_scaled(s), fixed_ref, 1e-3));
    set_ray_offset(RayOffset::ErrorBound);
    EXPECT_LT(worst, 0.999) << "a fixed epsilon should break scale invariance";
}

// offset_ray_origin moves each coordinate one float further from the surface, towards the side
// of the outgoing direction, after adding the error bound: what std::nextafter gives, for
// every sign of normal, direction and coordinate, zeros, denormals and the largest floats.
TEST(Scale, RayOffsetStepsOneFloatAwayOnTheDirectionsSide) {
    const float values[] = {0.f,
                            -0.f,
                            1e-40f,
                            -1e-40f,
                            1.5f,
                            -1.5f,
                            3e38f,
                            -3e38f,
                            1e-30f,
                            -7.f,
                            std::numeric_limits<float>::max()};
    const float normals[] = {0.f, 0.6f, -0.8f, 1.f};
    for (float x : values)
        for (float y : values)
            for (float nx : normals)
                for (float ny : normals)
                    for (float w : {1.f, -1.f}) {
                        Point3f p(x, y, 2.5f);
                        Normal3f n(nx, ny, 0.f);
                        Vector3f err(0.f, 0.f, 0.f), d(w, w, w);
                        Point3f o = offset_ray_origin(p, err, n, d);
                        Normal3f side = dot(d, n) < 0 ? -n : n;
                        for (int i = 0; i < 3; ++i) {
                            // The error bound is zero here, so the offset adds a zero of side[i]'s
                            // sign.
                            float expect = p[i] + side[i] * 0.f;
                            if (side[i] != 0)
                                expect = std::nextafter(expect, side[i] > 0 ? Inf : -Inf);
                            EXPECT_EQ(std::bit_cast<uint32_t>(o[i]),
                                      std::bit_cast<uint32_t>(expect))
                                << "axis " << i << " p " << p[i] << " n " << n[i] << " w " << w;
                        }
                    }
}
