#include "mesh_file.h"

#include <filesystem>

namespace radiant {

MeshFile::MeshFile(const Properties &props, bool flip_tex_default, MeshReader reader)
    : Mesh(props) {
    std::string path = props.get_string("filename");
    bool face_normals = props.get_bool("face_normals", false);
    bool flip_tex = props.get_bool("flip_tex_coords", flip_tex_default);
    Transform to_world = props.get_transform("to_world", Transform());
    bool flip_normals = props.get_bool("flip_normals", false);
    if (std::filesystem::is_directory(path))
        throw props.error("filename", fmt::format("'{}' is a folder, not a mesh file", path));
    TriangleMesh mesh;
    try {
        mesh = reader(path, face_normals, flip_tex);
    } catch (const Error &e) {
        throw props.error("filename", e.message());
    }
    try {
        set_geometry(std::move(mesh), to_world, flip_normals);
    } catch (const Error &e) {
        throw props.error("filename", fmt::format("mesh '{}': {}", path, e.message()));
    }
}

} // namespace radiant
