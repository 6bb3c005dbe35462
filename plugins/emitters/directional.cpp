// Directional light (Mitsuba 3 `directional`): parallel light of the given irradiance from
// infinitely far away, travelling along `direction` (or +Z of to_world).
#include "radiant/emitter.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "radiant/warp.h"

namespace radiant {

class DirectionalLight final : public Emitter {
public:
    explicit DirectionalLight(const Properties &props) {
        m_irradiance = props.get_color("irradiance", Color(1.f));
        Vector3f d(0, 0, 1);
        if (props.has("direction")) {
            if (props.has("to_world"))
                throw props.error("direction", "give either direction or to_world, not both");
            d = props.get_vector("direction");
        } else {
            d = props.get_transform("to_world", Transform()).apply_vector(d);
        }
        if (!(squared_norm(d) > 0)) throw props.error("direction", "direction has zero length");
        m_direction = normalize(d);
        m_flags = EmitterDeltaDirection | EmitterInfinite;
    }

    void set_scene(const Scene &scene) override { m_sphere = scene.bounding_sphere(); }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f) const override {
        DirectionSample ds;
        ds.d = -m_direction;
        ds.n = m_direction;
        ds.dist = Inf;
        ds.p = ref.p + ds.d * (2 * m_sphere.radius + norm(ref.p - m_sphere.center));
        ds.pdf = 1, ds.delta = true;
        return {ds, m_irradiance};
    }

    float pdf_direction(const SurfaceInteraction &, const DirectionSample &) const override {
        return 0;
    }

    EmitterRaySample sample_ray(Point2f u1, Point2f) const override {
        Frame frame(m_direction);
        Point2f disk = warp::square_to_uniform_disk_concentric(u1);
        Point3f o = m_sphere.center - m_direction * m_sphere.radius +
                    (frame.s * disk.x + frame.t * disk.y) * m_sphere.radius;
        return {Ray(o, m_direction), m_irradiance * (Pi * m_sphere.radius * m_sphere.radius)};
    }

    float power() const override {
        return Pi * m_sphere.radius * m_sphere.radius * m_irradiance.mean();
    }

private:
    Color m_irradiance;
    Vector3f m_direction;
    BoundingSphere m_sphere;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::DirectionalLight, "Parallel light from a direction")
