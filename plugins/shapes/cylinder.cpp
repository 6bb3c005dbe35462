// Analytic open cylinder (Mitsuba's `cylinder`): the lateral surface between p0 and p1, no end
// caps, normals outward. Handed to Embree as user geometry; rays are intersected in double
// precision in the cylinder's own frame.
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "tangent90.h"
#include "vector3d.h"

namespace radiant {

class Cylinder final : public Shape {
public:
    explicit Cylinder(const Properties &props) : Shape(props) {
        m_flip = props.get_bool("flip_normals", false);
        float radius = props.get_float("radius", 1.f);
        Point3f p0 = props.get_point("p0", Point3f(0)),
                p1 = props.get_point("p1", Point3f(0, 0, 1));
        Transform to_world = props.get_transform("to_world", Transform());
        if (!(radius > 0) || !std::isfinite(radius))
            throw props.error("radius", fmt::format("radius must be positive, got {}", radius));
        Vector3f d = p1 - p0;
        if (!(norm(d) > 0)) throw props.error("p1", "p0 and p1 must differ");

        // As in Mitsuba: to_world * translate(p0) * frame(d) * scale(radius, radius, |d|). The
        // frame of d is the branchless one Mitsuba also uses, which fixes where u = 0 lies.
        Frame f(normalize(d));
        Matrix4 frame = Matrix4::identity();
        for (int i = 0; i < 3; ++i) {
            frame.m[i][0] = f.s[i], frame.m[i][1] = f.t[i], frame.m[i][2] = f.n[i];
        }
        Matrix4 m = (to_world * Transform::translate(p0) * Transform(frame, frame.transpose()) *
                     Transform::scale({radius, radius, norm(d)}))
                        .matrix();
        Vector3d a = matrix_column(m, 0), b = matrix_column(m, 1), c = matrix_column(m, 2);
        m_radius = norm(a);
        m_length = norm(c);
        // Mitsuba warns and drops shears and non-uniform radii; radiant refuses them, as its
        // sphere does. Mirrors are refused too (they would turn the normals inward).
        auto orthogonal = [](Vector3d x, Vector3d y) {
            return std::abs(dot(x, y)) <= 1e-5 * norm(x) * norm(y);
        };
        if (!is_affine(m) || !(m_radius > 0) || !(m_length > 0) || !std::isfinite(m_radius) ||
            !std::isfinite(m_length) || std::abs(norm(b) - m_radius) > 1e-5 * m_radius ||
            !orthogonal(a, b) || !orthogonal(a, c) || !orthogonal(b, c) || dot(cross(a, b), c) < 0)
            throw props.error("to_world", "a cylinder's to_world may only rotate, translate and "
                                          "scale (uniformly across the axis): it has a shear, "
                                          "a mirror, a projection or an elliptic cross-section");
        m_origin = matrix_column(m, 3);
        m_axes[0] = a * (1 / m_radius), m_axes[1] = b * (1 / m_radius);
        m_axes[2] = c * (1 / m_length);
        m_area = float(2 * M_PI * m_radius * m_length);
    }

    BoundingBox bbox() const override {
        // The box of the two end circles: each reaches r * sqrt(ex_i^2 + ey_i^2) per axis.
        Vector3d e(std::hypot(m_axes[0].x, m_axes[1].x), std::hypot(m_axes[0].y, m_axes[1].y),
                   std::hypot(m_axes[0].z, m_axes[1].z));
        e = e * m_radius;
        Vector3d q = m_origin + m_axes[2] * m_length;
        return outward_box({std::min(m_origin.x, q.x) - e.x, std::min(m_origin.y, q.y) - e.y,
                            std::min(m_origin.z, q.z) - e.z},
                           {std::max(m_origin.x, q.x) + e.x, std::max(m_origin.y, q.y) + e.y,
                            std::max(m_origin.z, q.z) + e.z});
    }

    float intersect(const Ray &ray, uint32_t) const override {
        Vector3d o = local(Vector3d(ray.o)), d = local_dir(Vector3d(ray.d));
        double a = d.x * d.x + d.y * d.y;
        if (!(a > 0)) return Inf; // parallel to the axis: never crosses the wall
        // The quadratic from the ray's closest approach to the axis (as in the sphere), which
        // avoids cancellation for thin cylinders far away. No std::hypot: glibc's correctly
        // rounded one took as long as the rest of this function, and squares of coordinates
        // that came from floats cannot overflow a double.
        double b = o.x * d.x + o.y * d.y;
        double fx = o.x - d.x * (b / a), fy = o.y - d.y * (b / a);
        double f = std::sqrt(fx * fx + fy * fy);
        double disc = a * (m_radius - f) * (m_radius + f);
        if (!(disc >= 0)) return Inf;
        double q = -(b + std::copysign(std::sqrt(disc), b));
        if (q == 0) return Inf;
        double t0 = (o.x * o.x + o.y * o.y - m_radius * m_radius) / q, t1 = q / a;
        if (t0 > t1) std::swap(t0, t1);
        for (double t : {t0, t1}) {
            float tf = float(t);
            double z = o.z + d.z * t;
            if (tf > ray.tmin && tf < ray.tmax && z >= 0 && z <= m_length) return tf;
        }
        return Inf;
    }

    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f) const override {
        Vector3d l = local(Vector3d(ray.o) + Vector3d(ray.d) * double(t));
        double phi = std::atan2(l.y, l.x);
        if (phi < 0) phi += 2 * M_PI;
        SurfaceInteraction si;
        // Projected onto the wall, so only the rounding to float remains (as for the sphere).
        double z = std::clamp(l.z, 0.0, m_length);
        si.p = Point3f(world(std::cos(phi) * m_radius, std::sin(phi) * m_radius, z));
        si.p_error = Vector3f(gamma_bound(5) * max_component(abs(si.p)));
        si.uv = {float(phi / (2 * M_PI)), float(z / m_length)};
        // Mitsuba's tangents: dp/du along the azimuth, dp/dv along the axis.
        Vector3d du =
            (m_axes[1] * std::cos(phi) - m_axes[0] * std::sin(phi)) * (2 * M_PI * m_radius);
        si.dp_du = Vector3f(du), si.dp_dv = Vector3f(m_axes[2] * m_length);
        Normal3f n = normalize(Vector3f(m_axes[0] * std::cos(phi) + m_axes[1] * std::sin(phi)));
        si.n = m_flip ? -n : n;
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
        double phi = 2 * M_PI * u.y;
        PositionSample ps;
        ps.p = Point3f(world(std::cos(phi) * m_radius, std::sin(phi) * m_radius, u.x * m_length));
        Normal3f n = normalize(Vector3f(m_axes[0] * std::cos(phi) + m_axes[1] * std::sin(phi)));
        ps.n = m_flip ? -n : n;
        ps.uv = {u.y, u.x};
        ps.pdf = 1 / m_area;
        return ps;
    }

    float surface_area() const override {
        return m_area;
    }

    /// 64 segments around by 8 rings along the axis, with exact normals and Mitsuba's uvs.
    TriangleMesh to_mesh() const override {
        constexpr uint32_t Segments = 64, Rings = 8;
        TriangleMesh mesh;
        for (uint32_t j = 0; j <= Rings; ++j)
            for (uint32_t i = 0; i <= Segments; ++i) {
                double phi = 2 * M_PI * i / Segments;
                mesh.positions.push_back(Point3f(world(
                    std::cos(phi) * m_radius, std::sin(phi) * m_radius, m_length * j / Rings)));
                Normal3f n =
                    normalize(Vector3f(m_axes[0] * std::cos(phi) + m_axes[1] * std::sin(phi)));
                mesh.normals.push_back(m_flip ? -n : n);
                mesh.uvs.push_back({float(i) / Segments, float(j) / Rings});
            }
        auto vertex = [&](uint32_t j, uint32_t i) { return j * (Segments + 1) + i; };
        for (uint32_t j = 0; j < Rings; ++j)
            for (uint32_t i = 0; i < Segments; ++i) {
                // Counter-clockwise about the axis seen from outside faces outward.
                uint32_t a = vertex(j, i), b = vertex(j, i + 1), c = vertex(j + 1, i + 1),
                         d = vertex(j + 1, i);
                if (m_flip) std::swap(b, d);
                mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
            }
        return mesh;
    }

private:
    /// World point to the cylinder frame (axes orthonormal, so the transpose inverts).
    Vector3d local(Vector3d p) const {
        return local_dir(p - m_origin);
    }
    Vector3d local_dir(Vector3d v) const {
        return {dot(v, m_axes[0]), dot(v, m_axes[1]), dot(v, m_axes[2])};
    }
    Vector3d world(double x, double y, double z) const {
        return m_origin + m_axes[0] * x + m_axes[1] * y + m_axes[2] * z;
    }

    Vector3d m_origin;
    /// World directions of the local axes (x, y across, z along the centerline), orthonormal.
    Vector3d m_axes[3];
    double m_radius = 1, m_length = 1;
    float m_area = 0;
    bool m_flip = false;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Cylinder, "analytic open cylinder (p0, p1, radius, to_world)")
