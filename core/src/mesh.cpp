#include "radiant/mesh.h"
#include "radiant/logging.h"
#include "radiant/warp.h"

namespace radiant {

Mesh::Mesh(const Properties &props) : Shape(props) {}

void Mesh::set_geometry(TriangleMesh mesh, const Transform &to_world, bool flip_normals) {
    m_flip = flip_normals;
    m_positions.resize(mesh.positions.size());
    // A non-finite vertex is a broken file, not a degenerate triangle: refuse it.
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        m_positions[i] = to_world.apply_point(mesh.positions[i]);
        if (!all_finite(m_positions[i]))
            fail("vertex {} is not finite ({}, {}, {}) in the mesh's own coordinates", i,
                 mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    }
    if (!mesh.normals.empty()) {
        if (mesh.normals.size() != mesh.positions.size())
            fail("mesh has {} normals for {} vertices", mesh.normals.size(), mesh.positions.size());
        m_normals.resize(mesh.normals.size());
        for (size_t i = 0; i < mesh.normals.size(); ++i) {
            Normal3f n = to_world.apply_normal(mesh.normals[i]);
            float len = norm(n);
            m_normals[i] = len > 0 && std::isfinite(len) ? n / len : Normal3f(0, 0, 0);
        }
    }
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
        fail("mesh has {} texture coordinates for {} vertices", mesh.uvs.size(),
             mesh.positions.size());
    m_uvs = std::move(mesh.uvs);
    const size_t faces = mesh.indices.size() / 3;
    for (const MeshAttribute &a : mesh.attributes)
        if ((a.channels != 1 && a.channels != 3) ||
            a.values.size() != size_t(a.channels) * (a.per_face() ? faces : m_positions.size()))
            fail("mesh attribute '{}' has {} values for {} {} of {} channel(s)", a.name,
                 a.values.size(), a.per_face() ? faces : m_positions.size(),
                 a.per_face() ? "faces" : "vertices", a.channels);

    // Keep only triangles that can be hit and sampled; Embree and the area table need that.
    size_t dropped_area = 0;
    std::vector<float> areas;
    std::vector<size_t> kept;
    m_indices.clear();
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
        uint32_t i0 = mesh.indices[f], i1 = mesh.indices[f + 1], i2 = mesh.indices[f + 2];
        if (i0 >= m_positions.size() || i1 >= m_positions.size() || i2 >= m_positions.size())
            fail("face {} has a vertex index out of range", f / 3);
        Point3f p0 = m_positions[i0], p1 = m_positions[i1], p2 = m_positions[i2];
        float area = 0.5f * norm(cross(p1 - p0, p2 - p0));
        if (!(area > 0) || !std::isfinite(area)) {
            ++dropped_area;
            continue;
        }
        m_indices.insert(m_indices.end(), {i0, i1, i2});
        kept.push_back(f / 3);
        areas.push_back(area);
        m_bbox.expand(p0), m_bbox.expand(p1), m_bbox.expand(p2);
    }
    if (dropped_area > 0) warn("mesh: dropped {} triangle(s) with zero area", dropped_area);
    m_area_distr = DiscreteDistribution(areas);
    m_area = m_area_distr.sum();
    m_attributes = std::move(mesh.attributes);
    for (MeshAttribute &a : m_attributes) {
        if (!a.per_face() || kept.size() == faces) continue;
        std::vector<float> values;
        values.reserve(kept.size() * a.channels);
        for (size_t f : kept)
            values.insert(values.end(), a.values.begin() + f * a.channels,
                          a.values.begin() + (f + 1) * a.channels);
        a.values = std::move(values);
    }
}

namespace {

/// dp/du and dp/dv of a triangle from its edges and their uv differences. Where the uvs occupy
/// no area (det = 0), Mitsuba 3.9.1 keeps its coordinate_system of the unflipped face normal
/// `n` (measured), which is Frame(n)'s branchless basis.
void tangents_from_uv(Vector3f e1, Vector3f e2, Point2f d1, Point2f d2, Normal3f n, Vector3f &dp_du,
                      Vector3f &dp_dv) {
    float det = d1.x * d2.y - d1.y * d2.x;
    if (det != 0 && std::isfinite(det)) {
        float inv = 1 / det;
        dp_du = (e1 * d2.y - e2 * d1.y) * inv;
        dp_dv = (e2 * d1.x - e1 * d2.x) * inv;
        if (std::isfinite(dp_du.x + dp_du.y + dp_du.z + dp_dv.x + dp_dv.y + dp_dv.z)) return;
    }
    Frame f(n);
    dp_du = f.s, dp_dv = f.t;
}

} // namespace

SurfaceInteraction Mesh::compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                     Point2f uv) const {
    const uint32_t *idx = &m_indices[3 * prim];
    Point3f p0 = m_positions[idx[0]], p1 = m_positions[idx[1]], p2 = m_positions[idx[2]];
    float b1 = uv.x, b2 = uv.y, b0 = 1 - b1 - b2;
    SurfaceInteraction si;
    si.t = t;
    // The barycentric point has pbrt-v4's interpolation error, but Embree's hit distance
    // carries rounding relative to the vertices' magnitude in every axis (a floor at y = 0
    // with |x| = 3 is hit up to ~1e-7 off its plane). So the bound uses the largest vertex
    // coordinate for all axes: still relative, hence scale-invariant.
    si.p = p0 * b0 + p1 * b1 + p2 * b2;
    si.p_error = Vector3f(max_component(max(abs(p0), max(abs(p1), abs(p2)))) * gamma_bound(7));
    const Vector3f e1 = p1 - p0, e2 = p2 - p0;
    const Normal3f n = normalize(cross(e1, e2));
    si.n = m_flip ? -n : n;
    Normal3f ns = si.n;
    if (!m_normals.empty()) {
        Normal3f interp = m_normals[idx[0]] * b0 + m_normals[idx[1]] * b1 + m_normals[idx[2]] * b2;
        float len = norm(interp);
        if (len > 0) ns = m_flip ? -interp / len : interp / len;
    }
    if (!m_uvs.empty()) {
        Point2f t0 = m_uvs[idx[0]], t1 = m_uvs[idx[1]], t2 = m_uvs[idx[2]];
        si.uv = t0 * b0 + t1 * b1 + t2 * b2;
        tangents_from_uv(e1, e2, t1 - t0, t2 - t0, n, si.dp_du, si.dp_dv);
    } else {
        // Mitsuba 3.9.1 without uvs: the barycentric parametrisation, uv = (b1, b2), so the
        // tangents are the edges (measured; anisotropic BSDFs and normal maps follow them).
        si.uv = {b1, b2};
        si.dp_du = e1, si.dp_dv = e2;
    }
    si.sh_frame = Frame::from_tangent(ns, si.dp_du);
    si.prim_index = prim;
    si.prim_uv = uv;
    si.shape = this;
    si.wi = si.to_local(-ray.d);
    return si;
}

PositionSample Mesh::sample_position(Point2f u) const {
    PositionSample ps;
    if (m_area_distr.empty()) return ps;
    float ux = u.x;
    uint32_t prim = m_area_distr.sample(ux);
    Point2f b = warp::square_to_uniform_triangle({ux, u.y});
    const uint32_t *idx = &m_indices[3 * prim];
    Point3f p0 = m_positions[idx[0]], p1 = m_positions[idx[1]], p2 = m_positions[idx[2]];
    ps.p = p0 * (1 - b.x - b.y) + p1 * b.x + p2 * b.y;
    ps.n = normalize(cross(p1 - p0, p2 - p0));
    if (m_flip) ps.n = -ps.n;
    if (!m_uvs.empty())
        ps.uv = m_uvs[idx[0]] * (1 - b.x - b.y) + m_uvs[idx[1]] * b.x + m_uvs[idx[2]] * b.y;
    else
        ps.uv = b;
    ps.pdf = 1.f / m_area;
    return ps;
}

TriangleMesh Mesh::to_mesh() const {
    TriangleMesh m{m_positions, m_indices, m_normals, m_uvs, m_attributes};
    if (m_flip)
        for (size_t f = 0; f < m.indices.size(); f += 3)
            std::swap(m.indices[f + 1], m.indices[f + 2]);
    if (m_flip)
        for (Normal3f &n : m.normals) n = -n;
    return m;
}

Color Mesh::eval_attribute(const std::string &name, const SurfaceInteraction &si,
                           int *channels) const {
    const MeshAttribute *attr = nullptr;
    for (const MeshAttribute &a : m_attributes)
        if (a.name == name) attr = &a;
    if (!attr) {
        std::string names;
        for (const MeshAttribute &a : m_attributes) names += (names.empty() ? "" : ", ") + a.name;
        fail("the {} shape{} has no mesh attribute '{}' ({})", plugin_name(),
             id().empty() ? "" : " '" + id() + "'", name,
             names.empty() ? "it has none" : "it has " + names);
    }
    const int nc = attr->channels;
    if (channels) *channels = nc;
    auto value = [&](size_t i) {
        const float *v = &attr->values[i * nc];
        return nc == 3 ? Color(v[0], v[1], v[2]) : Color(v[0]);
    };
    if (attr->per_face()) return value(si.prim_index);
    const uint32_t *idx = &m_indices[3 * si.prim_index];
    float b1 = si.prim_uv.x, b2 = si.prim_uv.y;
    if (b1 < 0) {
        // Not a ray hit: barycentrics from the areas of the sub-triangles the point forms.
        Point3f p0 = m_positions[idx[0]];
        Vector3f e1 = m_positions[idx[1]] - p0, e2 = m_positions[idx[2]] - p0, d = si.p - p0;
        Vector3f n = cross(e1, e2);
        float inv = 1 / dot(n, n);
        b1 = dot(cross(d, e2), n) * inv, b2 = dot(cross(e1, d), n) * inv;
    }
    return value(idx[0]) * (1 - b1 - b2) + value(idx[1]) * b1 + value(idx[2]) * b2;
}

float Mesh::bytes_per_triangle() const {
    size_t bytes = m_positions.size() * sizeof(Point3f) + m_indices.size() * sizeof(uint32_t) +
                   m_normals.size() * sizeof(Normal3f) + m_uvs.size() * sizeof(Point2f);
    for (const MeshAttribute &a : m_attributes) bytes += a.values.size() * sizeof(float);
    return m_indices.empty() ? 0.f : float(bytes) / float(triangle_count());
}

} // namespace radiant
