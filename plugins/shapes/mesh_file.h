// Triangle meshes read from files through Assimp; the common part of the `obj` and `ply`
// plugins, compiled into each.
#pragma once

#include "radiant/mesh.h"

namespace radiant {

/// A mesh loaded from the file named by the `filename` parameter, with Mitsuba's mesh
/// parameters: `face_normals` (drop the file's vertex normals), `flip_tex_coords` (v -> 1-v),
/// `flip_normals` and `to_world`. All meshes of the file are merged into one. Vertex normals
/// and texture coordinates are kept exactly when the file has them; none are generated.
class MeshFile : public Mesh {
protected:
    /// `flip_tex_default` is the format's default for `flip_tex_coords` in Mitsuba.
    MeshFile(const Properties &props, bool flip_tex_default);
};

} // namespace radiant
