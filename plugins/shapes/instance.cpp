// Mitsuba's `instance`: a referenced `shapegroup` placed by `to_world`. Embree traces the
// group's shared BVH under this transform, so a thousand instances of a mesh cost one mesh
// plus a small record each; hits report the group's shape (its BSDF) moved to world space.
#include "instancing.h"
#include "radiant/plugin.h"

namespace radiant {

class Instance final : public Shape {
public:
    explicit Instance(const Properties &props) : Shape(props) {
        if (bsdf() || emitter())
            throw props.error("", "an instance takes no <bsdf> or <emitter>; its shapegroup's "
                                  "shapes carry their own BSDFs");
        m_to_world = props.get_transform("to_world", Transform());
        for (auto &obj : props.take_objects(PluginKind::Shape)) {
            if (m_group) throw props.error("", "an instance references exactly one shapegroup");
            m_group = std::static_pointer_cast<Shape>(obj);
            if (!m_group->group_shapes())
                throw props.error("", fmt::format("an instance references a shapegroup, not a "
                                                  "'{}' shape",
                                                  m_group->plugin_name()));
        }
        if (!m_group) throw props.error("", "an instance needs a shapegroup: <ref id=\"...\"/>");
        // The box of the group's box corners under to_world.
        BoundingBox g = m_group->bbox();
        if (g.valid())
            for (int i = 0; i < 8; ++i)
                m_bbox.expand(m_to_world.apply_point(
                    {i & 1 ? g.hi.x : g.lo.x, i & 2 ? g.hi.y : g.lo.y, i & 4 ? g.hi.z : g.lo.z}));
    }

    const Shape *instanced_group() const override { return m_group.get(); }
    const Transform &instance_to_world() const override { return m_to_world; }
    BoundingBox bbox() const override { return m_bbox; }

    SurfaceInteraction compute_surface_interaction(const Ray &, float, uint32_t,
                                                   Point2f) const override {
        fail("an instance's hits are completed by the scene, through its shapegroup");
    }
    /// Never sampled: instances carry no emitters.
    PositionSample sample_position(Point2f) const override { return {}; }
    float surface_area() const override { return mesh_area(to_mesh()); }
    TriangleMesh to_mesh() const override {
        TriangleMesh mesh;
        append_meshes(mesh, *m_group->group_shapes(), m_to_world);
        return mesh;
    }

private:
    std::shared_ptr<Shape> m_group;
    Transform m_to_world;
    BoundingBox m_bbox;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Instance, "a shapegroup placed by to_world (Embree instancing)")
