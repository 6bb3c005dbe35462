// Shape interface. A shape is either a triangle mesh (see mesh.h), which Embree intersects
// itself, or an analytic shape that answers bounds and ray queries per primitive.
#pragma once

#include "radiant/emitter.h"
#include "radiant/interaction.h"
#include "radiant/object.h"
#include "radiant/properties.h"

#include <memory>
#include <string>
#include <vector>

namespace radiant {

class Sensor;

class BSDF;
class Mesh;
class Medium;

struct PositionSample {
    Point3f p;
    Normal3f n;
    Point2f uv;
    /// Density per unit area.
    float pdf = 0;
};

/// Extra per-vertex or per-face data of a mesh file (Mitsuba's mesh attributes): the name
/// starts with "vertex_" or "face_"; `channels` (1 or 3) values per vertex or per triangle.
struct MeshAttribute {
    std::string name;
    int channels = 1;
    std::vector<float> values;
    bool per_face() const { return name.starts_with("face_"); }
};

/// A plain triangle list in world space; what `Shape::to_mesh` hands out.
struct TriangleMesh {
    std::vector<Point3f> positions;
    std::vector<uint32_t> indices;
    std::vector<Normal3f> normals;
    std::vector<Point2f> uvs;
    std::vector<MeshAttribute> attributes;
};

class Shape : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Shape;
    PluginKind kind() const override { return Kind; }

    /// Takes the nested bsdf, emitter and media (named "interior" and "exterior", as in
    /// Mitsuba 3); call from every shape constructor.
    explicit Shape(const Properties &props);

    /// This shape as a triangle mesh handled by Embree, or null for analytic shapes.
    virtual const Mesh *as_mesh() const { return nullptr; }
    /// Number of primitives (Embree user geometry items) of an analytic shape.
    virtual uint32_t primitive_count() const { return 1; }
    virtual BoundingBox bbox() const = 0;
    /// Bounds of primitive `prim` of an analytic shape (Embree's user-geometry bounds), for a
    /// shape of many primitives (`sdfgrid`'s voxels); the whole shape's by default.
    virtual BoundingBox primitive_bbox(uint32_t prim) const { return bbox(); }
    /// Ray test for analytic shapes: returns the hit distance in (ray.tmin, ray.tmax) or Inf.
    virtual float intersect(const Ray &ray, uint32_t prim) const { return Inf; }
    /// Completes a hit at distance `t` (with Embree's barycentrics `uv` for meshes).
    virtual SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                           Point2f uv) const = 0;
    /// Samples a point uniformly by area.
    virtual PositionSample sample_position(Point2f u) const = 0;
    /// Samples a point as seen from `ref`; the default converts `sample_position` to solid angle.
    virtual DirectionSample sample_direction(const SurfaceInteraction &ref, Point2f u) const;
    /// Solid-angle density of `sample_direction`.
    virtual float pdf_direction(const SurfaceInteraction &ref, const DirectionSample &ds) const;
    virtual float surface_area() const = 0;
    /// A triangle mesh of the shape in world space (radiosity meshes from it).
    virtual TriangleMesh to_mesh() const = 0;
    /// Mesh attribute `name` at `si` (the `mesh_attribute` texture reads it): vertex attributes
    /// interpolated, face attributes constant per triangle, one channel as grey. `channels`
    /// receives 1 or 3. Throws when the shape has no attribute of that name.
    virtual Color eval_attribute(const std::string &name, const SurfaceInteraction &si,
                                 int *channels = nullptr) const;

    /// Instancing (Mitsuba's `shapegroup` and `instance`): a group's shapes are built once into
    /// their own BVH, which all its instances share; a group is not itself part of the scene.
    /// A group returns its shapes here; other shapes return null.
    virtual const std::vector<std::shared_ptr<Shape>> *group_shapes() const { return nullptr; }
    /// An instance returns the group it shows (placed by `instance_to_world`); others null.
    /// The scene intersects the group in its own space and hands out hits of the group's
    /// shapes moved to world space.
    virtual const Shape *instanced_group() const { return nullptr; }
    virtual const Transform &instance_to_world() const;

    const BSDF *bsdf() const { return m_bsdf.get(); }
    const Emitter *emitter() const { return m_emitter.get(); }
    Emitter *emitter() { return m_emitter.get(); }
    /// The sensor nested in the shape (`irradiancemeter`), or null.
    const std::shared_ptr<Sensor> &sensor() const { return m_sensor; }
    /// The media inside and outside the shape (null: none, vacuum).
    const Medium *interior_medium() const { return m_interior.get(); }
    const Medium *exterior_medium() const { return m_exterior.get(); }
    /// Gives the shape its default BSDF when the file named none.
    void set_bsdf(std::shared_ptr<BSDF> bsdf) { m_bsdf = std::move(bsdf); }

private:
    std::shared_ptr<BSDF> m_bsdf;
    std::shared_ptr<Emitter> m_emitter;
    std::shared_ptr<Sensor> m_sensor;
    std::shared_ptr<Medium> m_interior, m_exterior;
};

} // namespace radiant
