// Triangle meshes read from files: the common part of the `obj` and `ply` plugins, compiled
// into each.
#pragma once

#include "radiant/mesh.h"

#include <functional>
#include <optional>

namespace radiant {

/// Reads the file at `path` into object space; `face_normals` drops vertex normals and
/// `flip_tex` maps v to 1 - v. Throws radiant::Error with a message naming the file.
using MeshReader =
    std::function<TriangleMesh(const std::string &path, bool face_normals, bool flip_tex)>;

/// A mesh loaded from the file named by the `filename` parameter, with Mitsuba's mesh
/// parameters: `face_normals` (drop vertex normals), `flip_tex_coords` (v -> 1-v),
/// `flip_normals` and `to_world`. Vertex normals and texture coordinates are kept exactly
/// when the file has them; a file without normals gets Mitsuba's angle-weighted vertex
/// normals unless `face_normals` is set. Texture coordinates are never generated.
class MeshFile : public Mesh {
protected:
    /// `flip_tex_default` is the format's default for `flip_tex_coords` in Mitsuba; formats
    /// whose Mitsuba plugin lacks that parameter pass nullopt.
    MeshFile(const Properties &props, std::optional<bool> flip_tex_default, MeshReader reader);
};

} // namespace radiant
