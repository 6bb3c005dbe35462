// Spot light (Mitsuba 3 `spot`): a point light shining along +Z of to_world, full intensity
// inside beam_width and a linear falloff in angle out to cutoff_angle, optionally projecting a
// `texture` whose [0, 1]^2 spans the cutoff cone's square (Mitsuba's mapping).
#include "radiant/emitter.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"
#include "radiant/transform.h"
#include "radiant/warp.h"

namespace radiant {

class SpotLight final : public Emitter {
public:
    explicit SpotLight(const Properties &props) {
        m_intensity = props.get_color("intensity", Color(1.f));
        m_cutoff = radians(props.get_float("cutoff_angle", 20.f));
        m_beam = radians(props.get_float("beam_width", degrees(m_cutoff) * 0.75f));
        if (!(m_cutoff > 0 && m_cutoff <= Pi / 2))
            throw props.error("cutoff_angle", "cutoff_angle must be in (0, 90] degrees");
        if (!(m_beam > 0 && m_beam <= m_cutoff))
            throw props.error("beam_width", "beam_width must be in (0, cutoff_angle]");
        if (props.has("texture")) {
            m_texture = props.get_texture("texture");
            // As in Mitsuba: a uniform "texture" is a mistake (use intensity).
            if (std::dynamic_pointer_cast<ConstantTexture>(m_texture))
                throw props.error("texture", "texture must be spatially varying (e.g. a bitmap); "
                                             "give a uniform colour as intensity");
        }
        m_to_world = props.get_transform("to_world", Transform());
        m_local = m_to_world.inverse();
        m_position = m_to_world.apply_point({0, 0, 0});
        m_cos_cutoff = std::cos(m_cutoff), m_cos_beam = std::cos(m_beam);
        m_uv_factor = std::tan(m_cutoff);
        m_flags = EmitterDeltaPosition;
    }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f) const override {
        DirectionSample ds = point_direction_sample(ref, m_position);
        if (ds.dist == 0) return {ds, {}};
        return {ds, emitted(-ds.d) / (ds.dist * ds.dist)};
    }

    float pdf_direction(const SurfaceInteraction &, const DirectionSample &) const override {
        return 0;
    }

    EmitterRaySample sample_ray(Point2f, Point2f u2) const override {
        Vector3f local = warp::square_to_uniform_cone(u2, m_cos_cutoff);
        float pdf = warp::square_to_uniform_cone_pdf(local, m_cos_cutoff);
        Vector3f d = normalize(m_to_world.apply_vector(local));
        return {Ray(m_position, d), emitted(d) / pdf};
    }

    float power() const override {
        // Integral of the falloff over the sphere, numerically: it has no simple closed form.
        double sum = 0;
        constexpr int n = 256;
        for (int i = 0; i < n; ++i) {
            double theta = (i + 0.5) * m_cutoff / n;
            sum += falloff_theta(float(theta)) * std::sin(theta) * (m_cutoff / n);
        }
        // A texture scales it by (about) its mean: this only steers the emitter choice.
        float tex = m_texture ? m_texture->mean().mean() : 1.f;
        return float(2 * Pi * sum) * m_intensity.mean() * tex;
    }

private:
    /// Intensity leaving in world direction `d`: falloff, and the texture where there is one.
    Color emitted(Vector3f d_world) const {
        float f = falloff(d_world);
        if (f == 0) return {};
        Color c = m_intensity * f;
        if (m_texture) {
            Vector3f d = m_local.apply_vector(d_world);
            SurfaceInteraction si;
            si.p = m_position;
            si.uv = {0.5f + 0.5f * d.x / (d.z * m_uv_factor),
                     0.5f + 0.5f * d.y / (d.z * m_uv_factor)};
            c = c * m_texture->eval(si);
        }
        return c;
    }

    float falloff_theta(float theta) const {
        if (theta <= m_beam) return 1;
        if (theta >= m_cutoff) return 0;
        return (m_cutoff - theta) / (m_cutoff - m_beam);
    }
    /// Falloff for a world direction leaving the light.
    float falloff(Vector3f d_world) const {
        Vector3f d = normalize(m_local.apply_vector(d_world));
        if (d.z <= m_cos_cutoff) return 0;
        return d.z >= m_cos_beam ? 1.f : falloff_theta(std::acos(d.z));
    }

    Color m_intensity;
    std::shared_ptr<Texture> m_texture;
    Transform m_to_world, m_local;
    Point3f m_position;
    float m_cutoff, m_beam, m_cos_cutoff, m_cos_beam, m_uv_factor;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::SpotLight, "Spot light with a linear angular falloff")
