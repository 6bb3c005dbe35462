// Shared by `shapegroup` and `instance`: the triangle mesh of a set of shapes under a transform.
#pragma once

#include "radiant/shape.h"

namespace radiant {

/// Appends the meshes of `shapes` moved by `to_world` to `out`. A mirroring transform reverses
/// the winding, so the triangles keep facing the side whose normal the transform carries
/// (what ray hits on an instance report).
inline void append_meshes(TriangleMesh &out, const std::vector<std::shared_ptr<Shape>> &shapes,
                          const Transform &to_world) {
    const Matrix4 &m = to_world.matrix();
    double det = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                 m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                 m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
    for (const auto &shape : shapes) {
        TriangleMesh mesh = shape->to_mesh();
        // The merged mesh keeps normals and uvs only if every part has them.
        bool normals = (out.positions.empty() || !out.normals.empty()) && !mesh.normals.empty();
        bool uvs = (out.positions.empty() || !out.uvs.empty()) && !mesh.uvs.empty();
        if (!normals) out.normals.clear();
        if (!uvs) out.uvs.clear();
        auto base = uint32_t(out.positions.size());
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            out.positions.push_back(to_world.apply_point(mesh.positions[i]));
            if (normals) out.normals.push_back(normalize(to_world.apply_normal(mesh.normals[i])));
            if (uvs) out.uvs.push_back(mesh.uvs[i]);
        }
        for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
            uint32_t a = mesh.indices[f], b = mesh.indices[f + 1], c = mesh.indices[f + 2];
            if (det < 0) std::swap(b, c);
            out.indices.insert(out.indices.end(), {base + a, base + b, base + c});
        }
    }
}

/// Surface area of a triangle mesh.
inline float mesh_area(const TriangleMesh &m) {
    double area = 0;
    for (size_t f = 0; f + 2 < m.indices.size(); f += 3) {
        Point3f p0 = m.positions[m.indices[f]];
        area += 0.5 *
                norm(cross(m.positions[m.indices[f + 1]] - p0, m.positions[m.indices[f + 2]] - p0));
    }
    return float(area);
}

} // namespace radiant
