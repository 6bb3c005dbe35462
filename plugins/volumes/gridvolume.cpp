// Voxel grid volume (Mitsuba 3 `gridvolume`), read from Mitsuba's binary .vol files. The grid
// fills the unit cube of its local space (placed by `to_world`; with `use_grid_bbox`, the
// bounds stored in the file come first), whatever bounds the file holds. Voxel (i, j, k) sits
// at ((i + 0.5) / xres, (j + 0.5) / yres, (k + 0.5) / zres), as in Dr.Jit's textures, which
// Mitsuba evaluates: trilinear interpolation between the eight voxels around a point, or the
// voxel containing it; `wrap_mode` says what lies beyond the cube's faces.
#include "radiant/plugin.h"
#include "radiant/volume.h"
#include "radiant/wrap_mode.h"

#include "vol_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace radiant {

class GridVolume final : public Volume {
public:
    explicit GridVolume(const Properties &props) : Volume(props) {
        std::string filter = props.get_string("filter_type", "trilinear");
        // raw disables spectral upsampling, which RGB rendering never does; accel selects
        // CUDA texture units.
        props.get_bool("raw", false);
        props.get_bool("accel", true);
        if (filter != "trilinear" && filter != "nearest")
            throw props.error("filter_type", "filter_type must be trilinear or nearest");
        m_wrap = read_wrap_mode(props, "clamp");
        m_nearest = filter == "nearest";

        VolFile vol;
        try {
            vol = read_vol_file(props.get_string("filename"));
        } catch (const Error &e) {
            throw props.error("filename", e.message());
        }
        m_res = vol.res;
        m_channels = vol.channels;
        m_data = std::move(vol.data);
        for (size_t i = 0; i < m_data.size(); ++i) {
            float &m = m_max_per_channel[m_channels == 1 ? 0 : int(i % 3)];
            m = std::max(m, m_data[i]);
        }
        if (m_channels == 1) m_max_per_channel = Color(m_max_per_channel[0]);
        m_max = m_max_per_channel.max_value();

        if (props.get_bool("use_grid_bbox", false)) {
            // The file's bounds map onto the unit cube before to_world applies.
            const BoundingBox &b = vol.bbox;
            Vector3f extent = b.hi - b.lo;
            if (!(extent.x > 0 && extent.y > 0 && extent.z > 0))
                throw props.error("use_grid_bbox", "the volume file's bounds are empty");
            Transform grid_to_bbox = Transform::translate(b.lo) * Transform::scale(extent);
            set_to_world(props.get_transform("to_world", Transform()) * grid_to_bbox);
        }
        if (props.has("max_value")) {
            float max = props.get_float("max_value");
            // A majorant below the data would bias every tracking estimate.
            if (!(max >= m_max) || !std::isfinite(max))
                throw props.error(
                    "max_value",
                    fmt::format("max_value {} is below the grid's largest value {}", max, m_max));
            m_max = max;
        }
    }

    Color eval(Point3f p) const override {
        Point3f q = to_local(p);
        float x = q.x * m_res[0], y = q.y * m_res[1], z = q.z * m_res[2];
        if (m_nearest) return voxel(cell(x), cell(y), cell(z));
        x -= 0.5f, y -= 0.5f, z -= 0.5f;
        int x0 = cell(x), y0 = cell(y), z0 = cell(z);
        float fx = x - x0, fy = y - y0, fz = z - z0;
        auto plane = [&](int k) {
            return (voxel(x0, y0, k) * (1 - fx) + voxel(x0 + 1, y0, k) * fx) * (1 - fy) +
                   (voxel(x0, y0 + 1, k) * (1 - fx) + voxel(x0 + 1, y0 + 1, k) * fx) * fy;
        };
        return plane(z0) * (1 - fz) + plane(z0 + 1) * fz;
    }

    float eval_1(Point3f p) const override {
        Color c = eval(p);
        return m_channels == 1 ? c.r : c.luminance();
    }

    float max() const override { return m_max; }
    Color max_per_channel() const override { return m_max_per_channel; }
    std::array<int, 3> resolution() const override { return m_res; }

private:
    /// floor(v) as an index; points absurdly far outside the grid (or NaN) are first brought
    /// within a range where the conversion is defined.
    static int cell(float v) { return v > -1e8f ? int(std::floor(std::min(v, 1e8f))) : -100000000; }

    Color voxel(int x, int y, int z) const {
        size_t i =
            size_t((wrap_index(m_wrap, z, m_res[2]) * m_res[1] + wrap_index(m_wrap, y, m_res[1])) *
                       m_res[0] +
                   wrap_index(m_wrap, x, m_res[0]));
        const float *v = &m_data[i * m_channels];
        return m_channels == 1 ? Color(v[0]) : Color(v[0], v[1], v[2]);
    }

    std::vector<float> m_data;
    std::array<int, 3> m_res{};
    int m_channels = 1;
    Color m_max_per_channel;
    float m_max = 0;
    bool m_nearest = false;
    WrapMode m_wrap = WrapMode::Clamp;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::GridVolume, "Voxel grid volume from a Mitsuba .vol file")
