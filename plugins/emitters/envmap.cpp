// Environment map (Mitsuba 3 `envmap`): a latitude-longitude image around the scene, +Y up in
// its local frame. Lookups follow Mitsuba's grid: texel (x, y) sits at u = (x + 0.5) / width
// (wrapping around) and v = y / (height - 1), so the first and last rows are the poles; values
// in between are bilinear. Sampling picks a cell of that grid, then a point in it, with a
// density that is the bilinear interpolation of luminance times sin(theta), as Mitsuba's warp.
#include "radiant/discrete.h"
#include "radiant/emitter.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "radiant/warp.h"

#include "radiant/image_io.h"

namespace radiant {

class EnvironmentMap final : public Emitter {
public:
    explicit EnvironmentMap(const Properties &props) {
        std::string file = props.get_string("filename");
        float scale = props.get_float("scale", 1.f);
        m_to_world = props.get_transform("to_world", Transform());
        m_to_local = m_to_world.inverse();
        props.unsupported({"mis_compensation", "bitmap"});
        load(props, file, scale);

        // Sampling follows Mitsuba's warp: each grid point weighs luminance x sin(theta) of its
        // row, and the density over a cell is the bilinear interpolation of its corners' weights
        // (so it follows the bilinear lookup). Cells are picked by the mean of their corners.
        m_weight.resize(m_texels.size());
        for (int j = 0; j < m_h; ++j) {
            // (sin of the float nearest pi is -8.7e-8: the last row's weight must be 0.)
            float sin_theta = std::max(std::sin(Pi * float(j) / float(m_h - 1)), 0.f);
            for (int i = 0; i < m_w; ++i)
                m_weight[size_t(j) * m_w + i] = texel(i, j).luminance() * sin_theta;
        }
        std::vector<float> marginal(static_cast<size_t>(m_h - 1));
        for (int j = 0; j + 1 < m_h; ++j) {
            std::vector<float> row(static_cast<size_t>(m_w));
            for (int i = 0; i < m_w; ++i) row[i] = corners(i, j).mean;
            m_rows.emplace_back(row);
            marginal[j] = m_rows.back().sum();
        }
        m_marginal = DiscreteDistribution(marginal);
        for (int j = 0; j < m_h; ++j)
            for (int i = 0; i < m_w; ++i)
                m_mean_sum += texel(i, j).mean() * std::sin(Pi * j / float(m_h - 1));
        m_flags = EmitterInfinite;
    }

    void set_scene(const Scene &scene) override { m_sphere = scene.bounding_sphere(); }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f u) const override {
        DirectionSample ds;
        if (m_marginal.empty()) return {ds, {}};
        float ux = u.x, uy = u.y;
        uint32_t j = m_marginal.sample(uy);
        uint32_t i = m_rows[j].sample(ux);
        Point2f local = sample_bilinear(corners(i, j), {ux, uy});
        float gx = float(i) + local.x, gy = float(j) + local.y;
        Point2f uv((gx + 0.5f) / float(m_w), gy / float(m_h - 1));
        if (uv.x >= 1) uv.x -= 1;
        ds.d = normalize(m_to_world.apply_vector(uv_to_dir(uv)));
        ds.n = -ds.d;
        ds.dist = Inf;
        ds.p = ref.p + ds.d * (2 * m_sphere.radius + norm(ref.p - m_sphere.center));
        ds.pdf = pdf_uv_dir(uv);
        if (!(ds.pdf > 0)) return {ds, {}};
        return {ds, lookup(uv) / ds.pdf};
    }

    float pdf_direction(const SurfaceInteraction &, const DirectionSample &ds) const override {
        return pdf_environment(ds.d);
    }

    Color eval_environment(const Ray &ray) const override {
        return lookup(dir_to_uv(normalize(m_to_local.apply_vector(ray.d))));
    }

    float pdf_environment(const Vector3f &d) const override {
        return pdf_uv_dir(dir_to_uv(normalize(m_to_local.apply_vector(d))));
    }

    EmitterRaySample sample_ray(Point2f u1, Point2f u2) const override {
        SurfaceInteraction at;
        at.p = m_sphere.center;
        auto [ds, w] = sample_direction(at, u1);
        if (w.is_black()) return {{}, {}};
        Frame frame(ds.d);
        Point2f disk = warp::square_to_uniform_disk_concentric(u2);
        Point3f o = m_sphere.center + ds.d * m_sphere.radius +
                    (frame.s * disk.x + frame.t * disk.y) * m_sphere.radius;
        return {Ray(o, -ds.d), w * (Pi * m_sphere.radius * m_sphere.radius)};
    }

    float power() const override {
        // Radiance integrated over the sphere of directions, through the bounding disk. The
        // channel mean, as every other emitter's power() and sample_ray's weights use.
        float integral = float(m_mean_sum) * (2 * Pi * Pi) / float(m_w * (m_h - 1));
        return Pi * m_sphere.radius * m_sphere.radius * integral;
    }

private:
    void load(const Properties &props, const std::string &file, float scale) {
        ColorImage img;
        try {
            img = read_color_image(file);
        } catch (const Error &e) {
            throw props.error("filename", e.message());
        }
        m_w = img.width, m_h = img.height;
        if (m_w < 2 || m_h < 3)
            throw props.error("filename", "an environment map needs at least 2x3 pixels");
        m_texels = std::move(img.texels);
        for (Color &c : m_texels) {
            for (int ch = 0; ch < 3; ++ch)
                if (!std::isfinite(c[ch]) || c[ch] < 0)
                    throw props.error("filename",
                                      "environment map has negative or non-finite pixels");
            c = c * scale;
        }
    }

    static Vector3f uv_to_dir(Point2f uv) {
        float theta = uv.y * Pi, phi = uv.x * 2 * Pi;
        float st = std::sin(theta);
        return {std::sin(phi) * st, std::cos(theta), -std::cos(phi) * st};
    }
    static Point2f dir_to_uv(Vector3f d) {
        float u = std::atan2(d.x, -d.z) * (0.5f * InvPi);
        if (u < 0) u += 1;
        return {u, std::acos(std::clamp(d.y, -1.f, 1.f)) * InvPi};
    }
    /// Grid coordinates of `uv`: gx in [0, width) wrapping, gy in [0, height - 1].
    Point2f grid(Point2f uv) const {
        float gx = uv.x * float(m_w) - 0.5f;
        gx -= float(m_w) * std::floor(gx / float(m_w));
        return {std::min(gx, std::nextafter(float(m_w), 0.f)),
                std::clamp(uv.y * float(m_h - 1), 0.f, float(m_h - 1))};
    }
    /// The weights at the corners of cell (i, j) (i wrapping around) and their mean.
    struct Corners {
        float v00, v10, v01, v11, mean;
    };
    Corners corners(int i, int j) const {
        auto w = [&](int x, int y) { return m_weight[size_t(y) * m_w + wrap(x)]; };
        Corners c{w(i, j), w(i + 1, j), w(i, j + 1), w(i + 1, j + 1), 0};
        c.mean = 0.25f * (c.v00 + c.v10 + c.v01 + c.v11);
        return c;
    }
    /// A point of [0, 1]^2 with density proportional to the bilinear interpolation of the
    /// corners: y from its marginal, then x given y, each a linear density inverted exactly.
    static Point2f sample_bilinear(const Corners &c, Point2f u) {
        float y = sample_linear(c.v00 + c.v10, c.v01 + c.v11, u.y);
        float x = sample_linear(c.v00 + (c.v01 - c.v00) * y, c.v10 + (c.v11 - c.v10) * y, u.x);
        return {x, y};
    }
    /// t in [0, 1] with density proportional to (1 - t) a + t b, for a, b >= 0.
    /// The inverse of the CDF, (a - sqrt((1 - u) a^2 + u b^2)) / (a - b), written as
    /// u (a + b) / (a + sqrt(...)) so that it does not cancel where a is close to b, with a and
    /// b scaled to at most 1 so that their squares neither overflow nor underflow.
    static float sample_linear(float a, float b, float u) {
        float m = std::max(a, b);
        if (!(m > 0)) return u;
        a /= m, b /= m;
        float t = u * (a + b) / (a + std::sqrt((1 - u) * a * a + u * b * b));
        return std::clamp(t, 0.f, 0.99999994f);
    }
    /// Solid-angle density of sampling `uv`: the cell's probability times the bilinear
    /// density within it, over the lat-long map's Jacobian 2 pi^2 sin(theta).
    float pdf_uv_dir(Point2f uv) const {
        if (m_marginal.empty()) return 0;
        Point2f g = grid(uv);
        uint32_t i = std::min(uint32_t(g.x), uint32_t(m_w - 1));
        uint32_t j = std::min(uint32_t(g.y), uint32_t(m_h - 2));
        float sin_theta = std::sin(uv.y * Pi);
        if (!(sin_theta > 0)) return 0;
        Corners c = corners(int(i), int(j));
        if (!(c.mean > 0)) return 0;
        float x = g.x - float(i), y = g.y - float(j);
        float bilinear =
            (c.v00 * (1 - x) + c.v10 * x) * (1 - y) + (c.v01 * (1 - x) + c.v11 * x) * y;
        float pdf_uv =
            m_marginal.pmf(j) * m_rows[j].pmf(i) * (bilinear / c.mean) * float(m_w * (m_h - 1));
        return pdf_uv / (2 * Pi * Pi * sin_theta);
    }
    /// Column i wrapped into [0, width). Lookups ask for i in [0, width] only, which takes a
    /// comparison instead of the integer divisions of `%` (12 of them per light sample).
    size_t wrap(int i) const {
        if (i >= 0 && i < m_w) return size_t(i);
        if (i >= m_w && i - m_w < m_w) return size_t(i - m_w);
        return size_t(((i % m_w) + m_w) % m_w);
    }
    /// Texel (i, j), with i wrapping around.
    const Color &texel(int i, int j) const { return m_texels[size_t(j) * m_w + wrap(i)]; }
    Color lookup(Point2f uv) const {
        Point2f g = grid(uv);
        int i = int(g.x), j = std::min(int(g.y), m_h - 2);
        float tx = g.x - float(i), ty = g.y - float(j);
        return (texel(i, j) * (1 - tx) + texel(i + 1, j) * tx) * (1 - ty) +
               (texel(i, j + 1) * (1 - tx) + texel(i + 1, j + 1) * tx) * ty;
    }

    std::vector<Color> m_texels;
    /// Sampling weight of each grid point: luminance x sin(theta).
    std::vector<float> m_weight;
    std::vector<DiscreteDistribution> m_rows;
    DiscreteDistribution m_marginal;
    /// Sum of the texels' channel means weighted by sin(theta), for power().
    double m_mean_sum = 0;
    Transform m_to_world, m_to_local;
    BoundingSphere m_sphere;
    int m_w = 0, m_h = 0;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::EnvironmentMap, "Importance-sampled lat-long environment map")
