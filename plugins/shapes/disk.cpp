// Analytic unit disk in the z=0 plane facing +Z (Mitsuba's `disk`), handed to Embree as user
// geometry. Rays are moved into the disk's object space in double precision, so any affine
// to_world works, including shears and non-uniform scales that turn it into an ellipse.
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "radiant/warp.h"
#include "tangent90.h"
#include "vector3d.h"

namespace radiant {

class Disk final : public Shape {
public:
    explicit Disk(const Properties &props) : Shape(props) {
        Transform to_world = props.get_transform("to_world", Transform());
        m_flip = props.get_bool("flip_normals", false);
        m_to_world = to_world.matrix();
        m_to_object = to_world.inverse().matrix();
        if (!is_affine(m_to_world))
            throw props.error("to_world", "a disk's to_world must be affine (no projection)");
        Vector3d a = matrix_column(m_to_world, 0), b = matrix_column(m_to_world, 1);
        Vector3d ab = cross(a, b);
        // Any linear map scales areas in the plane by |a x b|.
        m_area = float(M_PI * norm(ab));
        if (!(m_area > 0) || !std::isfinite(m_area))
            throw props.error("to_world", "to_world flattens the disk to zero area");
        // Mitsuba carries +Z through to_world as a normal (inverse transpose), so a mirroring
        // to_world keeps the side that transform gives rather than the one the winding gives.
        Normal3f n = normalize(to_world.apply_normal({0, 0, 1}));
        m_n = m_flip ? -n : n;
        // A mesh orients triangles by winding: reverse it where the normal and the winding
        // of the transformed fan disagree.
        m_reverse_winding = dot(Vector3d(m_n), ab) < 0;
    }

    BoundingBox bbox() const override {
        // The ellipse c + a cos(phi) + b sin(phi) reaches c_i +- sqrt(a_i^2 + b_i^2) per axis.
        Vector3d c = matrix_column(m_to_world, 3), a = matrix_column(m_to_world, 0),
                 b = matrix_column(m_to_world, 1);
        Vector3d e(std::hypot(a.x, b.x), std::hypot(a.y, b.y), std::hypot(a.z, b.z));
        return outward_box(c - e, c + e);
    }

    float intersect(const Ray &ray, uint32_t prim) const override {
        double t;
        Point2f local;
        if (!local_hit(ray, t, local)) return Inf;
        float tf = float(t);
        return tf > ray.tmin && tf < ray.tmax ? tf : Inf;
    }

    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f) const override {
        double t_exact;
        Point2f local;
        // Embree reported a hit, so this succeeds; it recovers the object-space point.
        local_hit(ray, t_exact, local);
        SurfaceInteraction si;
        // The mapped object-space point lies on the plane up to its rounding to float. The
        // bound is the same on every axis so that it also covers the double-precision error
        // of moving spawned rays back into object space, where the normal is along an axis
        // on which the point's coordinate is near zero.
        si.p = world_point(local);
        si.p_error = Vector3f(gamma_bound(5) * max_component(abs(si.p)));
        si.n = m_n;
        si.uv = uv_of(local);
        // Mitsuba's tangents of the polar parameterization: dp/du radial, dp/dv azimuthal.
        float phi = 2 * Pi * si.uv.y;
        Vector3d du = apply_vector(m_to_world, {std::cos(phi), std::sin(phi), 0});
        Vector3d dv = apply_vector(m_to_world, {-local.y, local.x, 0}) * (2 * M_PI);
        si.dp_du = Vector3f(du), si.dp_dv = Vector3f(dv);
        si.sh_frame = Frame::from_tangent(m_n, si.dp_du);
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
        // Affine maps have a constant Jacobian, so uniform in object space is uniform here.
        Point2f local = warp::square_to_uniform_disk_concentric(u);
        PositionSample ps;
        ps.p = world_point(local);
        ps.n = m_n;
        ps.uv = uv_of(local);
        ps.pdf = 1 / m_area;
        return ps;
    }

    float surface_area() const override {
        return m_area;
    }

    /// A fan of 64 triangles. Each triangle has its own center vertex so that the polar uvs
    /// (undefined at r=0) interpolate without a jump across the fan.
    TriangleMesh to_mesh() const override {
        constexpr uint32_t Segments = 64;
        TriangleMesh mesh;
        for (uint32_t i = 0; i <= Segments; ++i) {
            double phi = 2 * M_PI * i / Segments;
            mesh.positions.push_back(world_point({float(std::cos(phi)), float(std::sin(phi))}));
            mesh.uvs.push_back({1, float(i) / Segments});
        }
        for (uint32_t i = 0; i < Segments; ++i) {
            mesh.positions.push_back(world_point({0, 0}));
            mesh.uvs.push_back({0, (i + 0.5f) / Segments});
        }
        for (uint32_t i = 0; i < Segments; ++i) {
            uint32_t center = Segments + 1 + i, a = i, b = i + 1;
            if (m_reverse_winding) std::swap(a, b);
            mesh.indices.insert(mesh.indices.end(), {center, a, b});
        }
        return mesh;
    }

private:
    /// The ray's crossing of the disk plane, in double precision, with its object-space point;
    /// false when the ray is parallel to the plane or misses the unit circle.
    bool local_hit(const Ray &ray, double &t, Point2f &local) const {
        Vector3d o = apply_point(m_to_object, Vector3d(ray.o));
        Vector3d d = apply_vector(m_to_object, Vector3d(ray.d));
        if (d.z == 0) return false;
        t = -o.z / d.z;
        double x = o.x + t * d.x, y = o.y + t * d.y;
        local = {float(x), float(y)};
        return x * x + y * y <= 1;
    }

    Point3f world_point(Point2f local) const {
        return Point3f(apply_point(m_to_world, {local.x, local.y, 0}));
    }

    /// Mitsuba's polar parameterization: u = r, v = phi / 2pi.
    static Point2f uv_of(Point2f local) {
        float v = std::atan2(local.y, local.x) * (0.5f * InvPi);
        if (v < 0) v += 1;
        return {std::hypot(local.x, local.y), v};
    }

    Matrix4 m_to_world, m_to_object;
    Normal3f m_n;
    float m_area = 0;
    bool m_flip = false, m_reverse_winding = false;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Disk, "analytic unit disk at z=0 facing +Z (any affine to_world)")
