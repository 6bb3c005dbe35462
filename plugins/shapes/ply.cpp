// Stanford PLY meshes, ASCII or binary (Mitsuba's `ply`), with their extra vertex and face
// properties as mesh attributes; `flip_tex_coords` defaults to false as in Mitsuba.
#include "mesh_file.h"
#include "ply_reader.h"
#include "radiant/plugin.h"

namespace radiant {

class PlyMesh final : public MeshFile {
public:
    explicit PlyMesh(const Properties &props) : MeshFile(props, false, read_ply) {}

#ifdef RADIANT_TEST_ROTATE_TANGENT
    /// Built only into the test plugin `ply_tangent90`: the tangent frame turned by 90 degrees
    /// about the normal (dp/du -> dp/dv, dp/dv -> -dp/du), a deliberate error that the
    /// reference tests of scenes depending on the frame must reject.
    SurfaceInteraction compute_surface_interaction(const Ray &ray, float t, uint32_t prim,
                                                   Point2f uv) const override {
        SurfaceInteraction si = Mesh::compute_surface_interaction(ray, t, prim, uv);
        const Vector3f dp_du = si.dp_du;
        si.dp_du = si.dp_dv, si.dp_dv = -dp_du;
        si.sh_frame = Frame(si.sh_frame.t, -si.sh_frame.s, si.sh_frame.n);
        si.wi = si.to_local(-ray.d);
        return si;
    }
#endif
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PlyMesh, "Stanford PLY triangle mesh (ASCII or binary)")
