// Stanford PLY files, read without Assimp so that the file's vertex order and its extra vertex
// and face properties (Mitsuba 3's mesh attributes) survive.
#pragma once

#include "radiant/shape.h"

#include <string>

namespace radiant {

/// Reads an ASCII or binary (little or big endian) PLY file in object space. Vertex normals
/// (nx, ny, nz) and uvs (u, v / texture_u, texture_v / s, t) are kept when present, polygons
/// are split into fans, and other scalar properties become attributes as in Mitsuba 3: r, g, b
/// (or red, green, blue) are "vertex_color" / "face_color", and runs of properties
/// `name_x, name_y, name_z` (or _r _g _b, _0 _1 _2, _1 _2 _3, or a single one) are
/// "vertex_name" ("vertex_name_color" for _r _g _b). Values are kept as stored, integers too.
TriangleMesh read_ply(const std::string &path, bool face_normals, bool flip_tex);

} // namespace radiant
