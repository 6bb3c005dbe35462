// Environment map (Mitsuba 3 `envmap`): a latitude-longitude image around the scene, +Y up in
// its local frame, importance-sampled by luminance times sin(theta).
#include "radiant/discrete.h"
#include "radiant/emitter.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "radiant/warp.h"

#include <OpenImageIO/imageio.h>

namespace radiant {

class EnvironmentMap final : public Emitter {
public:
    explicit EnvironmentMap(const Properties &props) {
        std::string file = props.get_string("filename");
        float scale = props.get_float("scale", 1.f);
        m_to_world = props.get_transform("to_world", Transform());
        m_to_local = m_to_world.inverse();
        std::string filter = props.get_string("filter_type", "bilinear");
        if (filter != "bilinear" && filter != "nearest")
            throw props.error("filter_type", "filter_type must be bilinear or nearest");
        m_bilinear = filter == "bilinear";
        props.unsupported({"mis_compensation"});

        auto in = OIIO::ImageInput::open(file);
        if (!in) throw props.error("filename", fmt::format("cannot read '{}': {}", file,
                                                           OIIO::geterror()));
        const OIIO::ImageSpec &spec = in->spec();
        m_w = spec.width, m_h = spec.height;
        int nc = spec.nchannels;
        std::vector<float> data(size_t(m_w) * m_h * nc);
        if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, data.data()))
            throw props.error("filename", fmt::format("cannot read '{}'", file));
        m_pixels.resize(size_t(m_w) * m_h);
        for (size_t i = 0; i < m_pixels.size(); ++i) {
            const float *p = &data[i * nc];
            Color c = nc >= 3 ? Color(p[0], p[1], p[2]) : Color(p[0]);
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(c[k]) || c[k] < 0)
                    throw props.error("filename", "environment map has negative or non-finite "
                                                  "pixels");
            m_pixels[i] = c * scale;
        }

        // Rows weighted by sin(theta) so that sampling is proportional to solid angle radiance.
        std::vector<float> marginal(static_cast<size_t>(m_h));
        m_rows.reserve(size_t(m_h));
        for (int y = 0; y < m_h; ++y) {
            float sin_theta = std::sin(Pi * (y + 0.5f) / m_h);
            std::vector<float> row(static_cast<size_t>(m_w));
            for (int x = 0; x < m_w; ++x) {
                row[x] = pixel(x, y).luminance() * sin_theta;
                m_mean_sum += pixel(x, y).mean() * sin_theta;
            }
            m_rows.emplace_back(row);
            marginal[y] = m_rows.back().sum();
        }
        m_marginal = DiscreteDistribution(marginal);
        m_flags = EmitterInfinite;
    }

    void set_scene(const Scene &scene) override {
        const BoundingBox &b = scene.bbox();
        if (b.valid()) m_center = b.center(), m_radius = std::max(norm(b.hi - b.lo) * 0.5f, 1e-3f);
    }

    std::pair<DirectionSample, Color> sample_direction(const SurfaceInteraction &ref,
                                                       Point2f u) const override {
        DirectionSample ds;
        if (m_marginal.empty()) return {ds, {}};
        float uy = u.y, ux = u.x;
        uint32_t y = m_marginal.sample(uy);
        uint32_t x = m_rows[y].sample(ux);
        Point2f uv((x + ux) / m_w, (y + uy) / m_h);
        ds.d = m_to_world.apply_vector(uv_to_dir(uv));
        ds.d = normalize(ds.d);
        ds.n = -ds.d;
        ds.dist = Inf;
        ds.p = ref.p + ds.d * (2 * m_radius + norm(ref.p - m_center));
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

    float pdf_environment(Vector3f d) const override {
        return pdf_uv_dir(dir_to_uv(normalize(m_to_local.apply_vector(d))));
    }

    std::pair<Ray, Color> sample_ray(Point2f u1, Point2f u2) const override {
        SurfaceInteraction at;
        at.p = m_center;
        auto [ds, w] = sample_direction(at, u1);
        if (w.is_black()) return {{}, {}};
        Frame frame(ds.d);
        Point2f disk = warp::square_to_uniform_disk_concentric(u2);
        Point3f o = m_center + ds.d * m_radius + (frame.s * disk.x + frame.t * disk.y) * m_radius;
        return {Ray(o, -ds.d), w * (Pi * m_radius * m_radius)};
    }

    float power() const override {
        // Radiance integrated over the sphere of directions, through the bounding disk. The
        // channel mean, as every other emitter's power() and sample_ray's weights use; the
        // sampling table's luminance would misweigh coloured maps against the other emitters.
        float integral = float(m_mean_sum) * (2 * Pi * Pi) / float(m_w * m_h);
        return Pi * m_radius * m_radius * integral;
    }

private:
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
    /// Solid-angle density of sampling `uv` (piecewise constant per pixel).
    float pdf_uv_dir(Point2f uv) const {
        if (m_marginal.empty()) return 0;
        int x = std::clamp(int(uv.x * m_w), 0, m_w - 1), y = std::clamp(int(uv.y * m_h), 0, m_h - 1);
        float sin_theta = std::sin(uv.y * Pi);
        if (!(sin_theta > 0)) return 0;
        float pdf_uv = m_marginal.pmf(uint32_t(y)) * m_rows[y].pmf(uint32_t(x)) * float(m_w * m_h);
        return pdf_uv / (2 * Pi * Pi * sin_theta);
    }
    const Color &pixel(int x, int y) const { return m_pixels[size_t(y) * m_w + x]; }
    /// Radiance at `uv`, wrapping around in longitude and clamping at the poles.
    Color lookup(Point2f uv) const {
        auto at = [&](int x, int y) {
            return pixel(((x % m_w) + m_w) % m_w, std::clamp(y, 0, m_h - 1));
        };
        float fx = uv.x * m_w, fy = uv.y * m_h;
        if (!m_bilinear) return at(int(std::floor(fx)), int(std::floor(fy)));
        fx -= 0.5f, fy -= 0.5f;
        int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        float tx = fx - x0, ty = fy - y0;
        return (at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx) * (1 - ty) +
               (at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx) * ty;
    }

    std::vector<Color> m_pixels;
    std::vector<DiscreteDistribution> m_rows;
    DiscreteDistribution m_marginal;
    /// Sum of the pixels' channel means weighted by sin(theta), for power().
    double m_mean_sum = 0;
    Transform m_to_world, m_to_local;
    Point3f m_center;
    float m_radius = 1;
    int m_w = 0, m_h = 0;
    bool m_bilinear = true;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::EnvironmentMap, "Importance-sampled lat-long environment map")
