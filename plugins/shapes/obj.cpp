// Wavefront OBJ meshes (Mitsuba's `obj`), read through Assimp. OBJ puts the texture origin at
// the bottom left, so `flip_tex_coords` defaults to true as in Mitsuba.
#include "mesh_file.h"
#include "radiant/logging.h"
#include "radiant/plugin.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace radiant {

namespace {

/// The triangles of every mesh in `path`, in the file's own coordinates.
TriangleMesh read_obj(const std::string &path, bool face_normals, bool flip_tex) {
    Assimp::Importer importer;
    // Only steps that keep the file's data: polygons become triangles and vertices that agree
    // in every attribute are shared. Generating normals or uvs is left out on purpose.
    const aiScene *scene =
        importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                    aiProcess_ValidateDataStructure);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
        fail("cannot load mesh '{}': {}", path, importer.GetErrorString());

    // Normals and uvs survive the merge only when every mesh that has triangles carries them.
    unsigned meshes = 0, with_normals = 0, with_uvs = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh *mesh = scene->mMeshes[m];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        ++meshes;
        with_normals += mesh->HasNormals();
        with_uvs += mesh->HasTextureCoords(0);
    }
    if (meshes == 0) fail("cannot load mesh '{}': the file has no triangles", path);
    bool has_normals = !face_normals && with_normals == meshes, has_uvs = with_uvs == meshes;
    if (!face_normals && with_normals > 0 && !has_normals)
        warn("mesh '{}': some parts have no vertex normals; using face normals", path);
    if (with_uvs > 0 && !has_uvs)
        warn("mesh '{}': some parts have no texture coordinates; dropping them all", path);

    TriangleMesh out;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh *mesh = scene->mMeshes[m];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        auto base = uint32_t(out.positions.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D &p = mesh->mVertices[v];
            out.positions.push_back({p.x, p.y, p.z});
            if (has_normals) {
                const aiVector3D &n = mesh->mNormals[v];
                out.normals.push_back({n.x, n.y, n.z});
            }
            if (has_uvs) {
                const aiVector3D &uv = mesh->mTextureCoords[0][v];
                out.uvs.push_back({uv.x, flip_tex ? 1 - uv.y : uv.y});
            }
        }
        // Triangulation leaves points and lines as they are; they are not surfaces.
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace &face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int i = 0; i < 3; ++i) out.indices.push_back(base + face.mIndices[i]);
        }
    }
    return out;
}

} // namespace

class ObjMesh final : public MeshFile {
public:
    explicit ObjMesh(const Properties &props) : MeshFile(props, true, read_obj) {}
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ObjMesh, "Wavefront OBJ triangle mesh")
