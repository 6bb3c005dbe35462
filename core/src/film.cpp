#include "radiant/film.h"
#include "radiant/plugin_registry.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

// floor and ceil through truncation, exact for the |v| < 2^31 of pixel coordinates: without
// SSE4.1's roundss, std::floor and std::ceil are a dozen instructions each, and a sample's
// pixel range takes four.
int floor_int(float v) {
    int t = int(v);
    return t - (v < float(t));
}
int ceil_int(float v) {
    int t = int(v);
    return t + (v > float(t));
}

} // namespace

ImageBlock::ImageBlock(int ox, int oy, int w, int h, const ReconstructionFilter *filter,
                       bool moments, int aovs)
    : m_ox(ox), m_oy(oy), m_w(w), m_h(h), m_aovs(aovs), m_filter(filter) {
    m_border = filter ? int(std::ceil(filter->radius() - 0.5f)) : 0;
    m_channels = (moments ? 7 : 4) + aovs;
    m_data.assign(size_t(w + 2 * m_border) * (h + 2 * m_border) * m_channels, 0.0);
}

bool ImageBlock::weights(Point2f pos, int &x0, int &x1, int &y0, int &y1, float *wx,
                         float *wy) const {
    // Pixel (i, j) has its centre at (i + 0.5, j + 0.5); the sample reaches every pixel whose
    // centre lies within the filter radius.
    float r = m_filter->radius();
    x0 = ceil_int(pos.x - 0.5f - r), x1 = floor_int(pos.x - 0.5f + r);
    y0 = ceil_int(pos.y - 0.5f - r), y1 = floor_int(pos.y - 0.5f + r);
    x0 = std::max(x0, m_ox - m_border), x1 = std::min(x1, m_ox + m_w + m_border - 1);
    y0 = std::max(y0, m_oy - m_border), y1 = std::min(y1, m_oy + m_h + m_border - 1);
    if (x1 - x0 >= 32 || y1 - y0 >= 32 || x1 < x0 || y1 < y0) return false;
    // The offsets of the pixels in range lie within the radius, also once rounded (rounding
    // is monotonic and the radius is a float), so a constant filter weighs each by 1.
    if (m_filter->is_constant()) {
        std::fill(wx, wx + (x1 - x0 + 1), 1.f);
        std::fill(wy, wy + (y1 - y0 + 1), 1.f);
        return true;
    }
    for (int x = x0; x <= x1; ++x) wx[x - x0] = m_filter->eval(x + 0.5f - pos.x);
    for (int y = y0; y <= y1; ++y) wy[y - y0] = m_filter->eval(y + 0.5f - pos.y);
    return true;
}

void ImageBlock::put(Point2f pos, Color value, const float *aovs) {
    int x0, x1, y0, y1;
    float wx[32], wy[32];
    if (!weights(pos, x0, x1, y0, y1, wx, wy)) return;
    int first_aov = m_channels - m_aovs;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            float w = wx[x - x0] * wy[y - y0];
            if (w == 0) continue;
            double *px = &m_data[offset(x, y)];
            px[0] += w * value.r, px[1] += w * value.g, px[2] += w * value.b, px[3] += w;
            if (first_aov == 7)
                px[4] += w * value.r * value.r, px[5] += w * value.g * value.g,
                    px[6] += w * value.b * value.b;
            for (int k = 0; k < m_aovs; ++k) px[first_aov + k] += w * aovs[k];
        }
    }
}

void ImageBlock::splat(Point2f pos, Color value) {
    int x0, x1, y0, y1;
    float wx[32], wy[32];
    if (!weights(pos, x0, x1, y0, y1, wx, wy)) return;
    double sx = 0, sy = 0;
    for (int x = x0; x <= x1; ++x) sx += wx[x - x0];
    for (int y = y0; y <= y1; ++y) sy += wy[y - y0];
    if (!(sx * sy > 0)) return;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            double w = double(wx[x - x0]) * wy[y - y0] / (sx * sy);
            if (w == 0) continue;
            double *px = &m_data[offset(x, y)];
            px[0] += w * value.r, px[1] += w * value.g, px[2] += w * value.b;
        }
    }
}

std::array<double, 3> ImageBlock::color_sum(int x, int y) const {
    const double *px = &m_data[offset(x, y)];
    return {px[0], px[1], px[2]};
}

void ImageBlock::set_pixel(int x, int y, const std::array<double, 3> &value,
                           const std::array<double, 3> &m2) {
    double *px = &m_data[offset(x, y)];
    for (int k = 0; k < 3; ++k) px[k] = value[k];
    px[3] = 1;
    if (m_channels - m_aovs == 7)
        for (int k = 0; k < 3; ++k) px[4 + k] = m2[k];
}

Film::Film(const Properties &props) {
    m_width = int(props.get_int("width", 768));
    m_height = int(props.get_int("height", 576));
    if (m_width <= 0 || m_height <= 0 || m_width > 65536 || m_height > 65536)
        throw props.error("width", fmt::format("film size {}x{} is invalid", m_width, m_height));
    for (auto &obj : props.take_objects(PluginKind::Filter)) {
        if (m_filter) throw props.error("", "a film takes at most one <rfilter>");
        m_filter = std::static_pointer_cast<ReconstructionFilter>(obj);
    }
    if (!m_filter)
        m_filter = std::static_pointer_cast<ReconstructionFilter>(PluginRegistry::instance().create(
            "gaussian", PluginKind::Filter, Properties("gaussian", props.location())));
    if (m_filter->radius() > 15)
        throw props.error("", "reconstruction filters wider than 15 pixels are not supported");
}

bool ImageBlock::set_sums(const std::vector<double> &sums) {
    if (sums.size() != m_data.size()) return false;
    m_data = sums;
    return true;
}

void Film::prepare(bool moments, const std::vector<std::string> &aovs) {
    m_moments = moments;
    m_aovs = aovs;
    m_data.assign(size_t(m_width) * m_height * ((moments ? 7 : 4) + aovs.size()), 0.0);
}

void Film::clear() {
    std::fill(m_data.begin(), m_data.end(), 0.0);
}

std::unique_ptr<ImageBlock> Film::create_block(int ox, int oy, int w, int h) const {
    return std::make_unique<ImageBlock>(ox, oy, w, h, m_filter.get(), m_moments,
                                        int(m_aovs.size()));
}

void Film::put_block(const ImageBlock &b) {
    int bw = b.m_w + 2 * b.m_border, bh = b.m_h + 2 * b.m_border, c = b.m_channels;
    for (int y = 0; y < bh; ++y) {
        int fy = b.m_oy - b.m_border + y;
        if (fy < 0 || fy >= m_height) continue;
        for (int x = 0; x < bw; ++x) {
            int fx = b.m_ox - b.m_border + x;
            if (fx < 0 || fx >= m_width) continue;
            const double *src = &b.m_data[(size_t(y) * bw + x) * c];
            double *dst = &m_data[(size_t(fy) * m_width + fx) * c];
            for (int k = 0; k < c; ++k) dst[k] += src[k];
        }
    }
}

Image Film::develop() const {
    Image img;
    img.width = m_width, img.height = m_height;
    img.channels = {"R", "G", "B"};
    if (m_moments) img.channels.insert(img.channels.end(), {"m2.R", "m2.G", "m2.B"});
    img.channels.insert(img.channels.end(), m_aovs.begin(), m_aovs.end());
    size_t base = m_moments ? 7 : 4, c = base + m_aovs.size(), oc = img.channels.size();
    img.data.resize(size_t(m_width) * m_height * oc);
    for (size_t i = 0; i < size_t(m_width) * m_height; ++i) {
        const double *src = &m_data[i * c];
        double inv = src[3] > 0 ? 1.0 / src[3] : 0.0;
        float *dst = &img.data[i * oc];
        for (int k = 0; k < 3; ++k) dst[k] = float(src[k] * inv);
        if (m_moments)
            for (int k = 0; k < 3; ++k) dst[3 + k] = float(src[4 + k] * inv);
        for (size_t k = 0; k < m_aovs.size(); ++k)
            dst[oc - m_aovs.size() + k] = float(src[base + k] * inv);
    }
    return img;
}

} // namespace radiant
