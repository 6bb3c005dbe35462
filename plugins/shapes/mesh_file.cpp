#include "mesh_file.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <filesystem>

namespace radiant {

namespace {

/// Mitsuba's vertex normals for files that have none: the unit normals of the faces around
/// each vertex, weighted by the face's angle at that vertex (Thürmer and Wüthrich 1998).
/// Degenerate faces add nothing; a vertex only they touch keeps a zero normal (the mesh then
/// shades with the face normal there). Each vertex sums its faces in face order, as one thread
/// would: every thread takes a range of vertices and scans all faces for its own corners (the
/// scan costs little beside the arithmetic), so the bits do not depend on the thread count.
std::vector<Normal3f> angle_weighted_normals(const TriangleMesh &mesh) {
    const size_t nv = mesh.positions.size(), corners = mesh.indices.size() / 3 * 3;
    std::vector<Normal3f> normals(nv, Normal3f(0, 0, 0));
    const size_t ranges = size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    tbb::parallel_for(size_t(0), ranges, [&](size_t r) {
        const size_t lo = nv * r / ranges, hi = nv * (r + 1) / ranges;
        auto mine = [&](uint32_t i) { return i >= lo && i < hi; };
        for (size_t f = 0; f < corners; f += 3) {
            const uint32_t *idx = &mesh.indices[f];
            if (!mine(idx[0]) && !mine(idx[1]) && !mine(idx[2])) continue;
            if (idx[0] >= nv || idx[1] >= nv || idx[2] >= nv)
                continue; // set_geometry reports the bad index
            Point3f v[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};
            Normal3f n = cross(v[1] - v[0], v[2] - v[0]);
            float len = norm(n);
            if (!(len > 0) || !std::isfinite(len)) continue;
            n = n / len;
            for (int i = 0; i < 3; ++i) {
                if (!mine(idx[i])) continue;
                Vector3f a = v[(i + 1) % 3] - v[i], b = v[(i + 2) % 3] - v[i];
                float la = norm(a), lb = norm(b);
                if (!(la > 0) || !(lb > 0)) continue;
                float angle = std::acos(std::clamp(dot(a, b) / (la * lb), -1.f, 1.f));
                normals[idx[i]] += n * angle;
            }
        }
        for (size_t i = lo; i < hi; ++i) {
            float len = norm(normals[i]);
            normals[i] = len > 0 ? normals[i] / len : Normal3f(0, 0, 0);
        }
    });
    return normals;
}

} // namespace

MeshFile::MeshFile(const Properties &props, std::optional<bool> flip_tex_default, MeshReader reader)
    : Mesh(props) {
    std::string path = props.get_string("filename");
    bool face_normals = props.get_bool("face_normals", false);
    bool flip_tex = flip_tex_default && props.get_bool("flip_tex_coords", *flip_tex_default);
    Transform to_world = props.get_transform("to_world", Transform());
    bool flip_normals = props.get_bool("flip_normals", false);
    if (std::filesystem::is_directory(path))
        throw props.error("filename", fmt::format("'{}' is a folder, not a mesh file", path));
    TriangleMesh mesh;
    try {
        mesh = reader(path, face_normals, flip_tex);
    } catch (const Error &e) {
        throw props.error("filename", e.message());
    }
    // (A non-finite vertex is left to set_geometry, which reports it in the file's coordinates.)
    bool finite = std::all_of(mesh.positions.begin(), mesh.positions.end(),
                              [](Point3f p) { return all_finite(p); });
    if (!face_normals && mesh.normals.empty() && finite) {
        // Mitsuba computes them after to_world (angles change under non-uniform scales).
        tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.positions.size(), 1 << 16),
                          [&](const tbb::blocked_range<size_t> &r) {
                              for (size_t i = r.begin(); i != r.end(); ++i)
                                  mesh.positions[i] = to_world.apply_point(mesh.positions[i]);
                          });
        mesh.normals = angle_weighted_normals(mesh);
        to_world = Transform();
    }
    try {
        set_geometry(std::move(mesh), to_world, flip_normals);
    } catch (const Error &e) {
        throw props.error("filename", fmt::format("mesh '{}': {}", path, e.message()));
    }
}

} // namespace radiant
