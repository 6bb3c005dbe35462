// Mitsuba's `shapegroup`: shapes kept for instancing. The scene builds them into one BVH of
// their own, which every `instance` that references the group shares; the group itself is not
// drawn. As in Mitsuba, a group holds only shapes, and neither emitters, other groups nor
// instances.
#include "instancing.h"
#include "radiant/plugin.h"

namespace radiant {

class ShapeGroup final : public Shape {
public:
    explicit ShapeGroup(const Properties &props) : Shape(props) {
        if (bsdf() || emitter())
            throw props.error("", "a shapegroup holds only shapes (give each its own <bsdf>)");
        for (auto &obj : props.take_objects(PluginKind::Shape)) {
            auto shape = std::static_pointer_cast<Shape>(obj);
            if (shape->instanced_group() || shape->group_shapes())
                throw props.error("", "nested instancing is not permitted (a shapegroup cannot "
                                      "hold an instance or another shapegroup)");
            if (shape->emitter())
                throw props.error("", "instancing of emitters is not supported (an emitter "
                                      "cannot sit in a shapegroup)");
            BoundingBox b = shape->bbox();
            if (b.valid()) m_bbox.expand(b.lo), m_bbox.expand(b.hi);
            m_shapes.push_back(std::move(shape));
        }
        if (m_shapes.empty()) throw props.error("", "a shapegroup needs at least one shape");
    }

    const std::vector<std::shared_ptr<Shape>> *group_shapes() const override { return &m_shapes; }
    BoundingBox bbox() const override { return m_bbox; }

    SurfaceInteraction compute_surface_interaction(const Ray &, float, uint32_t,
                                                   Point2f) const override {
        fail("a shapegroup is never intersected itself (its instances are)");
    }
    /// Never sampled: groups carry no emitters.
    PositionSample sample_position(Point2f) const override { return {}; }
    float surface_area() const override { return mesh_area(to_mesh()); }
    TriangleMesh to_mesh() const override {
        TriangleMesh mesh;
        append_meshes(mesh, m_shapes, Transform());
        return mesh;
    }

private:
    std::vector<std::shared_ptr<Shape>> m_shapes;
    BoundingBox m_bbox;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ShapeGroup, "shapes kept for instancing (see instance)")
