// Meshing the scene into element trees, and finding the element under a ray hit.
#include "mesher.h"

#include "radiant/bsdf.h"
#include "radiant/logging.h"
#include "radiant/mesh.h"
#include "radiant/scene.h"

#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace radiant::radiosity {

float Element::longest_edge() const {
    return std::sqrt(std::max(
        {squared_norm(p[1] - p[0]), squared_norm(p[2] - p[1]), squared_norm(p[0] - p[2])}));
}

namespace {

Element make_element(Point3f a, Point3f b, Point3f c, uint32_t source, uint8_t level) {
    Element e;
    e.p[0] = a, e.p[1] = b, e.p[2] = c;
    Vector3f n = cross(b - a, c - a);
    e.area = 0.5f * norm(n);
    e.n = e.area > 0 ? n / (2 * e.area) : Vector3f(0, 0, 1);
    e.source = source, e.level = level;
    return e;
}

/// Barycentrics (of p[1], p[2]) of the projection of `x` onto triangle p, clamped inside it.
void barycentrics(const Point3f p[3], Point3f x, float &b1, float &b2) {
    Vector3f e1 = p[1] - p[0], e2 = p[2] - p[0], d = x - p[0];
    float a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2);
    float r1 = dot(d, e1), r2 = dot(d, e2), det = a11 * a22 - a12 * a12;
    b1 = det > 0 ? (a22 * r1 - a12 * r2) / det : 0;
    b2 = det > 0 ? (a11 * r2 - a12 * r1) / det : 0;
    b1 = std::clamp(b1, 0.f, 1.f), b2 = std::clamp(b2, 0.f, 1.f);
    if (b1 + b2 > 1) {
        float s = b1 + b2;
        b1 /= s, b2 /= s;
    }
}

} // namespace

PatchMesh::PatchMesh(const Scene &scene, float max_edge) : m_scene(&scene) {
    const BoundingBox &bb = scene.bbox();
    m_diagonal = norm(bb.hi - bb.lo);
    m_max_edge = max_edge * m_diagonal;
    const auto &shapes = scene.shapes();
    for (uint32_t s = 0; s < shapes.size(); ++s) {
        TriangleMesh tm = shapes[s]->to_mesh();
        m_shape_first.push_back(uint32_t(m_sources.size()));
        for (uint32_t f = 0; f + 2 < tm.indices.size(); f += 3) {
            SourceTriangle src{shapes[s].get(), s, f / 3, uint32_t(m_elems.size())};
            uint32_t idx[3] = {tm.indices[f], tm.indices[f + 1], tm.indices[f + 2]};
            // Surfaces reflect and emit on the side of their shading normal: where a mesh has
            // vertex normals against its winding (some OBJ files), they decide.
            if (!tm.normals.empty()) {
                Vector3f ns = tm.normals[idx[0]] + tm.normals[idx[1]] + tm.normals[idx[2]];
                Point3f a = tm.positions[idx[0]], b = tm.positions[idx[1]],
                        c = tm.positions[idx[2]];
                if (dot(ns, cross(b - a, c - a)) < 0) std::swap(idx[1], idx[2]);
            }
            Element e = make_element(tm.positions[idx[0]], tm.positions[idx[1]],
                                     tm.positions[idx[2]], uint32_t(m_sources.size()), 0);
            // A triangle too thin for float area stays (so that hits' primitive indices keep
            // pointing at their triangles) but neither reflects nor emits.
            m_sources.push_back(src);
            m_elems.push_back(e);
            if (e.area > 0) evaluate(m_elems.back());
        }
        m_shape_count.push_back(uint32_t(m_sources.size()) - m_shape_first.back());
    }
}

/// Reflectance and emission at the element's centroid, from the surface interaction a short
/// ray onto it finds (textures need its uv and frame).
void PatchMesh::evaluate(Element &el) {
    const SourceTriangle &src = m_sources[el.source];
    Point3f c = el.centroid();
    float h = 1e-4f * m_diagonal;
    SurfaceInteraction si = m_scene->ray_intersect(Ray(c + el.n * h, -el.n, 0, 2 * h));
    if (!si.is_valid() || si.shape != src.shape) {
        si = SurfaceInteraction();
        si.p = c, si.n = el.n, si.sh_frame = Frame(el.n), si.shape = src.shape, si.t = h;
    }
    si.wi = Vector3f(0, 0, 1);
    if (const Emitter *em = src.shape->emitter()) el.emit = em->eval(si) * Pi;
    const BSDF *bsdf = src.shape->bsdf();
    el.rho = Color();
    if (!bsdf) return;
    // The albedo at normal incidence; exact with one sample for a diffuse BSDF, averaged
    // over 16 stratified samples for the others.
    const int n = bsdf->flags() == DiffuseReflection ? 1 : 4;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            auto [bs, w] = bsdf->sample({}, si, (i * n + j + 0.5f) / (n * n),
                                        {(i + 0.5f) / n, (j + 0.5f) / n});
            if (bs.wo.z > 0 && w.is_finite()) el.rho += w;
        }
    el.rho = el.rho / float(n * n);
    static std::set<const BSDF *> warned, warned_back;
    // Patches are one-sided: a BSDF that also reflects light arriving at its back (twosided)
    // is shown black there.
    SurfaceInteraction back = si;
    back.wi = Vector3f(0, 0, -1);
    auto [bb, wb] = bsdf->sample({}, back, 0.5f, {0.5f, 0.5f});
    if (!wb.is_black() && bb.wo.z < 0 && warned_back.insert(bsdf).second)
        warn("radiosity: BSDF '{}' reflects on its back side too; radiosity patches are "
             "one-sided, so that side is black",
             bsdf->plugin_name());
    if (bsdf->flags() != DiffuseReflection) {
        if (warned.insert(bsdf).second)
            warn("radiosity: BSDF '{}'{} is not diffuse; its albedo at normal incidence ({:.3f}, "
                 "{:.3f}, {:.3f}) is used as a diffuse reflectance",
                 bsdf->plugin_name(), bsdf->id().empty() ? "" : " (id '" + bsdf->id() + "')",
                 el.rho.r, el.rho.g, el.rho.b);
    }
}

void PatchMesh::subdivide(uint32_t e) {
    if (!m_elems[e].is_leaf()) return;
    Element par = m_elems[e];
    Point3f m01 = (par.p[0] + par.p[1]) * 0.5f, m12 = (par.p[1] + par.p[2]) * 0.5f,
            m20 = (par.p[2] + par.p[0]) * 0.5f;
    uint8_t l = par.level + 1;
    m_elems[e].child = uint32_t(m_elems.size());
    // The order locate() assumes: corners 0, 1, 2, then the inverted centre.
    for (Element c : {make_element(par.p[0], m01, m20, par.source, l),
                      make_element(m01, par.p[1], m12, par.source, l),
                      make_element(m20, m12, par.p[2], par.source, l),
                      make_element(m12, m20, m01, par.source, l)}) {
        c.B = par.B;
        m_elems.push_back(c);
        evaluate(m_elems.back());
    }
}

void PatchMesh::subdivide_uniformly() {
    for (uint32_t e = 0; e < m_elems.size(); ++e)
        if (m_elems[e].is_leaf() && can_subdivide(e)) subdivide(e);
}

std::vector<uint32_t> PatchMesh::leaves() const {
    std::vector<uint32_t> out;
    for (uint32_t e = 0; e < m_elems.size(); ++e)
        if (m_elems[e].is_leaf()) out.push_back(e);
    return out;
}

uint32_t PatchMesh::locate(const SurfaceInteraction &si, float &b1, float &b2) const {
    uint32_t shape = 0;
    while (shape < m_shape_first.size() &&
           (m_shape_count[shape] == 0 || m_sources[m_shape_first[shape]].shape != si.shape))
        ++shape;
    if (shape == m_shape_first.size()) return NoChild;
    uint32_t src = m_shape_first[shape];
    if (si.shape->as_mesh()) {
        src += std::min(si.prim_index, m_shape_count[shape] - 1);
    } else {
        // Analytic shapes: the tessellation triangle nearest to the hit.
        float best = Inf;
        for (uint32_t s = m_shape_first[shape]; s < m_shape_first[shape] + m_shape_count[shape];
             ++s) {
            const Element &r = m_elems[m_sources[s].root];
            float u, v;
            barycentrics(r.p, si.p, u, v);
            float d = squared_norm(r.p[0] + (r.p[1] - r.p[0]) * u + (r.p[2] - r.p[0]) * v - si.p);
            if (d < best) best = d, src = s;
        }
    }
    uint32_t e = m_sources[src].root;
    barycentrics(m_elems[e].p, si.p, b1, b2);
    while (!m_elems[e].is_leaf()) {
        uint32_t c = m_elems[e].child;
        if (b1 >= 0.5f)
            e = c + 1, b1 = 2 * b1 - 1, b2 = 2 * b2;
        else if (b2 >= 0.5f)
            e = c + 2, b1 = 2 * b1, b2 = 2 * b2 - 1;
        else if (b1 + b2 <= 0.5f)
            e = c, b1 = 2 * b1, b2 = 2 * b2;
        else
            e = c + 3, b1 = 1 - 2 * b1, b2 = 1 - 2 * b2;
    }
    return e;
}

void PatchMesh::pull() {
    // Children come after their parents, so a reverse sweep sees every child first.
    for (size_t i = m_elems.size(); i-- > 0;) {
        Element &e = m_elems[i];
        if (e.is_leaf()) continue;
        Color sum;
        for (uint32_t k = 0; k < 4; ++k) sum += m_elems[e.child + k].B * m_elems[e.child + k].area;
        e.B = sum / e.area;
    }
}

void PatchMesh::interpolate_vertices() {
    // Vertices of one shape and orientation meet where their positions agree to 1e-5 of the
    // scene's size.
    float q = 1e-5f * m_diagonal;
    using Key = std::array<int64_t, 7>;
    std::map<Key, std::pair<Color, float>> acc;
    auto key = [&](const Element &e, int k) {
        Point3f p = e.p[k];
        return Key{int64_t(m_sources[e.source].shape_index),
                   std::llround(p.x / q),
                   std::llround(p.y / q),
                   std::llround(p.z / q),
                   std::lround(e.n.x * 4),
                   std::lround(e.n.y * 4),
                   std::lround(e.n.z * 4)};
    };
    std::vector<uint32_t> leaf = leaves();
    for (uint32_t l : leaf)
        for (int k = 0; k < 3; ++k) {
            auto &[sum, w] = acc[key(m_elems[l], k)];
            sum += (m_elems[l].B - m_elems[l].emit) * m_elems[l].area, w += m_elems[l].area;
        }
    m_corner.assign(m_elems.size() * 3, Color());
    for (uint32_t l : leaf)
        for (int k = 0; k < 3; ++k) {
            auto &[sum, w] = acc[key(m_elems[l], k)];
            m_corner[3 * l + k] = w > 0 ? sum / w : Color();
        }
}

Color PatchMesh::reflected(uint32_t e, float b1, float b2) const {
    if (m_corner.size() < 3 * (e + 1)) return m_elems[e].B - m_elems[e].emit;
    const Color *c = &m_corner[3 * e];
    return c[0] * (1 - b1 - b2) + c[1] * b1 + c[2] * b2;
}

} // namespace radiant::radiosity
