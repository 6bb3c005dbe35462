// Wavefront OBJ meshes (Mitsuba's `obj`). OBJ puts the texture origin at the bottom left, so
// `flip_tex_coords` defaults to true as in Mitsuba.
#include "mesh_file.h"
#include "radiant/plugin.h"

namespace radiant {

class ObjMesh final : public MeshFile {
public:
    explicit ObjMesh(const Properties &props) : MeshFile(props, true) {}
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ObjMesh, "Wavefront OBJ triangle mesh")
