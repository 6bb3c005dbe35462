// A volume used as a surface texture (Mitsuba 3 `volume`): the value of the nested `volume` (a
// gridvolume or constvolume, or a number or colour that becomes a constant one; default 0.75)
// at the surface point in world space, for surfaces without a useful uv parametrisation and for
// 3D textures. The volume's own to_world places it.
#include "radiant/plugin.h"
#include "radiant/texture.h"
#include "radiant/volume.h"

namespace radiant {

class VolumeTexture final : public Texture {
public:
    explicit VolumeTexture(const Properties &props) {
        m_volume = props.get_volume("volume", Color(0.75f));
        // The mean over the volume's box, from a regular lattice of its cell centres: power
        // estimates and albedo guesses need no more.
        constexpr int N = 8;
        const BoundingBox &box = m_volume->bbox();
        Color sum;
        for (int z = 0; z < N; ++z)
            for (int y = 0; y < N; ++y)
                for (int x = 0; x < N; ++x) {
                    Vector3f f((x + 0.5f) / N, (y + 0.5f) / N, (z + 0.5f) / N);
                    Point3f p = box.lo + (box.hi - box.lo) * f;
                    sum += m_volume->eval(p);
                }
        m_mean = sum / float(N * N * N);
    }

    Color eval(const SurfaceInteraction &si) const override { return m_volume->eval(at(si.p)); }
    float eval_1(const SurfaceInteraction &si) const override { return m_volume->eval_1(at(si.p)); }

    /// Central differences along dp/du and dp/dv, the directions a change of uv moves the
    /// point (uv itself does not reach the volume).
    Vector2f eval_1_grad(const SurfaceInteraction &si) const override {
        constexpr float h = 1e-3f;
        auto f = [&](Vector3f d) { return m_volume->eval_1(at(si.p + d)); };
        return {(f(si.dp_du * h) - f(si.dp_du * -h)) / (2 * h),
                (f(si.dp_dv * h) - f(si.dp_dv * -h)) / (2 * h)};
    }

    Color mean() const override { return m_mean; }
    std::optional<Color> maximum() const override { return m_volume->max_per_channel(); }

private:
#ifdef RADIANT_TEST_SHIFT
    // The reference tests' deliberate error: the lookup a tenth of a unit off along x.
    static Point3f at(Point3f p) {
        return p + Vector3f(0.1f, 0, 0);
    }
#else
    static Point3f at(Point3f p) {
        return p;
    }
#endif

    std::shared_ptr<Volume> m_volume;
    Color m_mean;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::VolumeTexture, "A volume's values as a surface texture")
