// Mitsuba's compressed mesh format (`serialized`): per mesh an uncompressed header (uint16
// 0x041C, uint16 version 3 or 4) and a zlib stream with the flags, the name (version 4), the
// vertex and triangle counts, positions, optional normals, uvs and colours (single or double
// precision), and the triangle indices; the file ends with a dictionary of each mesh's offset
// and the mesh count, which `shape_index` uses. All little endian. The layout follows
// Mitsuba 3's documentation; tools/write_serialized.py writes such files.
#include "mesh_file.h"
#include "radiant/logging.h"
#include "radiant/plugin.h"

#include <zlib.h>

#include <cstring>
#include <fstream>

namespace radiant {

namespace {

enum : uint32_t {
    HasNormals = 0x0001,
    HasUvs = 0x0002,
    HasColors = 0x0008,
    DoublePrecision = 0x2000,
};

/// Little-endian reads from a byte buffer that fail with a message instead of running over.
struct Reader {
    const std::vector<unsigned char> &data;
    size_t pos = 0;
    const std::string &path;

    template <typename T>
    T get() {
        T v;
        need(sizeof(T));
        std::memcpy(&v, data.data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }
    void need(size_t n) const {
        if (n > data.size() || pos > data.size() - n)
            fail("serialized mesh '{}' is truncated (needs {} more bytes at offset {})", path, n,
                 pos);
    }
};

/// Reads `count` rows of `dim` floats stored in single or double precision.
std::vector<float> read_floats(Reader &r, uint64_t count, int dim, bool dp) {
    // Checked before allocating: a damaged count must not ask for any amount of memory.
    size_t bytes = size_t(dim) * (dp ? 8 : 4);
    if (count > (r.data.size() - r.pos) / bytes)
        fail("serialized mesh '{}' is truncated (it claims {} vertices)", r.path, count);
    std::vector<float> out(count * dim);
    for (float &v : out) v = dp ? float(r.get<double>()) : r.get<float>();
    return out;
}

/// Inflates the zlib stream that starts at `offset` (it ends where the stream says).
std::vector<unsigned char> inflate_at(const std::vector<unsigned char> &file, size_t offset,
                                      const std::string &path) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) fail("serialized mesh '{}': cannot start zlib", path);
    z.next_in = const_cast<unsigned char *>(file.data() + offset);
    z.avail_in = uInt(file.size() - offset);
    std::vector<unsigned char> out;
    int status = Z_OK;
    while (status == Z_OK) {
        size_t have = out.size();
        out.resize(have + std::max<size_t>(1 << 16, have));
        z.next_out = out.data() + have;
        z.avail_out = uInt(out.size() - have);
        status = inflate(&z, Z_NO_FLUSH);
        out.resize(out.size() - z.avail_out);
    }
    inflateEnd(&z);
    if (status != Z_STREAM_END)
        fail("serialized mesh '{}': the compressed data is damaged ({})", path,
             z.msg ? z.msg : "truncated");
    return out;
}

TriangleMesh read_serialized(const std::string &path, int64_t shape_index, bool face_normals) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot load mesh '{}': cannot open the file", path);
    std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)), {});
    Reader head{file, 0, path};
    auto format = head.get<uint16_t>(), version = head.get<uint16_t>();
    if (format != 0x041C) fail("'{}' is not a serialized mesh (its header is not 0x041C)", path);
    if (version != 3 && version != 4)
        fail("serialized mesh '{}' has version {}; only versions 3 and 4 exist", path, version);

    size_t offset = 0;
    if (shape_index > 0) {
        // The dictionary at the end: one offset per mesh (uint64 in v4, uint32 in v3), then
        // the count.
        Reader tail{file, file.size() < 4 ? 0 : file.size() - 4, path};
        auto count = tail.get<uint32_t>();
        if (shape_index >= int64_t(count))
            fail("serialized mesh '{}' holds {} mesh(es); shape_index {} is out of range", path,
                 count, shape_index);
        size_t entry = version == 4 ? 8 : 4;
        size_t back = 4 + entry * (count - size_t(shape_index));
        if (back > file.size()) fail("serialized mesh '{}': its dictionary is damaged", path);
        tail.pos = file.size() - back;
        offset = version == 4 ? tail.get<uint64_t>() : tail.get<uint32_t>();
        Reader h{file, offset, path};
        if (h.get<uint16_t>() != 0x041C || h.get<uint16_t>() != version)
            fail("serialized mesh '{}': mesh {} has no header at offset {}", path, shape_index,
                 offset);
    }
    std::vector<unsigned char> data = inflate_at(file, offset + 4, path);
    Reader r{data, 0, path};
    auto flags = r.get<uint32_t>();
    if (version == 4)
        while (r.get<char>() != 0) {
        } // the mesh's name
    auto vertices = r.get<uint64_t>(), triangles = r.get<uint64_t>();
    bool dp = flags & DoublePrecision;
    TriangleMesh mesh;
    std::vector<float> p = read_floats(r, vertices, 3, dp);
    for (uint64_t i = 0; i < vertices; ++i)
        mesh.positions.push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
    if (flags & HasNormals) {
        std::vector<float> n = read_floats(r, vertices, 3, dp);
        if (!face_normals)
            for (uint64_t i = 0; i < vertices; ++i)
                mesh.normals.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
    }
    if (flags & HasUvs) {
        std::vector<float> uv = read_floats(r, vertices, 2, dp);
        for (uint64_t i = 0; i < vertices; ++i) mesh.uvs.push_back({uv[2 * i], uv[2 * i + 1]});
    }
    // Vertex colours: skipped, as Mitsuba 3.6.4 does (it offers them as no mesh attribute).
    if (flags & HasColors) read_floats(r, vertices, 3, dp);
    // 64-bit indices only appear past 2^32 vertices, which radiant's meshes cannot index.
    if (vertices > 0xFFFFFFFFull) fail("serialized mesh '{}' has more than 2^32 vertices", path);
    if (triangles > (data.size() - r.pos) / 12)
        fail("serialized mesh '{}' is truncated (it claims {} triangles)", path, triangles);
    mesh.indices.resize(triangles * 3);
    for (uint32_t &i : mesh.indices) i = r.get<uint32_t>();
    return mesh;
}

} // namespace

class SerializedMesh final : public MeshFile {
public:
    explicit SerializedMesh(const Properties &props)
        : MeshFile(props, std::nullopt, reader(props)) {}

private:
    static MeshReader reader(const Properties &props) {
        int64_t index = props.get_int("shape_index", 0);
        if (index < 0) throw props.error("shape_index", "shape_index must be nonnegative");
        return [index](const std::string &path, bool face_normals, bool) {
            return read_serialized(path, index, face_normals);
        };
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::SerializedMesh, "Mitsuba's compressed .serialized triangle mesh")
