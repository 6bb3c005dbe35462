// Film: accumulates filtered, weighted sample sums per pixel. Integrators render tiles into
// ImageBlocks and the film merges them in a fixed order, so images do not depend on threads.
#pragma once

#include "radiant/color.h"
#include "radiant/object.h"
#include "radiant/properties.h"
#include "radiant/rfilter.h"

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace radiant {

/// A float image with named channels, row-major, channels interleaved.
struct Image {
    int width = 0, height = 0;
    std::vector<std::string> channels;
    std::vector<float> data;
    std::map<std::string, std::string> metadata;
    float *pixel(int x, int y) { return &data[(size_t(y) * width + x) * channels.size()]; }
    const float *pixel(int x, int y) const {
        return &data[(size_t(y) * width + x) * channels.size()];
    }
};

/// A rectangle of pixels (with a border for the filter) that one thread writes to.
class ImageBlock {
public:
    /// Channels: RGB, weight, the second moment RGB when `moments` is set, then `aovs`
    /// arbitrary output values.
    ImageBlock(int ox, int oy, int w, int h, const ReconstructionFilter *filter, bool moments,
               int aovs = 0);
    /// Adds a sample at film position `pos` (pixels, continuous), weighted by the filter; `aovs`
    /// points at the block's `aovs` extra values (may be null when it has none).
    void put(Point2f pos, Color value, const float *aovs = nullptr);
    /// Adds `value` spread over the pixels the filter reaches, with weights that sum to 1 and
    /// without touching the weight channel: a light tracer's splat, whose pixel values are
    /// sums rather than weighted means.
    void splat(Point2f pos, Color value);
    /// The colour sums of film pixel (x, y), which must lie in the block or its border: what
    /// the splats there add up to.
    std::array<double, 3> color_sum(int x, int y) const;
    /// Sets film pixel (x, y) to `value` with weight 1 and, in a block with moments, second
    /// moment `m2`: for an integrator that computes its pixel values itself (a light tracer
    /// merging its splats).
    void set_pixel(int x, int y, const std::array<double, 3> &value,
                   const std::array<double, 3> &m2 = {});

    /// The block's sums, opaque to plugins: what a render's state saves and restores.
    const std::vector<double> &sums() const { return m_data; }
    /// Restores sums taken from `sums()` of a block of the same size and channels; false
    /// (and the block unchanged) when their size differs.
    bool set_sums(const std::vector<double> &sums);
    /// Values per pixel in `sums()`: RGB, weight, then the moments and AOVs it keeps.
    int channels() const { return m_channels; }

private:
    friend class Film;
    /// Where the channel sums of film pixel (x, y) start in `m_data`, in the layout the
    /// constructor describes.
    size_t offset(int x, int y) const {
        return (size_t(y - m_oy + m_border) * (m_w + 2 * m_border) + (x - m_ox + m_border)) *
               m_channels;
    }
    /// Filter weights of the pixels around `pos`; false when the sample reaches none.
    bool weights(Point2f pos, int &x0, int &x1, int &y0, int &y1, float *wx, float *wy) const;
    int m_ox, m_oy, m_w, m_h, m_border, m_channels, m_aovs;
    const ReconstructionFilter *m_filter;
    /// Double sums: a pixel's thousands of samples must not lose digits (a mirror's exact
    /// reflection of a light is compared to Mitsuba's to 1e-5).
    std::vector<double> m_data;
};

class Film : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Film;
    PluginKind kind() const override { return Kind; }

    explicit Film(const Properties &props);

    int width() const { return m_width; }
    int height() const { return m_height; }
    const ReconstructionFilter *filter() const { return m_filter.get(); }

    /// Allocates the accumulation buffer; `moments` adds second-moment channels, `aovs` names
    /// extra channels (arbitrary output values, such as the `aov` integrator's depth).
    void prepare(bool moments, const std::vector<std::string> &aovs = {});
    /// Clears the sums, keeping the channels that `prepare` chose.
    void clear();
    bool has_moments() const { return m_moments; }
    /// A block covering pixels [ox, ox+w) x [oy, oy+h) plus the filter border.
    std::unique_ptr<ImageBlock> create_block(int ox, int oy, int w, int h) const;
    /// Adds a block into the film. Callers merge blocks in a fixed order.
    void put_block(const ImageBlock &block);
    /// Normalized image: R,G,B (and m2.R,m2.G,m2.B with moments, then the AOV channels).
    Image develop() const;

protected:
    int m_width = 768, m_height = 576;
    std::shared_ptr<ReconstructionFilter> m_filter;

private:
    bool m_moments = false;
    std::vector<std::string> m_aovs;
    std::vector<double> m_data;
};

} // namespace radiant
