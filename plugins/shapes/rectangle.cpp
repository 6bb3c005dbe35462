// The square [-1,1]^2 in the z=0 plane, facing +Z, as a two-triangle mesh (Mitsuba's
// `rectangle`). Vertices and triangles are laid out as Mitsuba 3 lays them out, so that uvs
// and primitive indices agree.
#include "radiant/mesh.h"
#include "radiant/plugin.h"

namespace radiant {

class Rectangle final : public Mesh {
public:
    explicit Rectangle(const Properties &props) : Mesh(props) {
        Transform to_world = props.get_transform("to_world", Transform());
        TriangleMesh mesh;
        mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}};
        mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
        mesh.indices = {1, 2, 0, 1, 3, 2};
        set_geometry(std::move(mesh), to_world, props.get_bool("flip_normals", false));
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Rectangle, "rectangle [-1,1]^2 at z=0 facing +Z (two triangles)")
