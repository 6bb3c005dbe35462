// Reader of Mitsuba's binary volume files (.vol, format version 3, shared by Mitsuba 0.6 and 3):
// "VOL", a version byte (3), int32 encoding (1 = float32), int32 x, y, z resolution, int32
// channel count, six float32 bounds (xmin, ymin, zmin, xmax, ymax, zmax), then the voxels as
// little-endian float32 with x fastest: data[((z * yres + y) * xres + x) * channels + c].
#pragma once

#include "radiant/math.h"

#include <array>
#include <string>
#include <vector>

namespace radiant {

struct VolFile {
    std::array<int, 3> res{};
    int channels = 0;
    /// The bounds stored in the file (Mitsuba uses them only with use_grid_bbox).
    BoundingBox bbox;
    std::vector<float> data;
};

/// Reads `path`; throws radiant::Error naming the file and what is wrong with it (not a volume
/// file, another version or encoding, a size that does not match the header, values that are
/// not finite, or negative unless `allow_negative`: a signed distance field has them).
VolFile read_vol_file(const std::string &path, bool allow_negative = false);

} // namespace radiant
