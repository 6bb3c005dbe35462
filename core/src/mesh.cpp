#include "radiant/mesh.h"
#include "radiant/logging.h"
#include "radiant/warp.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstring>

namespace radiant {

Mesh::Mesh(const Properties &props) : Shape(props) {}

namespace {

/// Faces per block of set_geometry's parallel pass: fixed, so that the area sum (added per
/// block, then over the blocks in order) does not depend on the thread count.
constexpr size_t FaceBlock = 1 << 16;

template <typename F>
void parallel_range(size_t n, size_t grain, F f) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain),
                      [&](const tbb::blocked_range<size_t> &r) { f(r.begin(), r.end()); });
}

/// The smallest index at which `bad(i)` holds, or n.
template <typename F>
size_t first_where(size_t n, F bad) {
    std::atomic<size_t> first = n;
    parallel_range(n, 1 << 16, [&](size_t lo, size_t hi) {
        for (size_t i = lo; i < hi && i < first.load(std::memory_order_relaxed); ++i)
            if (bad(i)) {
                size_t seen = first.load();
                while (i < seen && !first.compare_exchange_weak(seen, i)) {
                }
                return;
            }
    });
    return first;
}

} // namespace

void Mesh::set_geometry(TriangleMesh mesh, const Transform &to_world, bool flip_normals) {
    m_flip = flip_normals;
    const size_t nv = mesh.positions.size();
    // One spare vertex of capacity: Embree shares this buffer and loads 16 bytes at the last
    // vertex (scene.cpp).
    m_positions = {};
    m_positions.reserve(nv + 1);
    m_positions.resize(nv);
    parallel_range(nv, 1 << 16, [&](size_t lo, size_t hi) {
        for (size_t i = lo; i < hi; ++i) m_positions[i] = to_world.apply_point(mesh.positions[i]);
    });
    // A non-finite vertex is a broken file, not a degenerate triangle: refuse it.
    if (size_t i = first_where(nv, [&](size_t i) { return !all_finite(m_positions[i]); }); i < nv)
        fail("vertex {} is not finite ({}, {}, {}) in the mesh's own coordinates", i,
             mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    mesh.positions = {};
    if (!mesh.normals.empty()) {
        if (mesh.normals.size() != nv)
            fail("mesh has {} normals for {} vertices", mesh.normals.size(), nv);
        parallel_range(nv, 1 << 16, [&](size_t lo, size_t hi) {
            for (size_t i = lo; i < hi; ++i) {
                Normal3f n = to_world.apply_normal(mesh.normals[i]);
                float len = norm(n);
                mesh.normals[i] = len > 0 && std::isfinite(len) ? n / len : Normal3f(0, 0, 0);
            }
        });
    }
    m_normals = std::move(mesh.normals);
    if (!mesh.uvs.empty() && mesh.uvs.size() != nv)
        fail("mesh has {} texture coordinates for {} vertices", mesh.uvs.size(), nv);
    m_uvs = std::move(mesh.uvs);
    const size_t faces = mesh.indices.size() / 3;
    for (const MeshAttribute &a : mesh.attributes)
        if ((a.channels != 1 && a.channels != 3) ||
            a.values.size() != size_t(a.channels) * (a.per_face() ? faces : nv))
            fail("mesh attribute '{}' has {} values for {} {} of {} channel(s)", a.name,
                 a.values.size(), a.per_face() ? faces : nv, a.per_face() ? "faces" : "vertices",
                 a.channels);

    // Keep only triangles that can be hit and sampled; Embree and the area table need that.
    const uint32_t *idx = mesh.indices.data();
    if (size_t f = first_where(faces,
                               [&](size_t f) {
                                   return idx[3 * f] >= nv || idx[3 * f + 1] >= nv ||
                                          idx[3 * f + 2] >= nv;
                               });
        f < faces)
        fail("face {} has a vertex index out of range", f);
    auto usable = [](float area) { return area > 0 && std::isfinite(area); };
    struct Block {
        double area = 0;
        size_t dropped = 0;
        BoundingBox box;
    };
    std::vector<Block> blocks((faces + FaceBlock - 1) / FaceBlock);
    tbb::parallel_for(size_t(0), blocks.size(), [&](size_t b) {
        Block &k = blocks[b];
        for (size_t f = b * FaceBlock; f < std::min(faces, (b + 1) * FaceBlock); ++f) {
            float area = triangle_area(idx + 3 * f);
            if (!usable(area)) {
                ++k.dropped;
                continue;
            }
            k.area += area;
            for (int c = 0; c < 3; ++c) k.box.expand(m_positions[idx[3 * f + c]]);
        }
    });
    double total = 0;
    size_t dropped = 0;
    m_bbox = {};
    for (const Block &k : blocks) {
        total += k.area, dropped += k.dropped;
        // A block of degenerate faces only has an empty box (lo = Inf, hi = -Inf).
        if (k.box.valid()) m_bbox.expand(k.box.lo), m_bbox.expand(k.box.hi);
    }
    m_area = float(total);
    m_attributes = std::move(mesh.attributes);
    if (dropped > 0) {
        // Rare: compact the faces (and their attributes) in place, in order.
        warn("mesh: dropped {} triangle(s) with zero area", dropped);
        size_t kept = 0;
        for (size_t f = 0; f < faces; ++f) {
            if (!usable(triangle_area(idx + 3 * f))) continue;
            if (kept != f) {
                std::copy_n(idx + 3 * f, 3, mesh.indices.begin() + 3 * kept);
                for (MeshAttribute &a : m_attributes)
                    if (a.per_face())
                        std::copy_n(a.values.begin() + f * a.channels, a.channels,
                                    a.values.begin() + kept * a.channels);
            }
            ++kept;
        }
        for (MeshAttribute &a : m_attributes)
            if (a.per_face()) a.values.resize(kept * a.channels), a.values.shrink_to_fit();
    }
    // (Also drops indices past the last whole triangle.)
    mesh.indices.resize(3 * (faces - dropped));
    if (dropped > 0) mesh.indices.shrink_to_fit();
    m_indices = std::move(mesh.indices);
    cache_face_frames();
}

float Mesh::triangle_area(const uint32_t *idx) const {
    Point3f p0 = m_positions[idx[0]], p1 = m_positions[idx[1]], p2 = m_positions[idx[2]];
    return 0.5f * norm(cross(p1 - p0, p2 - p0));
}

const DiscreteDistribution &Mesh::area_distribution() const {
    if (m_area_ready.load(std::memory_order_acquire)) return m_area_distr;
    std::call_once(m_area_once, [&] {
        std::vector<float> areas(triangle_count());
        // Isolated: the first call comes from inside a render's tiles, and a thread waiting
        // here must not take another tile that would enter this call_once again.
        tbb::this_task_arena::isolate([&] {
            parallel_range(areas.size(), 1 << 16, [&](size_t lo, size_t hi) {
                for (size_t f = lo; f < hi; ++f) areas[f] = triangle_area(&m_indices[3 * f]);
            });
        });
        m_area_distr = DiscreteDistribution(areas);
        m_area_ready.store(true, std::memory_order_release);
    });
    return m_area_distr;
}

namespace {

/// dp/du and dp/dv of a triangle from its edges and their uv differences. Where the uvs occupy
/// no area (det = 0), Mitsuba 3.9.1 keeps its coordinate_system of the unflipped face normal
/// `n` (measured), which is Frame(n)'s branchless basis.
[[gnu::always_inline]] inline void tangents_from_uv(Vector3f e1, Vector3f e2, Point2f d1,
                                                    Point2f d2, Normal3f n, Vector3f &dp_du,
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

/// dp/du and dp/dv of the triangle at `idx` with edges `e1`, `e2` and normal `n`; `uvs` is
/// null for a mesh without them. Always inlined, as is tangents_from_uv: GCC passes a Vector3f
/// to an out-of-line call in pieces it stores and reloads, a store-forwarding stall that was a
/// quarter of a hit's time (docs/performance.md, plan item 8).
[[gnu::always_inline]] inline void triangle_tangents(const Point2f *uvs, const uint32_t *idx,
                                                     Vector3f e1, Vector3f e2, Normal3f n,
                                                     Vector3f &dp_du, Vector3f &dp_dv) {
    if (uvs) {
        Point2f t0 = uvs[idx[0]], t1 = uvs[idx[1]], t2 = uvs[idx[2]];
        tangents_from_uv(e1, e2, t1 - t0, t2 - t0, n, dp_du, dp_dv);
    } else {
        // Mitsuba 3.9.1 without uvs: the barycentric parametrisation, uv = (b1, b2), so the
        // tangents are the edges (measured; anisotropic BSDFs and normal maps follow them).
        dp_du = e1, dp_dv = e2;
    }
}

} // namespace

void Mesh::cache_face_frames() {
    m_face_frames = {};
    if (!m_normals.empty() || triangle_count() > FaceFrameLimit) return;
    m_face_frames.resize(triangle_count());
    parallel_range(m_face_frames.size(), 1 << 14, [&](size_t lo, size_t hi) {
        for (size_t f = lo; f < hi; ++f) {
            const uint32_t *idx = &m_indices[3 * f];
            const Point3f p0 = m_positions[idx[0]];
            const Vector3f e1 = m_positions[idx[1]] - p0, e2 = m_positions[idx[2]] - p0;
            // The same operations as compute_surface_interaction's, so the same bits.
            const Normal3f n = normalize(cross(e1, e2));
            Vector3f dp_du, dp_dv;
            triangle_tangents(m_uvs.empty() ? nullptr : m_uvs.data(), idx, e1, e2, n, dp_du, dp_dv);
            const Frame frame = Frame::from_tangent(m_flip ? -n : n, dp_du);
            // A hit rebuilds t as cross(n, s), which is from_tangent's t unless it fell back;
            // compared bit for bit, since a zero's sign would differ.
            const Vector3f t = cross(frame.n, frame.s);
            const bool fallback = std::memcmp(&t, &frame.t, sizeof t) != 0;
            m_face_frames[f] = {n, fallback ? Vector3f() : frame.s};
        }
    });
}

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
    const FaceFrame *cached = m_face_frames.empty() ? nullptr : &m_face_frames[prim];
    const Normal3f n = cached ? cached->n : normalize(cross(e1, e2));
    si.n = m_flip ? -n : n;
    si.uv = m_uvs.empty() ? Point2f(b1, b2)
                          : m_uvs[idx[0]] * b0 + m_uvs[idx[1]] * b1 + m_uvs[idx[2]] * b2;
    triangle_tangents(m_uvs.empty() ? nullptr : m_uvs.data(), idx, e1, e2, n, si.dp_du, si.dp_dv);
    if (cached) {
        const Vector3f s = cached->s;
        si.sh_frame =
            s.x == 0 && s.y == 0 && s.z == 0 ? Frame(si.n) : Frame(s, cross(si.n, s), si.n);
    } else {
        Normal3f ns = si.n;
        if (!m_normals.empty()) {
            Normal3f interp =
                m_normals[idx[0]] * b0 + m_normals[idx[1]] * b1 + m_normals[idx[2]] * b2;
            float len = norm(interp);
            if (len > 0) ns = m_flip ? -interp / len : interp / len;
        }
        si.sh_frame = Frame::from_tangent(ns, si.dp_du);
    }
    si.prim_index = prim;
    si.prim_uv = uv;
    si.shape = this;
    si.wi = si.to_local(-ray.d);
    return si;
}

PositionSample Mesh::sample_position(Point2f u) const {
    PositionSample ps;
    if (!(m_area > 0)) return ps;
    float ux = u.x;
    uint32_t prim = area_distribution().sample(ux);
    Point2f b = warp::square_to_uniform_triangle({ux, u.y});
    const uint32_t *idx = &m_indices[3 * prim];
    Point3f p0 = m_positions[idx[0]], p1 = m_positions[idx[1]], p2 = m_positions[idx[2]];
    ps.p = p0 * (1 - b.x - b.y) + p1 * b.x + p2 * b.y;
    ps.n = m_face_frames.empty() ? normalize(cross(p1 - p0, p2 - p0)) : m_face_frames[prim].n;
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
                   m_normals.size() * sizeof(Normal3f) + m_uvs.size() * sizeof(Point2f) +
                   m_face_frames.size() * sizeof(FaceFrame);
    for (const MeshAttribute &a : m_attributes) bytes += a.values.size() * sizeof(float);
    return m_indices.empty() ? 0.f : float(bytes) / float(triangle_count());
}

} // namespace radiant
