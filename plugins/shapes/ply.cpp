// Stanford PLY meshes, ASCII or binary (Mitsuba's `ply`), with their extra vertex and face
// properties as mesh attributes; `flip_tex_coords` defaults to false as in Mitsuba.
#include "mesh_file.h"
#include "ply_reader.h"
#include "radiant/plugin.h"
#include "tangent90.h"

namespace radiant {

class PlyMesh final : public MeshFile {
public:
    explicit PlyMesh(const Properties &props) : MeshFile(props, false, read_ply) {}

#ifdef RADIANT_TEST_ROTATE_TANGENT
    /// The tangent frame turned by 90 degrees (tangent90.h), a deliberate error.
    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f uv) const override {
        SurfaceInteraction si = Mesh::compute_surface_interaction(ray, t, prim, uv);
        rotate_tangent_90(si, ray);
        return si;
    }
#endif
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PlyMesh, "Stanford PLY triangle mesh (ASCII or binary)")
