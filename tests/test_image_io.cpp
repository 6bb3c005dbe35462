// Image output: linear EXR round trip, display-referred PNG/JPEG through OpenColorIO views,
// and NaN samples kept out of the film.
#include "common.h"
#include "radiant/image_io.h"
#include "radiant/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace radiant;

namespace {

Image ramp() {
    Image img;
    img.width = 4, img.height = 1;
    img.channels = {"R", "G", "B"};
    img.data = {0.f, 0.f, 0.f, 0.18f, 0.18f, 0.18f, 1.f, 1.f, 1.f, 4.f, 4.f, 4.f};
    return img;
}

int srgb8(float linear) {
    float v = linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1 / 2.4f) - 0.055f;
    return int(std::lround(std::clamp(v, 0.f, 1.f) * 255));
}

} // namespace

TEST(ImageIO, ExrStaysLinearFloat) {
    std::string file = test::write_temp("x.exr", "");
    Image img = ramp();
    img.metadata["radiant:spp"] = "7";
    write_image(img, file);
    Image back = read_image(file);
    EXPECT_EQ(back.data, img.data);
    EXPECT_EQ(back.metadata["radiant:spp"], "7");
}

TEST(ImageIO, ExrChannelsReadInOpenImageIOsOrder) {
    // EXR stores channels sorted by name; they come back by layer, then R, G, B, A, then the
    // rest, as OpenImageIO orders them.
    std::string file = test::write_temp("layers.exr", "");
    Image img;
    img.width = 1, img.height = 1;
    img.channels = {"B", "nn.Y", "A", "G", "dd.T", "R", "nn.X"};
    img.data = {2, 5, 3, 1, 4, 0, 6};
    write_image(img, file);
    Image back = read_image(file);
    EXPECT_EQ(back.channels,
              (std::vector<std::string>{"R", "G", "B", "A", "dd.T", "nn.X", "nn.Y"}));
    EXPECT_EQ(back.data, (std::vector<float>{0, 1, 2, 3, 4, 6, 5}));
    EXPECT_EQ(back.metadata["radiant:source_format"], "float");
}

TEST(ImageIO, PngThroughTheSrgbView) {
    std::string file = test::write_temp("x.png", "");
    write_image(ramp(), file, "sRGB");
    Image back = read_image(file);
    ASSERT_EQ(back.data.size(), 12u);
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(std::lround(back.data[i * 3] * 255), srgb8(ramp().data[i * 3]), 1) << i;
}

// Texels for bitmap and envmap: an 8-bit file decodes from sRGB (unless raw), float stays.
TEST(ImageIO, ColorImagesDecodeIntegerFormatsFromSrgb) {
    std::string png = test::write_temp("t.png", ""), exr = test::write_temp("t.exr", "");
    write_image(ramp(), png, "sRGB");
    write_image(ramp(), exr);
    ColorImage lin = read_color_image(png), raw = read_color_image(png, true);
    ColorImage flt = read_color_image(exr, false);
    ASSERT_EQ(lin.width, 4);
    ASSERT_EQ(lin.texels.size(), 4u);
    // 0.18 encodes to 118/255, which decodes to 0.1812.
    EXPECT_NEAR(lin.texels[1].g, 0.18f, 2e-3f);
    EXPECT_NEAR(raw.texels[1].g, srgb8(0.18f) / 255.f, 1e-6f);
    EXPECT_EQ(flt.texels[3].b, 4.f);
    // An environment map from an 8-bit grey sky emits the decoded value (it took 118/255).
    Image sky;
    sky.width = 4, sky.height = 3, sky.channels = {"R", "G", "B"};
    sky.data.assign(36, 0.18f);
    std::string sky_png = test::write_temp("sky.png", "");
    write_image(sky, sky_png, "sRGB");
    Scene scene(load_scene_string(test::scene_xml(fmt::format(
        R"(<emitter type="envmap"><string name="filename" value="{}"/></emitter>)", sky_png))));
    EXPECT_NEAR(scene.eval_environment(Ray({0, 0, 0}, {0, 1, 0})).g, lin.texels[1].g, 1e-5f);
}

TEST(ImageIO, FilmicViewRollsOffHighlights) {
    std::string srgb = test::write_temp("s.jpg", ""), filmic = test::write_temp("f.png", "");
    write_image(ramp(), srgb, "sRGB");
    write_image(ramp(), filmic, "filmic");
    Image a = read_image(srgb), b = read_image(filmic);
    // sRGB clips 1 and 4 alike; filmic keeps them apart, below white, and black stays black.
    EXPECT_EQ(std::lround(a.data[6] * 255), 255);
    EXPECT_LT(b.data[6], b.data[9]);
    EXPECT_LT(b.data[9], 1.f);
    EXPECT_NEAR(b.data[0], 0.f, 1.f / 255);
    EXPECT_THROW(write_image(ramp(), srgb, "nosuchview"), Error);
}

TEST(ImageIO, NanSamplesAreCountedAndLeftOut) {
    // A texture with NaN texels makes NaN radiance; the film must stay finite.
    Image tex;
    tex.width = 2, tex.height = 1, tex.channels = {"R", "G", "B"};
    tex.data = {NAN, NAN, NAN, NAN, NAN, NAN};
    std::string texfile = test::write_temp("nan.exr", "");
    write_image(tex, texfile);
    std::string xml = test::scene_xml(R"(<shape type="sphere"><bsdf type="diffuse">
        <texture type="bitmap" name="reflectance"><string name="filename" value=")" +
                                          texfile + R"("/></texture>
        </bsdf></shape><emitter type="constant"/>)",
                                      8, 4);
    Scene scene(load_scene_string(xml));
    RenderStats stats = scene.integrator().render(scene, {});
    EXPECT_GT(stats.invalid_samples, 0u);
    for (float v : scene.sensor().film().develop().data) EXPECT_TRUE(std::isfinite(v));
}
