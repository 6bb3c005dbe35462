// The cube [-1,1]^3 as a 12-triangle mesh with outward normals (Mitsuba's `cube`). Every face
// has its own four vertices so that each maps onto [0,1]^2 in uv space, laid out as Mitsuba
// lays them out.
#include "radiant/mesh.h"
#include "radiant/plugin.h"

namespace radiant {

namespace {

/// One face: the corner at uv (0,0) and the unit directions in which u and v grow. The
/// outward normal is cross(dv, du).
struct CubeFace {
    Point3f origin;
    Vector3f du, dv;
};

// In Mitsuba's order: -Y, +Y, +X, +Z, -X, -Z.
constexpr CubeFace Faces[6] = {
    {{-1, -1, -1}, {0, 0, 1}, {1, 0, 0}}, {{1, 1, 1}, {-1, 0, 0}, {0, 0, -1}},
    {{1, -1, 1}, {0, 1, 0}, {0, 0, -1}},  {{-1, -1, 1}, {0, 1, 0}, {1, 0, 0}},
    {{-1, -1, -1}, {0, 1, 0}, {0, 0, 1}}, {{-1, 1, -1}, {0, -1, 0}, {1, 0, 0}},
};

TriangleMesh cube_mesh() {
    // Corner order and triangles per face as in Mitsuba, so uvs and prim indices agree.
    constexpr Point2f Corners[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    constexpr uint32_t Triangles[6] = {0, 1, 2, 3, 0, 2};
    TriangleMesh mesh;
    for (const CubeFace &f : Faces) {
        auto base = uint32_t(mesh.positions.size());
        for (Point2f uv : Corners) {
            mesh.positions.push_back(f.origin + f.du * (2 * uv.x) + f.dv * (2 * uv.y));
            mesh.uvs.push_back(uv);
        }
        for (uint32_t i : Triangles) mesh.indices.push_back(base + i);
    }
    return mesh;
}

} // namespace

class Cube final : public Mesh {
public:
    explicit Cube(const Properties &props) : Mesh(props) {
        Transform to_world = props.get_transform("to_world", Transform());
        set_geometry(cube_mesh(), to_world, props.get_bool("flip_normals", false));
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Cube, "cube [-1,1]^3 with outward normals (12 triangles)")
