// Signed distance field on a grid (Mitsuba 3 `sdfgrid`): a single-channel .vol file whose
// samples sit on the vertices of a regular grid over the unit cube (placed by to_world), the
// surface being the zero set of their trilinear interpolant (negative inside). Each voxel the
// surface passes through is one Embree primitive; a ray meets it where the interpolant along the
// ray, a cubic, first changes sign (Marmitt et al. 2004: split at the derivative's roots so that
// each piece is monotonic, then Newton's method kept inside the bracket by bisection). The
// values where a ray enters and leaves a voxel are interpolated on the face with the crossed
// coordinate exactly 0 or 1, so two voxels sharing a face agree on its sign and no hit is lost
// between them. Geometric normals are the interpolant's gradient; `normals` "smooth" (the
// default, as Mitsuba) blends the gradients of the eight voxels around the nearest grid vertex
// (Hansson-Söderlund, Evans and Akenine-Möller 2022) so that shading is continuous across voxels,
// "analytic" shades with the gradient. As in Mitsuba it has no uv and cannot emit light.
#include "../volumes/vol_file.h"
#include "radiant/error.h"
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "vector3d.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace radiant {

namespace {

/// A polynomial in the ray parameter of degree at most 3, lowest coefficient first.
using Cubic = std::array<double, 4>;

Cubic times(const Cubic &a, const Cubic &b) {
    Cubic r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; i + j < 4; ++j) r[i + j] += a[i] * b[j];
    return r;
}

double eval(const Cubic &c, double s) {
    return ((c[3] * s + c[2]) * s + c[1]) * s + c[0];
}

double lerp(double a, double b, double t) {
    return a + (b - a) * t;
}

} // namespace

class SDFGrid final : public Shape {
public:
    explicit SDFGrid(const Properties &props) : Shape(props) {
        if (emitter())
            throw props.error("", "an sdfgrid cannot be an area emitter (as in Mitsuba)");
        std::string normals = props.get_string("normals", "smooth");
        if (normals != "smooth" && normals != "analytic")
            throw props.error("normals", "normals must be \"smooth\" or \"analytic\"");
        m_smooth = normals == "smooth";
#ifdef RADIANT_TEST_ANALYTIC_NORMALS
        // The reference tests' deliberate error: shading with the gradient even when smooth
        // normals are asked for.
        m_smooth = false;
#endif
        if (!props.has("filename"))
            throw props.error("", "sdfgrid needs a filename (a single-channel .vol grid)");
        VolFile vol;
        try {
            vol = read_vol_file(props.get_string("filename"), true);
        } catch (const Error &e) {
            throw props.error("filename", e.message());
        }
        if (vol.channels != 1)
            throw props.error(
                "filename", fmt::format("an SDF grid has one channel, this one {}", vol.channels));
        if (vol.res[0] < 2 || vol.res[1] < 2 || vol.res[2] < 2)
            throw props.error("filename", "an SDF grid needs at least 2 samples along each axis");
        m_res = vol.res;
        m_data = std::move(vol.data);
        m_to_world = props.get_transform("to_world", Transform());
        m_to_local = m_to_world.inverse();
        for (int z = 0; z + 1 < m_res[2]; ++z)
            for (int y = 0; y + 1 < m_res[1]; ++y)
                for (int x = 0; x + 1 < m_res[0]; ++x) {
                    float lo = Inf, hi = -Inf;
                    for (int i = 0; i < 8; ++i) {
                        float v = at(x + (i & 1), y + (i >> 1 & 1), z + (i >> 2));
                        lo = std::min(lo, v), hi = std::max(hi, v);
                    }
                    if (lo <= 0 && hi >= 0) m_voxels.push_back({x, y, z});
                }
        if (m_voxels.empty())
            throw props.error("filename", "the SDF grid has no voxel that the surface (its zero "
                                          "set) passes through");
        for (const auto &v : m_voxels) m_boxes.push_back(world_box(v));
    }

    uint32_t primitive_count() const override {
        return uint32_t(m_voxels.size());
    }

    BoundingBox bbox() const override {
        BoundingBox b;
        for (const BoundingBox &v : m_boxes) b.expand(v.lo), b.expand(v.hi);
        return b;
    }

    BoundingBox primitive_bbox(uint32_t prim) const override {
        return m_boxes[prim];
    }

    float intersect(const Ray &ray, uint32_t prim) const override {
        const std::array<int, 3> &v = m_voxels[prim];
        // The ray in grid units relative to the voxel's lower corner; t is unchanged.
        Point3f o = m_to_local.apply_point(ray.o);
        Vector3f d = m_to_local.apply_vector(ray.d);
        double og[3], dg[3];
        for (int a = 0; a < 3; ++a) {
            og[a] = double(o[a]) * (m_res[a] - 1) - v[a];
            dg[a] = double(d[a]) * (m_res[a] - 1);
        }
        // Slab test against [0, 1]^3, remembering the faces crossed at entry and exit.
        double t0 = ray.tmin, t1 = ray.tmax;
        int enter = -1, leave = -1;
        for (int a = 0; a < 3; ++a) {
            if (dg[a] == 0) {
                if (og[a] < 0 || og[a] > 1) return Inf;
                continue;
            }
            double n = -og[a] / dg[a], f = (1 - og[a]) / dg[a];
            if (n > f) std::swap(n, f);
            if (n > t0) t0 = n, enter = a;
            if (f < t1) t1 = f, leave = a;
        }
        if (!(t0 <= t1)) return Inf;
        const double length = t1 - t0;
        Cubic X{og[0] + dg[0] * t0, dg[0]}, Y{og[1] + dg[1] * t0, dg[1]},
            Z{og[2] + dg[2] * t0, dg[2]};
        const std::array<double, 8> k = coefficients(v);
        Cubic f{k[0]};
        auto add = [&](const Cubic &p, double w) {
            for (int i = 0; i < 4; ++i) f[i] += w * p[i];
        };
        add(X, k[1]), add(Y, k[2]), add(times(X, Y), k[3]), add(Z, k[4]), add(times(X, Z), k[5]);
        add(times(Y, Z), k[6]), add(times(times(X, Y), Z), k[7]);
        // Entry and exit values on the voxel's faces, the crossed coordinate exactly 0 or 1.
        auto face_value = [&](double t, int axis) {
            double q[3];
            for (int a = 0; a < 3; ++a) q[a] = std::clamp(og[a] + dg[a] * t, 0.0, 1.0);
            if (axis >= 0) q[axis] = (t == t0) == (dg[axis] > 0) ? 0.0 : 1.0;
            return trilinear(v, q[0], q[1], q[2]);
        };
        double s = solve(f, length, face_value(t0, enter), face_value(t1, leave));
        if (!(s >= 0)) return Inf;
        float t = float(t0 + s);
        return t > ray.tmin && t < ray.tmax ? t : Inf;
    }

    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f) const override {
        const std::array<int, 3> &v = m_voxels[prim];
        SurfaceInteraction si;
        si.p = ray.o + ray.d * t;
        Point3f local = m_to_local.apply_point(si.p);
        double g[3];
        for (int a = 0; a < 3; ++a) g[a] = double(local[a]) * (m_res[a] - 1);
        Vector3f grad = gradient(v, g);
        si.n = normalize(m_to_world.apply_normal(grad));
        Vector3f shading = m_smooth ? normalize(m_to_world.apply_normal(smooth(g))) : si.n;
        if (!(norm(shading) > 0) || !std::isfinite(shading.x)) shading = si.n;
        si.sh_frame = Frame(shading);
        si.dp_du = si.sh_frame.s, si.dp_dv = si.sh_frame.t;
        // The root is found to 1e-7 of the voxel's extent along the ray; the float point adds
        // its own rounding and that of the transform.
        float along = float(1e-7 * norm(ray.d)) * (std::abs(t) + 1);
        si.p_error = abs(si.p) * gamma_bound(8) + Vector3f(along);
        si.t = t;
        si.wi = si.to_local(-ray.d);
        si.shape = this;
        si.prim_index = prim;
        return si;
    }

    /// No sampling: as in Mitsuba, an SDF grid cannot be an emitter.
    PositionSample sample_position(Point2f) const override {
        return {};
    }
    float surface_area() const override {
        return 0;
    }
    TriangleMesh to_mesh() const override {
        throw Error("an sdfgrid has no triangle mesh (radiosity cannot render it)");
    }

private:
    float at(int x, int y, int z) const {
        x = std::clamp(x, 0, m_res[0] - 1), y = std::clamp(y, 0, m_res[1] - 1);
        z = std::clamp(z, 0, m_res[2] - 1);
        return m_data[(size_t(z) * m_res[1] + y) * m_res[0] + x];
    }

    /// The trilinear interpolant of voxel `v` as k0 + k1 x + k2 y + k3 xy + k4 z + k5 xz +
    /// k6 yz + k7 xyz in voxel coordinates.
    std::array<double, 8> coefficients(const std::array<int, 3> &v) const {
        double c[8];
        for (int i = 0; i < 8; ++i) c[i] = at(v[0] + (i & 1), v[1] + (i >> 1 & 1), v[2] + (i >> 2));
        return {c[0],
                c[1] - c[0],
                c[2] - c[0],
                c[3] - c[2] - c[1] + c[0],
                c[4] - c[0],
                c[5] - c[4] - c[1] + c[0],
                c[6] - c[4] - c[2] + c[0],
                c[7] - c[6] - c[5] + c[4] - c[3] + c[2] + c[1] - c[0]};
    }

    double trilinear(const std::array<int, 3> &v, double x, double y, double z) const {
        auto c = [&](int i) {
            return double(at(v[0] + (i & 1), v[1] + (i >> 1 & 1), v[2] + (i >> 2)));
        };
        return lerp(lerp(lerp(c(0), c(1), x), lerp(c(2), c(3), x), y),
                    lerp(lerp(c(4), c(5), x), lerp(c(6), c(7), x), y), z);
    }

    /// The first s in [0, length] where `f` changes sign, given its values at the ends (the
    /// face-consistent ones); negative when there is none.
    static double solve(const Cubic &f, double length, double f_begin, double f_end) {
        // The derivative's roots split [0, length] into monotonic pieces.
        double cuts[4] = {0, length, length, length};
        int n = 1;
        const double a = 3 * f[3], b = 2 * f[2], c = f[1];
        if (a != 0) {
            double disc = b * b - 4 * a * c;
            if (disc > 0) {
                double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
                double r0 = q / a, r1 = q != 0 ? c / q : r0;
                if (r0 > r1) std::swap(r0, r1);
                for (double r : {r0, r1})
                    if (r > cuts[n - 1] && r < length) cuts[n++] = r;
            }
        } else if (b != 0) {
            double r = -c / b;
            if (r > 0 && r < length) cuts[n++] = r;
        }
        cuts[n] = length;
        for (int i = 0; i < n; ++i) {
            double lo = cuts[i], hi = cuts[i + 1];
            double f_lo = i == 0 ? f_begin : eval(f, lo), f_hi = i + 1 == n ? f_end : eval(f, hi);
            if (f_lo == 0) return lo;
            if (f_lo * f_hi > 0) continue;
            // Newton from the secant estimate, bisecting when a step leaves the bracket.
            double s = lo + (hi - lo) * (f_lo / (f_lo - f_hi));
            if (!(s >= lo && s <= hi)) s = 0.5 * (lo + hi);
            for (int it = 0; it < 60; ++it) {
                double fs = eval(f, s);
                if (fs == 0) return s;
                if ((fs > 0) == (f_lo > 0))
                    lo = s;
                else
                    hi = s;
                double slope = (3 * f[3] * s + 2 * f[2]) * s + f[1];
                double next = s - fs / slope;
                if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
                bool done = std::abs(next - s) <= 1e-7 * length;
                s = next;
                if (done) break;
            }
            return s;
        }
        return -1;
    }

    /// The interpolant's gradient in local (unit cube) units at grid coordinates `g`, from
    /// voxel `v`'s corners.
    Vector3f gradient(const std::array<int, 3> &v, const double g[3]) const {
        double x = std::clamp(g[0] - v[0], 0.0, 1.0), y = std::clamp(g[1] - v[1], 0.0, 1.0),
               z = std::clamp(g[2] - v[2], 0.0, 1.0);
        std::array<double, 8> k = coefficients(v);
        double gx = k[1] + k[3] * y + k[5] * z + k[7] * y * z;
        double gy = k[2] + k[3] * x + k[6] * z + k[7] * x * z;
        double gz = k[4] + k[5] * x + k[6] * y + k[7] * x * y;
        return Vector3f(float(gx * (m_res[0] - 1)), float(gy * (m_res[1] - 1)),
                        float(gz * (m_res[2] - 1)));
    }

    /// The smooth shading normal (local units, not normalised) at grid coordinates `g`: the
    /// eight voxels around the grid vertex nearest to `g` each contribute their own gradient,
    /// blended trilinearly by the position of `g` relative to their centres. A voxel's gradient
    /// along an axis is the difference of the interpolant across the voxel on that axis, taken
    /// at the position of `g` along the other two (bilinear in the cell that holds `g`). Voxels
    /// beyond the grid get no weight; samples beyond it are clamped.
    Vector3f smooth(const double g[3]) const {
        int cell[3], lower[3];
        double w[3], blend[3];
        for (int a = 0; a < 3; ++a) {
            cell[a] = std::clamp(int(std::floor(g[a])), 0, m_res[a] - 2);
            w[a] = g[a] - cell[a];
            lower[a] = int(std::lround(g[a])) - 1;
            blend[a] = g[a] - lower[a] - 0.5;
        }
        // The interpolant on the grid plane `q` along axis a, at g's other two coordinates.
        auto plane = [&](int a, int q) {
            int b = (a + 1) % 3, c = (a + 2) % 3;
            double f[4];
            for (int i = 0; i < 4; ++i) {
                int idx[3];
                idx[a] = q, idx[b] = cell[b] + (i & 1), idx[c] = cell[c] + (i >> 1);
                f[i] = at(idx[0], idx[1], idx[2]);
            }
            return lerp(lerp(f[0], f[1], w[b]), lerp(f[2], f[3], w[b]), w[c]);
        };
        // The difference across the lower (d0) and the upper (d1) voxel of each axis: one is
        // the cell holding g, the other its neighbour on the side of the nearest vertex.
        double d0[3], d1[3];
        for (int a = 0; a < 3; ++a) {
            bool upper = cell[a] != lower[a];
            double g0 = plane(a, cell[a]), g1 = plane(a, cell[a] + 1);
            double across = g1 - g0;
            double other = upper ? g0 - plane(a, cell[a] - 1) : plane(a, cell[a] + 2) - g1;
            d0[a] = (upper ? other : across) * (m_res[a] - 1);
            d1[a] = (upper ? across : other) * (m_res[a] - 1);
        }
        bool inside[3];
        for (int a = 0; a < 3; ++a) {
            inside[a] = lower[a] >= 0;
            if (!inside[a]) blend[a] = 1;
        }
        Vector3f n[8];
        for (int i = 0; i < 8; ++i) {
            bool hi[3] = {(i & 1) != 0, (i & 2) != 0, (i & 4) != 0};
            Vector3f dir(float(hi[0] ? d1[0] : d0[0]), float(hi[1] ? d1[1] : d0[1]),
                         float(hi[2] ? d1[2] : d0[2]));
            bool used = (hi[0] || inside[0]) && (hi[1] || inside[1]) && (hi[2] || inside[2]);
            n[i] = used && norm(dir) > 0 ? normalize(dir) : Vector3f(0.f);
        }
        auto mix = [](Vector3f a, Vector3f b, double t) { return a + (b - a) * float(t); };
        return mix(mix(mix(n[0], n[1], blend[0]), mix(n[2], n[3], blend[0]), blend[1]),
                   mix(mix(n[4], n[5], blend[0]), mix(n[6], n[7], blend[0]), blend[1]), blend[2]);
    }

    /// World-space bounds of voxel `v`, rounded outward.
    BoundingBox world_box(const std::array<int, 3> &v) const {
        Vector3d lo(Inf, Inf, Inf), hi(-Inf, -Inf, -Inf);
        const Matrix4 &m = m_to_world.matrix();
        for (int i = 0; i < 8; ++i) {
            Vector3d p = apply_point(m, {double(v[0] + (i & 1)) / (m_res[0] - 1),
                                         double(v[1] + (i >> 1 & 1)) / (m_res[1] - 1),
                                         double(v[2] + (i >> 2)) / (m_res[2] - 1)});
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
        Vector3d pad = (hi - lo) * 1e-6 + Vector3d(1e-30, 1e-30, 1e-30);
        return outward_box(lo - pad, hi + pad);
    }

    std::array<int, 3> m_res{};
    std::vector<float> m_data;
    std::vector<std::array<int, 3>> m_voxels;
    std::vector<BoundingBox> m_boxes;
    Transform m_to_world, m_to_local;
    bool m_smooth = true;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::SDFGrid, "Signed distance field on a grid")
