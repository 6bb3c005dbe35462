// Analytic sphere (Mitsuba's `sphere`), handed to Embree as user geometry. The quadratic is
// solved in double precision relative to the center, and hit points are projected back onto
// the sphere, so that error bounds stay small at any distance and radius.
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "radiant/warp.h"
#include "tangent90.h"
#include "vector3d.h"

namespace radiant {

class Sphere final : public Shape {
public:
    explicit Sphere(const Properties &props) : Shape(props) {
        Point3f center = props.get_point("center", Point3f(0));
        float radius = props.get_float("radius", 1.f);
        if (!(radius > 0) || !std::isfinite(radius))
            throw props.error("radius", fmt::format("radius must be positive, got {}", radius));
        Transform to_world = props.get_transform("to_world", Transform());
        m_flip = props.get_bool("flip_normals", false);

        // As in Mitsuba, the sphere is to_world applied to the sphere given by center and radius.
        Matrix4 m =
            (to_world * Transform::translate(center) * Transform::scale(Vector3f(radius))).matrix();
        Vector3d cols[3] = {matrix_column(m, 0), matrix_column(m, 1), matrix_column(m, 2)};
        double s2 = (dot(cols[0], cols[0]) + dot(cols[1], cols[1]) + dot(cols[2], cols[2])) / 3;
        // The image of a sphere stays a sphere only under similarity transforms: the columns
        // must be orthogonal and of one length.
        bool similar = is_affine(m) && s2 > 0 && std::isfinite(s2);
        for (int i = 0; i < 3 && similar; ++i)
            for (int j = 0; j < 3; ++j)
                if (std::abs(dot(cols[i], cols[j]) - (i == j ? s2 : 0)) > 1e-5 * s2)
                    similar = false;
        if (!similar)
            throw props.error("to_world", "a sphere's to_world may only rotate, translate and "
                                          "scale uniformly (it has a non-uniform scale, shear "
                                          "or projection)");
        m_radius = std::sqrt(s2);
        m_center = matrix_column(m, 3);
        for (int i = 0; i < 3; ++i) m_axes[i] = Vector3f(cols[i] * (1 / m_radius));
        m_area = float(4 * M_PI * s2);
    }

    BoundingBox bbox() const override {
        Vector3d r(m_radius, m_radius, m_radius);
        return outward_box(m_center - r, m_center + r);
    }

    float intersect(const Ray &ray, uint32_t prim) const override {
        double t0, t1;
        if (!solve(ray, t0, t1)) return Inf;
        for (double t : {t0, t1}) {
            float tf = float(t);
            if (tf > ray.tmin && tf < ray.tmax) return tf;
        }
        return Inf;
    }

    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f) const override {
        Vector3d local = Vector3d(ray.o) - m_center + Vector3d(ray.d) * double(t);
        double len = norm(local);
        Vector3d dir = len > 0 ? local * (1 / len) : Vector3d(0, 0, 1);
        SurfaceInteraction si;
        // Projecting onto the sphere removes the error along the ray; what remains is the
        // rounding of the double result to float, at most half an ulp of the largest
        // coordinate in any direction. The bound is the same on every axis because that
        // rounding also moves the point off the curved surface along axes where the point's
        // own coordinate is small (a small sphere far out on the x axis).
        si.p = Point3f(m_center + dir * m_radius);
        si.p_error = Vector3f(gamma_bound(5) * max_component(abs(si.p)));
        Normal3f n = normalize(Normal3f(dir));
        si.uv = uv_of(n);
        si.n = m_flip ? -n : n;
        // Mitsuba's tangents: dp/du along the azimuth, dp/dv towards the -Z pole.
        float lx = dot(n, m_axes[0]), ly = dot(n, m_axes[1]), lz = dot(n, m_axes[2]);
        float r = float(m_radius), rho = std::hypot(lx, ly);
        si.dp_du = (m_axes[1] * lx - m_axes[0] * ly) * (2 * Pi * r);
        Vector3f radial = rho > 0 ? (m_axes[0] * lx + m_axes[1] * ly) / rho : m_axes[0];
        si.dp_dv = (radial * lz - m_axes[2] * rho) * (Pi * r);
        si.sh_frame = Frame::from_tangent(si.n, si.dp_du);
        si.t = t;
        si.wi = si.to_local(-ray.d);
        si.shape = this;
        si.prim_index = prim;
#ifdef RADIANT_TEST_ROTATE_TANGENT
        rotate_tangent_90(si, ray);
#endif
        return si;
    }

    PositionSample sample_position(Point2f u) const override {
        Vector3f local = warp::square_to_uniform_sphere(u);
        Normal3f n = normalize(m_axes[0] * local.x + m_axes[1] * local.y + m_axes[2] * local.z);
        PositionSample ps;
        ps.p = Point3f(m_center + Vector3d(n) * m_radius);
        ps.n = m_flip ? -n : n;
        ps.uv = uv_of(n);
        ps.pdf = 1 / m_area;
        return ps;
    }

    /// From outside, samples the cone of directions in which the sphere is seen, uniformly;
    /// from inside (or on the surface), falls back to area sampling.
    DirectionSample sample_direction(const SurfaceInteraction &ref, Point2f u) const override {
        Vector3d to_ref = Vector3d(ref.p) - m_center;
        double dc2 = dot(to_ref, to_ref);
        if (!sees_from_outside(dc2)) return Shape::sample_direction(ref, u);

        double dc = std::sqrt(dc2), sin2_max = m_radius * m_radius / dc2;
        double cos_max = std::sqrt(std::max(0.0, 1 - sin2_max));
        double w = u.x * one_minus_cos(sin2_max, cos_max);
        // cos(theta) = 1 - w, in a form that keeps its accuracy for tiny cones.
        double cos_theta = 1 - w, sin2_theta = w * (2 - w);
        // Angle at the center between the reference point and the point hit by the sampled
        // direction (pbrt-v4, Sec. 6.2.4).
        double cos_alpha = sin2_theta / std::sqrt(sin2_max) +
                           cos_theta * std::sqrt(std::max(0.0, 1 - sin2_theta / sin2_max));
        double sin_alpha = std::sqrt(std::max(0.0, 1 - cos_alpha * cos_alpha));
        double phi = 2 * M_PI * u.y;
        Frame frame(normalize(Vector3f(to_ref * (1 / dc))));
        Vector3d dir =
            Vector3d(frame.n) * cos_alpha +
            (Vector3d(frame.s) * std::cos(phi) + Vector3d(frame.t) * std::sin(phi)) * sin_alpha;
        Normal3f n = normalize(Normal3f(dir));

        DirectionSample ds;
        ds.p = Point3f(m_center + Vector3d(n) * m_radius);
        ds.n = m_flip ? -n : n;
        ds.uv = uv_of(n); // textured area lights evaluate their radiance there
        Vector3f d = ds.p - ref.p;
        ds.dist = norm(d);
        if (!(ds.dist > 0)) return ds;
        ds.d = d / ds.dist;
        ds.pdf = cone_pdf(sin2_max);
        return ds;
    }

    float pdf_direction(const SurfaceInteraction &ref, const DirectionSample &ds) const override {
        Vector3d to_ref = Vector3d(ref.p) - m_center;
        double dc2 = dot(to_ref, to_ref);
        if (!sees_from_outside(dc2)) return Shape::pdf_direction(ref, ds);
        return cone_pdf(m_radius * m_radius / dc2);
    }

    float surface_area() const override {
        return m_area;
    }

    /// A UV sphere of 64 segments by 32 rings with exact vertex normals and Mitsuba's uvs.
    TriangleMesh to_mesh() const override {
        constexpr uint32_t Segments = 64, Rings = 32;
        TriangleMesh mesh;
        for (uint32_t j = 0; j <= Rings; ++j) {
            double theta = M_PI * j / Rings;
            for (uint32_t i = 0; i <= Segments; ++i) {
                double phi = 2 * M_PI * i / Segments;
                Vector3d local(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                               std::cos(theta));
                Vector3d dir = Vector3d(m_axes[0]) * local.x + Vector3d(m_axes[1]) * local.y +
                               Vector3d(m_axes[2]) * local.z;
                Normal3f n = normalize(Normal3f(dir));
                mesh.positions.push_back(Point3f(m_center + dir * m_radius));
                mesh.normals.push_back(m_flip ? -n : n);
                mesh.uvs.push_back({float(i) / Segments, float(j) / Rings});
            }
        }
        auto vertex = [&](uint32_t j, uint32_t i) { return j * (Segments + 1) + i; };
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            // Outward winding is (theta, phi) order; flip_normals reverses it.
            if (m_flip) std::swap(b, c);
            mesh.indices.insert(mesh.indices.end(), {a, b, c});
        };
        for (uint32_t j = 0; j < Rings; ++j)
            for (uint32_t i = 0; i < Segments; ++i) {
                // The pole rows collapse to a point; skip the triangles that would be empty.
                if (j > 0) add(vertex(j, i), vertex(j + 1, i), vertex(j, i + 1));
                if (j + 1 < Rings) add(vertex(j, i + 1), vertex(j + 1, i), vertex(j + 1, i + 1));
            }
        return mesh;
    }

private:
    /// Whether the reference point is far enough outside for cone sampling; points on the
    /// surface (within rounding) count as inside, where area sampling is always valid.
    bool sees_from_outside(double dc2) const {
        double r = m_radius * (1 + 1e-4);
        return dc2 > r * r;
    }

    /// 1 - cos(theta_max), without the cancellation of the direct form for small cones.
    static double one_minus_cos(double sin2_max, double cos_max) {
        return sin2_max / (1 + cos_max);
    }

    static float cone_pdf(double sin2_max) {
        double cos_max = std::sqrt(std::max(0.0, 1 - sin2_max));
        return float(1 / (2 * M_PI * one_minus_cos(sin2_max, cos_max)));
    }

    /// Both roots of the ray-sphere quadratic, in increasing order.
    bool solve(const Ray &ray, double &t0, double &t1) const {
        Vector3d o = Vector3d(ray.o) - m_center, d(ray.d);
        double a = dot(d, d), b = dot(o, d), r2 = m_radius * m_radius, c = dot(o, o) - r2;
        if (!(a > 0)) return false;
        double inv_a = 1 / a;
        // b^2 - a c from the ray's closest approach to the center, which avoids the
        // cancellation of the textbook form when the sphere is small and far away
        // (Haines et al., Ray Tracing Gems, ch. 7). r^2 - |f|^2 is as accurate as the
        // factored (r - |f|)(r + |f|), whose |f| is itself a rounded square root, and takes
        // one square root less.
        Vector3d f = o - d * (b * inv_a);
        double disc = a * (r2 - dot(f, f));
        if (!(disc >= 0)) return false;
        double q = -(b + std::copysign(std::sqrt(disc), b));
        if (q == 0) return false; // tangent at the origin: nothing beyond it
        t0 = c / q, t1 = q * inv_a;
        if (t0 > t1) std::swap(t0, t1);
        return true;
    }

    /// Mitsuba's parameterization: u = phi / 2pi, v = theta / pi, in the sphere's own frame.
    Point2f uv_of(Normal3f n) const {
        float x = dot(n, m_axes[0]), y = dot(n, m_axes[1]), z = dot(n, m_axes[2]);
        float phi = std::atan2(y, x);
        if (phi < 0) phi += 2 * Pi;
        return {phi * (0.5f * InvPi), std::acos(std::clamp(z, -1.f, 1.f)) * InvPi};
    }

    Vector3d m_center;
    double m_radius = 1;
    /// The rotation of to_world: world directions of the sphere's local axes.
    Vector3f m_axes[3];
    float m_area = 0;
    bool m_flip = false;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Sphere, "analytic sphere (center, radius, to_world)")
