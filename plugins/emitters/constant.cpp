// Uniform environment light (Mitsuba 3 `constant`): the same radiance from every direction.
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "radiant/warp.h"

namespace radiant {

class ConstantLight final : public Emitter {
public:
    explicit ConstantLight(const Properties &props) {
        m_radiance = props.get_color("radiance", Color(1.f));
        m_flags = EmitterInfinite;
    }

    void set_scene(const Scene &scene) override { m_sphere = scene.bounding_sphere(); }

    WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                             Point2f u) const override {
        DirectionSample ds;
        ds.d = warp::square_to_uniform_sphere(u);
        ds.n = -ds.d;
        ds.dist = Inf;
        ds.p = ref.p + ds.d * (2 * m_sphere.radius + norm(ref.p - m_sphere.center));
        ds.pdf = warp::square_to_uniform_sphere_pdf();
        return {ds, m_radiance / ds.pdf};
    }

    float pdf_direction(const SurfaceInteraction &, const DirectionSample &) const override {
        return warp::square_to_uniform_sphere_pdf();
    }

    Color eval_environment(const Ray &) const override { return m_radiance; }
    float pdf_environment(const Vector3f &) const override {
        return warp::square_to_uniform_sphere_pdf();
    }

    EmitterRaySample sample_ray(Point2f u1, Point2f u2) const override {
        // A direction into the scene, then a point on the disk of the bounding sphere facing it.
        Vector3f d = -warp::square_to_uniform_sphere(u1);
        Frame frame(d);
        Point2f disk = warp::square_to_uniform_disk_concentric(u2);
        Point3f o = m_sphere.center - d * m_sphere.radius +
                    (frame.s * disk.x + frame.t * disk.y) * m_sphere.radius;
        return {Ray(o, d), m_radiance * (4 * Pi * Pi * m_sphere.radius * m_sphere.radius)};
    }

    float power() const override {
        return 4 * Pi * Pi * m_sphere.radius * m_sphere.radius * m_radiance.mean();
    }

private:
    Color m_radiance;
    BoundingSphere m_sphere;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ConstantLight, "Uniform environment light")
