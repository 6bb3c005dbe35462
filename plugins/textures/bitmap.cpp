// Image texture (Mitsuba 3 `bitmap`), read through OpenImageIO. uv (0,0) is the top-left
// corner of the image, as in Mitsuba (mesh loaders flip OBJ's v to match).
#include "radiant/plugin.h"
#include "radiant/texture.h"
#include "radiant/wrap_mode.h"
#include "uv_transform.h"

#include "radiant/image_io.h"

#include <cmath>
#include <vector>

namespace radiant {

class Bitmap final : public Texture {
public:
    explicit Bitmap(const Properties &props) : m_to_uv(props) {
        std::string file = props.get_string("filename");
        std::string filter = props.get_string("filter_type", "bilinear");
        bool raw = props.get_bool("raw", false);
        props.ignore({"format"});
        if (filter != "bilinear" && filter != "nearest")
            throw props.error("filter_type", "filter_type must be bilinear or nearest");
        m_wrap = read_wrap_mode(props, "repeat");
        m_nearest = filter == "nearest";

        ColorImage img;
        try {
            img = read_color_image(file, raw);
        } catch (const Error &e) {
            throw props.error("filename", e.message());
        }
        m_w = img.width, m_h = img.height;
        m_texels = std::move(img.texels);
        for (const Color &c : m_texels) {
            m_mean += c;
            for (int k = 0; k < 3; ++k) m_max[k] = std::max(m_max[k], c[k]);
        }
        m_mean = m_mean / float(m_texels.size());
    }

    Color eval(const SurfaceInteraction &si) const override {
        Point2f uv = m_to_uv.apply(si.uv);
        float x = uv.x * m_w, y = uv.y * m_h;
        if (m_nearest) return texel(int(std::floor(x)), int(std::floor(y)));
        x -= 0.5f, y -= 0.5f;
        int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        float fx = x - x0, fy = y - y0;
        return (texel(x0, y0) * (1 - fx) + texel(x0 + 1, y0) * fx) * (1 - fy) +
               (texel(x0, y0 + 1) * (1 - fx) + texel(x0 + 1, y0 + 1) * fx) * fy;
    }

    Color mean() const override { return m_mean; }
    std::optional<Color> maximum() const override { return m_max; }
    TextureResolution resolution() const override { return {m_w, m_h}; }

    /// The exact derivative of the bilinear (or, for nearest, piecewise constant) lookup,
    /// with respect to the surface's uv.
    Vector2f eval_1_grad(const SurfaceInteraction &si) const override {
        if (m_nearest) return {0, 0};
        Point2f uv = m_to_uv.apply(si.uv);
        float x = uv.x * m_w - 0.5f, y = uv.y * m_h - 0.5f;
        int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        float fx = x - x0, fy = y - y0;
        float v00 = texel(x0, y0).luminance(), v10 = texel(x0 + 1, y0).luminance();
        float v01 = texel(x0, y0 + 1).luminance(), v11 = texel(x0 + 1, y0 + 1).luminance();
        float du = ((v10 - v00) * (1 - fy) + (v11 - v01) * fy) * m_w;
        float dv = ((v01 - v00) * (1 - fx) + (v11 - v10) * fx) * m_h;
        return m_to_uv.pull_back({du, dv});
    }

private:
    Color texel(int x, int y) const {
        return m_texels[size_t(wrap_index(m_wrap, y, m_h) * m_w + wrap_index(m_wrap, x, m_w))];
    }

    UvTransform m_to_uv;
    std::vector<Color> m_texels;
    Color m_mean, m_max{-Inf};
    int m_w = 0, m_h = 0;
    bool m_nearest = false;
    WrapMode m_wrap = WrapMode::Repeat;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Bitmap, "Image texture read through OpenImageIO")
