// Stanford PLY meshes, ASCII or binary (Mitsuba's `ply`); `flip_tex_coords` defaults to
// false as in Mitsuba.
#include "mesh_file.h"
#include "radiant/plugin.h"

namespace radiant {

class PlyMesh final : public MeshFile {
public:
    explicit PlyMesh(const Properties &props) : MeshFile(props, false) {}
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PlyMesh, "Stanford PLY triangle mesh (ASCII or binary)")
