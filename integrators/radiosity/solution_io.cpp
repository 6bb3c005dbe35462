// Binary solution files: "RADSOL01", the hash, the number of trees, then each tree in
// preorder as one byte (1: split) and, for leaves, the radiosity as three floats.
#include "solution_io.h"

#include "radiant/error.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>

namespace radiant::radiosity {

namespace {

constexpr char Magic[8] = {'R', 'A', 'D', 'S', 'O', 'L', '0', '1'};

void hash_bytes(uint64_t &h, const void *data, size_t n) {
    const auto *p = static_cast<const unsigned char *>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
}

void write_tree(std::ofstream &out, const PatchMesh &mesh, uint32_t e) {
    const Element &el = mesh.elements()[e];
    char split = el.is_leaf() ? 0 : 1;
    out.write(&split, 1);
    if (!split) {
        float b[3] = {el.B.r, el.B.g, el.B.b};
        out.write(reinterpret_cast<const char *>(b), sizeof b);
        return;
    }
    for (uint32_t k = 0; k < 4; ++k) write_tree(out, mesh, el.child + k);
}

void read_tree(std::ifstream &in, PatchMesh &mesh, uint32_t e, const std::string &file) {
    char split = 0;
    if (!in.read(&split, 1)) throw Error(fmt::format("radiosity: '{}' is truncated", file));
    if (!split) {
        float b[3];
        if (!in.read(reinterpret_cast<char *>(b), sizeof b))
            throw Error(fmt::format("radiosity: '{}' is truncated", file));
        mesh.elements()[e].B = Color(b[0], b[1], b[2]);
        return;
    }
    if (mesh.elements()[e].level > 40)
        throw Error(fmt::format("radiosity: '{}' is not a valid solution file", file));
    mesh.subdivide(e);
    uint32_t c = mesh.elements()[e].child;
    for (uint32_t k = 0; k < 4; ++k) read_tree(in, mesh, c + k, file);
}

} // namespace

uint64_t solution_hash(const PatchMesh &mesh, uint32_t bounces) {
    uint64_t h = 0xcbf29ce484222325ULL;
    hash_bytes(h, &bounces, sizeof bounces);
    for (const SourceTriangle &s : mesh.sources()) {
        const Element &e = mesh.elements()[s.root];
        hash_bytes(h, e.p, sizeof e.p);
        hash_bytes(h, &e.rho, sizeof e.rho);
        hash_bytes(h, &e.emit, sizeof e.emit);
    }
    return h;
}

void save_solution(const std::string &file, const PatchMesh &mesh, uint64_t hash) {
    std::ofstream out(file, std::ios::binary);
    if (!out) throw Error(fmt::format("radiosity: cannot write solution file '{}'", file));
    out.write(Magic, sizeof Magic);
    out.write(reinterpret_cast<const char *>(&hash), sizeof hash);
    uint32_t n = uint32_t(mesh.sources().size());
    out.write(reinterpret_cast<const char *>(&n), sizeof n);
    for (const SourceTriangle &s : mesh.sources()) write_tree(out, mesh, s.root);
    if (!out) throw Error(fmt::format("radiosity: writing solution file '{}' failed", file));
}

void load_solution(const std::string &file, PatchMesh &mesh, uint64_t hash) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(fmt::format("radiosity: cannot read solution file '{}'", file));
    char magic[8];
    uint64_t stored = 0;
    uint32_t n = 0;
    in.read(magic, sizeof magic);
    in.read(reinterpret_cast<char *>(&stored), sizeof stored);
    in.read(reinterpret_cast<char *>(&n), sizeof n);
    if (!in || std::memcmp(magic, Magic, sizeof Magic) != 0)
        throw Error(fmt::format("radiosity: '{}' is not a radiosity solution file", file));
    if (stored != hash || n != mesh.sources().size())
        throw Error(fmt::format(
            "radiosity: solution file '{}' was solved for a different scene (its geometry, "
            "materials, emitters or max_depth changed: hash {:016x}, this scene {:016x}); solve "
            "again and save it with save_solution",
            file, stored, hash));
    for (const SourceTriangle &s : mesh.sources()) read_tree(in, mesh, s.root, file);
    mesh.pull();
}

} // namespace radiant::radiosity
