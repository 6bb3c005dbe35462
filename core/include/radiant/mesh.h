// Triangle-mesh shape. Mesh-file plugins (obj, ply) and meshed primitives (rectangle, cube)
// fill one in world space; Embree intersects it directly.
#pragma once

#include "radiant/discrete.h"
#include "radiant/shape.h"

#include <atomic>
#include <mutex>

namespace radiant {

class Mesh : public Shape {
public:
    explicit Mesh(const Properties &props);

    const Mesh *as_mesh() const override { return this; }
    BoundingBox bbox() const override { return m_bbox; }
    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f uv) const override;
    PositionSample sample_position(Point2f u) const override;
    float surface_area() const override { return m_area; }
    TriangleMesh to_mesh() const override;
    Color eval_attribute(const std::string &name, const SurfaceInteraction &si,
                         int *channels = nullptr) const override;

    uint32_t triangle_count() const { return uint32_t(m_indices.size() / 3); }
    const std::vector<Point3f> &positions() const { return m_positions; }
    const std::vector<uint32_t> &indices() const { return m_indices; }
    bool has_normals() const { return !m_normals.empty(); }
    bool has_uvs() const { return !m_uvs.empty(); }
    const std::vector<MeshAttribute> &attributes() const { return m_attributes; }
    /// Memory the geometry takes, per triangle (normals, UVs and attributes only count when
    /// present; so do the face frames, below).
    float bytes_per_triangle() const;
    /// The most triangles a mesh may have for its face frames (below) to be kept: 24 MiB.
    static constexpr uint32_t FaceFrameLimit = 1u << 20;

protected:
    /// Takes object-space geometry and moves it to world space with `to_world`. Throws on a
    /// non-finite vertex; drops (with one warning) triangles of zero area. Normals and UVs may be
    /// empty; `flip_normals` reverses the orientation. Face attributes follow the triangles kept.
    void set_geometry(TriangleMesh mesh, const Transform &to_world, bool flip_normals);

private:
    /// A mesh without vertex normals shades each triangle with a frame of its own: kept per
    /// triangle up to FaceFrameLimit triangles, it saves each hit and each area sample the
    /// square roots and divisions of a normal and a frame (a third of a hit's cost).
    struct FaceFrame {
        /// The geometric normal before flip_normals.
        Normal3f n;
        /// The shading frame's first axis; zero where the frame is Frame(n)'s fallback.
        Vector3f s;
    };
    /// Fills m_face_frames where the mesh qualifies (set_geometry calls it last).
    void cache_face_frames();
    /// The area of the triangle whose vertex indices start at `idx`.
    float triangle_area(const uint32_t *idx) const;
    /// The table that picks triangles by area, built on first use: only meshes that are
    /// sampled (emitters, sensors, subsurface boundaries) pay its memory.
    const DiscreteDistribution &area_distribution() const;

    /// World-space vertices, with capacity for one more (Embree reads past the last).
    std::vector<Point3f> m_positions;
    std::vector<uint32_t> m_indices;
    std::vector<Normal3f> m_normals;
    std::vector<Point2f> m_uvs;
    /// Only meshes whose file has extra properties have any.
    std::vector<MeshAttribute> m_attributes;
    std::vector<FaceFrame> m_face_frames;
    mutable std::once_flag m_area_once;
    /// Set once the table exists: every light sample checks it, and std::call_once costs a
    /// pthread_once call and four thread-local accesses each time.
    mutable std::atomic<bool> m_area_ready{false};
    mutable DiscreteDistribution m_area_distr;
    BoundingBox m_bbox;
    float m_area = 0;
    bool m_flip = false;
};

} // namespace radiant
