// The square [-1,1]^2 in the z=0 plane, facing +Z, as a two-triangle mesh (Mitsuba's
// `rectangle`).
#include "radiant/mesh.h"
#include "radiant/plugin.h"

namespace radiant {

class Rectangle final : public Mesh {
public:
    explicit Rectangle(const Properties &props) : Mesh(props) {
        Transform to_world = props.get_transform("to_world", Transform());
        bool flip = props.get_bool("flip_normals", false);
        TriangleMesh mesh;
        mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
        mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        mesh.indices = {0, 1, 2, 2, 3, 0};
        // Mitsuba's rectangle is analytic and carries +Z through to_world as a normal, so a
        // mirroring to_world keeps it on the side the normal transform gives. Mesh orients
        // triangles by their winding, which a mirror reverses; undo that.
        const Matrix4 &m = to_world.matrix();
        double det = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                     m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                     m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
        set_geometry(std::move(mesh), to_world, flip != (det < 0));
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Rectangle, "rectangle [-1,1]^2 at z=0 facing +Z (two triangles)")
