// PNG reading through libpng (core/src/png_file.cpp): every colour type and bit depth comes back
// as float channels of value / (2^bits - 1), interlaced files as their plain twins, and a
// header that asks for too much memory is refused before anything is allocated.
#include "common.h"
#include "radiant/error.h"
#include "radiant/image_io.h"

#include <gtest/gtest.h>

#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <iterator>

using namespace radiant;

namespace {

struct PngSpec {
    int width, height, color_type, bits;
    bool interlaced = false;
    std::vector<png_color> palette{};
    std::vector<png_byte> alpha{}; // tRNS entries of a palette
};

/// Writes `rows` (packed as the PNG stores them, 16-bit samples big-endian) with libpng.
std::string write_png(const std::string &name, const PngSpec &s,
                      std::vector<std::vector<png_byte>> rows) {
    std::string path = test::write_temp(name, "");
    FILE *f = std::fopen(path.c_str(), "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, s.width, s.height, s.bits, s.color_type,
                 s.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!s.palette.empty()) png_set_PLTE(png, info, s.palette.data(), int(s.palette.size()));
    if (!s.alpha.empty()) png_set_tRNS(png, info, s.alpha.data(), int(s.alpha.size()), nullptr);
    png_write_info(png, info);
    std::vector<png_bytep> pointers;
    for (auto &r : rows) pointers.push_back(r.data());
    png_write_image(png, pointers.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return path;
}

void expect_values(const Image &img, std::vector<std::string> channels, std::vector<float> values) {
    EXPECT_EQ(img.channels, channels);
    ASSERT_EQ(img.data.size(), values.size());
    for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(img.data[i], values[i]) << i;
}

} // namespace

TEST(Png, EveryColourTypeAndDepth) {
    auto rgb =
        read_image(write_png("rgb8.png", {2, 1, PNG_COLOR_TYPE_RGB, 8}, {{0, 51, 255, 128, 7, 1}}));
    expect_values(
        rgb, {"R", "G", "B"},
        {0.f, 51.f * (1.f / 255), 1.f, 128.f * (1.f / 255), 7.f * (1.f / 255), 1.f / 255});
    EXPECT_EQ(rgb.metadata.at("radiant:source_format"), "uint8");

    auto ga16 = read_image(write_png("ga16.png", {1, 2, PNG_COLOR_TYPE_GRAY_ALPHA, 16},
                                     {{0x12, 0x34, 0xff, 0xff}, {0xff, 0xff, 0x00, 0x01}}));
    expect_values(ga16, {"Y", "A"},
                  {float(0x1234) * (1.f / 65535), 1.f, 1.f, float(1) * (1.f / 65535)});
    EXPECT_EQ(ga16.metadata.at("radiant:source_format"), "uint16");

    // A palette with transparency: RGBA, alpha from tRNS (unassociated: the colour stays).
    auto pal = read_image(write_png(
        "palette.png", {2, 1, PNG_COLOR_TYPE_PALETTE, 8, false, {{255, 0, 0}, {0, 0, 255}}, {51}},
        {{0, 1}}));
    expect_values(pal, {"R", "G", "B", "A"},
                  {1.f, 0.f, 0.f, 51.f * (1.f / 255), 0.f, 0.f, 1.f, 1.f});

    // 2-bit grey expands to 8 bits: 0, 85, 170, 255.
    auto g2 = read_image(write_png("gray2.png", {4, 1, PNG_COLOR_TYPE_GRAY, 2}, {{0x1b}}));
    expect_values(g2, {"Y"}, {0.f, 85.f * (1.f / 255), 170.f * (1.f / 255), 1.f});
}

TEST(Png, InterlacedReadsAsPlain) {
    std::vector<std::vector<png_byte>> rows(9, std::vector<png_byte>(3 * 11));
    for (size_t y = 0; y < rows.size(); ++y)
        for (size_t x = 0; x < rows[y].size(); ++x) rows[y][x] = png_byte(7 * x + 31 * y);
    Image plain = read_image(write_png("plain.png", {11, 9, PNG_COLOR_TYPE_RGB, 8}, rows));
    Image adam7 = read_image(write_png("adam7.png", {11, 9, PNG_COLOR_TYPE_RGB, 8, true}, rows));
    EXPECT_EQ(plain.data, adam7.data);
    EXPECT_EQ(plain.data[3 * 11 * 2 + 4], float(7 * 4 + 31 * 2) * (1.f / 255));
}

TEST(Png, HugeHeaderIsRefusedWithoutAllocating) {
    std::string path = write_png("small.png", {1, 1, PNG_COLOR_TYPE_RGB, 8}, {{1, 2, 3}});
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), {});
    // IHDR's data starts at byte 16: width and height (big-endian), then its CRC at byte 29.
    for (int k : {16, 20}) b[k] = 0x00, b[k + 1] = 0x01, b[k + 2] = 0x86, b[k + 3] = 0xa0;
    uLong crc = crc32(crc32(0, nullptr, 0), b.data() + 12, 17);
    for (int k = 0; k < 4; ++k) b[29 + k] = (unsigned char)(crc >> (24 - 8 * k));
    std::string huge = test::write_temp("huge.png", std::string(b.begin(), b.end()));
    try {
        read_image(huge);
        FAIL();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
    }
}
