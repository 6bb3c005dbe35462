// Stanford PLY meshes, ASCII or binary (Mitsuba's `ply`), with their extra vertex and face
// properties as mesh attributes; `flip_tex_coords` defaults to false as in Mitsuba.
#include "mesh_file.h"
#include "ply_reader.h"
#include "radiant/plugin.h"

namespace radiant {

class PlyMesh final : public MeshFile {
public:
    explicit PlyMesh(const Properties &props) : MeshFile(props, false, read_ply) {}
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PlyMesh, "Stanford PLY triangle mesh (ASCII or binary)")
