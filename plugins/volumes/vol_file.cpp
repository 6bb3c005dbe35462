#include "vol_file.h"

#include "radiant/error.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace radiant {

namespace {

static_assert(std::endian::native == std::endian::little, "the .vol format is little-endian");

constexpr size_t HeaderBytes = 48;
/// Far beyond any grid radiant can hold in memory; keeps the size arithmetic exact.
constexpr uint64_t MaxVoxels = uint64_t(1) << 32;

int32_t read_i32(const char *p) {
    int32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

float read_f32(const char *p) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
}

} // namespace

VolFile read_vol_file(const std::string &path, bool allow_negative) {
    auto fail = [&](const std::string &msg) -> Error {
        return Error(fmt::format("volume file '{}': {}", path, msg));
    };
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw fail("cannot be read");
    const uint64_t size = uint64_t(in.tellg());
    in.seekg(0);
    char h[HeaderBytes];
    if (size < 4 || !in.read(h, 4) || std::memcmp(h, "VOL", 3) != 0)
        throw fail("not a Mitsuba volume file (it does not start with \"VOL\")");
    if (h[3] != 3)
        throw fail(fmt::format("format version {} is not supported (only 3)", int(h[3])));
    if (size < HeaderBytes || !in.read(h + 4, HeaderBytes - 4))
        throw fail(
            fmt::format("truncated header ({} bytes, the header has {})", size, HeaderBytes));
    if (int32_t enc = read_i32(h + 4); enc != 1)
        throw fail(fmt::format("encoding {} is not supported (only 1, float32)", enc));
    VolFile vol;
    uint64_t voxels = 1;
    for (int a = 0; a < 3; ++a) {
        int32_t n = read_i32(h + 8 + 4 * a);
        if (n < 1) throw fail(fmt::format("resolution {} along {} is not positive", n, "xyz"[a]));
        vol.res[a] = n;
        voxels *= uint64_t(n);
        if (voxels > MaxVoxels) throw fail("resolution is too large");
    }
    vol.channels = read_i32(h + 20);
    if (vol.channels != 1 && vol.channels != 3)
        throw fail(fmt::format("{} channels are not supported (only 1 or 3)", vol.channels));
    for (int a = 0; a < 3; ++a) {
        vol.bbox.lo[a] = read_f32(h + 24 + 4 * a);
        vol.bbox.hi[a] = read_f32(h + 36 + 4 * a);
    }
    const uint64_t values = voxels * uint64_t(vol.channels), expected = HeaderBytes + values * 4;
    if (size != expected)
        throw fail(fmt::format("{} bytes, but a {}x{}x{} grid of {} channel(s) takes {}{}", size,
                               vol.res[0], vol.res[1], vol.res[2], vol.channels, expected,
                               size < expected ? " (truncated)" : " (data after the voxels)"));
    vol.data.resize(values);
    if (!in.read(reinterpret_cast<char *>(vol.data.data()), std::streamsize(values * 4)))
        throw fail("read error");
    for (uint64_t i = 0; i < values; ++i) {
        float v = vol.data[i];
        if (std::isfinite(v) && (v >= 0 || allow_negative)) continue;
        uint64_t voxel = i / vol.channels, x = voxel % vol.res[0],
                 y = voxel / vol.res[0] % vol.res[1], z = voxel / vol.res[0] / vol.res[1];
        throw fail(fmt::format("voxel ({}, {}, {}) holds {}; values must be finite{}", x, y, z, v,
                               allow_negative ? "" : " and not negative"));
    }
    return vol;
}

} // namespace radiant
