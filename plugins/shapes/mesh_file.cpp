#include "mesh_file.h"

#include <algorithm>
#include <filesystem>

namespace radiant {

namespace {

/// Mitsuba's vertex normals for files that have none: the unit normals of the faces around
/// each vertex, weighted by the face's angle at that vertex (Thürmer and Wüthrich 1998).
/// Degenerate faces add nothing; a vertex only they touch keeps a zero normal (the mesh then
/// shades with the face normal there).
std::vector<Normal3f> angle_weighted_normals(const TriangleMesh &mesh) {
    std::vector<Normal3f> normals(mesh.positions.size(), Normal3f(0, 0, 0));
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
        const uint32_t *idx = &mesh.indices[f];
        if (idx[0] >= normals.size() || idx[1] >= normals.size() || idx[2] >= normals.size())
            continue; // set_geometry reports the bad index
        Point3f v[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};
        Normal3f n = cross(v[1] - v[0], v[2] - v[0]);
        float len = norm(n);
        if (!(len > 0) || !std::isfinite(len)) continue;
        n = n / len;
        for (int i = 0; i < 3; ++i) {
            Vector3f a = v[(i + 1) % 3] - v[i], b = v[(i + 2) % 3] - v[i];
            float la = norm(a), lb = norm(b);
            if (!(la > 0) || !(lb > 0)) continue;
            float angle = std::acos(std::clamp(dot(a, b) / (la * lb), -1.f, 1.f));
            normals[idx[i]] += n * angle;
        }
    }
    for (Normal3f &n : normals) {
        float len = norm(n);
        n = len > 0 ? n / len : Normal3f(0, 0, 0);
    }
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
        for (Point3f &p : mesh.positions) p = to_world.apply_point(p);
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
