// The radiosity mesh: every triangle of every shape (Shape::to_mesh) is the root of a quadtree
// of elements made by midpoint subdivision. Progressive refinement subdivides every tree
// uniformly to the patch size; hierarchical radiosity subdivides on demand down to it. Each
// element keeps its source triangle, so a ray hit finds its element by barycentric descent.
#pragma once

#include "radiant/color.h"
#include "radiant/interaction.h"

#include <array>
#include <cstdint>
#include <vector>

namespace radiant {
class Scene;
class Shape;
} // namespace radiant

namespace radiant::radiosity {

constexpr uint32_t NoChild = UINT32_MAX;

struct Element {
    Point3f p[3];
    Normal3f n;
    float area = 0;
    /// Reflectance (diffuse albedo) and emitted radiosity (pi * radiance), at the centroid.
    Color rho, emit;
    /// Radiosity of the current solution (emission included); `gathered` is the radiosity
    /// arriving through this element's links in one gathering sweep.
    Color B, gathered;
    /// First of four consecutive children, or NoChild for a leaf.
    uint32_t child = NoChild;
    uint32_t source = 0;
    uint8_t level = 0;

    bool is_leaf() const { return child == NoChild; }
    Point3f centroid() const { return (p[0] + p[1] + p[2]) * (1.f / 3); }
    float longest_edge() const;
};

/// A triangle of the scene: the root of one element tree.
struct SourceTriangle {
    const Shape *shape = nullptr;
    uint32_t shape_index = 0, prim = 0;
    uint32_t root = 0;
};

class PatchMesh {
public:
    /// Meshes every shape of the scene; an element stops being subdivided once its longest
    /// edge is at most `max_edge` times the scene's bounding-box diagonal. Non-diffuse BSDFs
    /// contribute their albedo at normal incidence (one warning per BSDF).
    PatchMesh(const Scene &scene, float max_edge);

    /// Splits a leaf into its four children (evaluating their reflectance and emission).
    void subdivide(uint32_t e);
    /// Subdivides every tree until all leaves have the patch size.
    void subdivide_uniformly();
    /// Whether an element may be subdivided further.
    bool can_subdivide(uint32_t e) const {
        return m_elems[e].area > 0 && m_elems[e].longest_edge() > m_max_edge;
    }

    /// The leaf under a surface point of a ray hit, with barycentrics inside that leaf.
    uint32_t locate(const SurfaceInteraction &si, float &b1, float &b2) const;
    /// Area-weighted radiosity from the leaves up through the trees (for the coarse links).
    void pull();
    /// Smooth display: averages the reflected radiosity (B - emit) of the leaves meeting at
    /// each vertex of the same shape and keeps three corner values per leaf.
    void interpolate_vertices();
    /// Reflected radiosity at barycentrics (b1, b2) of leaf `e`, interpolated over its corners.
    Color reflected(uint32_t e, float b1, float b2) const;

    std::vector<Element> &elements() { return m_elems; }
    const std::vector<Element> &elements() const { return m_elems; }
    const std::vector<SourceTriangle> &sources() const { return m_sources; }
    std::vector<uint32_t> leaves() const;
    /// The patch size as an absolute length.
    float max_edge() const { return m_max_edge; }
    float scene_diagonal() const { return m_diagonal; }

private:
    void evaluate(Element &el);

    const Scene *m_scene;

    std::vector<Element> m_elems;
    std::vector<SourceTriangle> m_sources;
    /// Per shape: its first source triangle and how many it has.
    std::vector<uint32_t> m_shape_first, m_shape_count;
    std::vector<Color> m_corner;
    float m_max_edge = 0, m_diagonal = 0;
};

} // namespace radiant::radiosity
