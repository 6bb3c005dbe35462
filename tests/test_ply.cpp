// PLY reading: binary files of triangles take a parallel path, everything else (ASCII, polygons,
// a bad index) the row-by-row one; both must give the same mesh, at any thread count, and the
// same errors.
#include "common.h"
#include "radiant/mesh.h"

#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <random>

using namespace radiant;

namespace {

/// A random mesh of `faces` triangles with vertex normals, uvs, a vertex attribute and face
/// colours, optionally with a quad at the end (which the binary fast path does not take).
struct PlyData {
    std::vector<std::array<float, 9>> vertices; // x y z nx ny nz u v temp_x
    std::vector<std::vector<int32_t>> faces;
    std::vector<std::array<float, 3>> face_colors;
};

PlyData random_mesh(size_t vertices, size_t faces, bool quad, bool normals = true) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    PlyData d;
    for (size_t i = 0; i < vertices; ++i)
        d.vertices.push_back(
            {u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)});
    std::uniform_int_distribution<int32_t> v(0, int32_t(vertices) - 1);
    for (size_t f = 0; f < faces; ++f) {
        d.faces.push_back({v(rng), v(rng), v(rng)});
        if (quad && f + 1 == faces) d.faces.back().push_back(v(rng));
        d.face_colors.push_back({u(rng), u(rng), u(rng)});
    }
    if (!normals)
        for (auto &x : d.vertices) x[3] = x[4] = x[5] = 0;
    return d;
}

std::string header(const PlyData &d, const std::string &format, bool normals) {
    std::string h = "ply\nformat " + format + " 1.0\nelement vertex " +
                    std::to_string(d.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
    if (normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
    h += "property float u\nproperty float v\nproperty float temp_x\nelement face " +
         std::to_string(d.faces.size()) +
         "\nproperty list uchar int vertex_indices\nproperty float r\nproperty float g\n"
         "property float b\nend_header\n";
    return h;
}

template <typename T>
void put(std::ofstream &out, T v, bool big) {
    auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(v);
    if (big) std::reverse(bytes.begin(), bytes.end());
    out.write(bytes.data(), bytes.size());
}

/// Writes `d` as ASCII (floats to 9 digits: exact), binary little or big endian.
std::string write_ply(const PlyData &d, const std::string &name, const std::string &format,
                      bool normals = true) {
    std::string path = test::write_temp(name, "");
    std::ofstream out(path, std::ios::binary);
    out << header(d, format, normals);
    const bool ascii = format == "ascii", big = format == "binary_big_endian";
    for (const auto &x : d.vertices)
        for (size_t c = 0; c < x.size(); ++c) {
            if (!normals && c >= 3 && c < 6) continue;
            if (ascii)
                out << fmt::format("{:.9g}{}", x[c], c + 1 == x.size() ? "\n" : " ");
            else
                put(out, x[c], big);
        }
    for (size_t f = 0; f < d.faces.size(); ++f) {
        if (ascii) {
            out << d.faces[f].size();
            for (int32_t i : d.faces[f]) out << ' ' << i;
            for (float c : d.face_colors[f]) out << fmt::format(" {:.9g}", c);
            out << '\n';
            continue;
        }
        put(out, uint8_t(d.faces[f].size()), big);
        for (int32_t i : d.faces[f]) put(out, i, big);
        for (float c : d.face_colors[f]) put(out, c, big);
    }
    return path;
}

TriangleMesh load(const std::string &path, const std::string &extra = "") {
    auto s = test::shape(fmt::format(
        R"(<shape type="ply"><string name="filename" value="{}"/>{}</shape>)", path, extra));
    return s->to_mesh();
}

template <typename T>
bool same_bits(const std::vector<T> &a, const std::vector<T> &b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same(const TriangleMesh &a, const TriangleMesh &b, const std::string &what) {
    EXPECT_TRUE(same_bits(a.positions, b.positions)) << what;
    EXPECT_TRUE(same_bits(a.indices, b.indices)) << what;
    EXPECT_TRUE(same_bits(a.normals, b.normals)) << what;
    EXPECT_TRUE(same_bits(a.uvs, b.uvs)) << what;
    ASSERT_EQ(a.attributes.size(), b.attributes.size()) << what;
    for (size_t i = 0; i < a.attributes.size(); ++i) {
        EXPECT_EQ(a.attributes[i].name, b.attributes[i].name) << what;
        EXPECT_TRUE(same_bits(a.attributes[i].values, b.attributes[i].values)) << what;
    }
}

} // namespace

// Enough rows for many parallel blocks (2^14 rows each) and several area blocks (2^16 faces).
constexpr size_t Vertices = 50000, Faces = 150000;

TEST(Ply, BinaryAndAsciiGiveTheSameMesh) {
    for (bool quad : {false, true}) {
        PlyData d = random_mesh(Vertices, Faces, quad);
        std::string tag = quad ? "quad" : "tri";
        TriangleMesh ascii = load(write_ply(d, tag + "_a.ply", "ascii"));
        // Random faces repeat a vertex now and then: those are dropped with their colours.
        const size_t kept = ascii.indices.size() / 3;
        ASSERT_GT(kept, Faces - 100) << tag;
        ASSERT_LT(kept, Faces + quad) << tag;
        ASSERT_EQ(ascii.attributes.size(), 2u);
        EXPECT_EQ(ascii.attributes[0].name, "vertex_temp");
        EXPECT_EQ(ascii.attributes[1].name, "face_color");
        EXPECT_EQ(ascii.attributes[1].values.size(), 3 * kept);
        // Per-face values follow the fan: the quad's two triangles carry its colour.
        if (quad) {
            EXPECT_EQ(ascii.attributes[1].values[3 * (kept - 1)],
                      ascii.attributes[1].values[3 * (kept - 2)]);
        }
        for (const char *format : {"binary_little_endian", "binary_big_endian"})
            expect_same(ascii, load(write_ply(d, tag + "_" + format + ".ply", format)),
                        tag + " " + format);
    }
}

TEST(Ply, GeneratedNormalsDoNotDependOnTheThreadCount) {
    PlyData d = random_mesh(Vertices, Faces, false, false);
    std::string path = write_ply(d, "no_normals.ply", "binary_little_endian", false);
    TriangleMesh one;
    tbb::task_arena(1).execute([&] { one = load(path); });
    ASSERT_EQ(one.normals.size(), Vertices);
    for (int threads : {2, 3, 8}) {
        TriangleMesh many;
        tbb::task_arena(threads).execute([&] { many = load(path); });
        expect_same(one, many, std::to_string(threads) + " threads");
    }
    // Against the ASCII file's row-by-row path too.
    expect_same(one, load(write_ply(d, "no_normals_a.ply", "ascii", false)), "ascii");
}

TEST(Ply, BadIndexAndShortFilesFailAsRowByRow) {
    PlyData d = random_mesh(100, 40000, false);
    d.faces[30000][1] = -5;
    for (const char *format : {"ascii", "binary_little_endian"}) {
        try {
            load(write_ply(d, std::string("bad_") + format + ".ply", format));
            ADD_FAILURE() << format;
        } catch (const Error &e) {
            EXPECT_NE(std::string(e.what()).find("vertex index -5 is not a non-negative integer"),
                      std::string::npos)
                << e.what();
        }
    }
    // A count far beyond the file's bytes ends early without allocating for it.
    std::string huge = test::write_temp(
        "huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000000\n"
                    "property float x\nproperty float y\nproperty float z\nend_header\n");
    try {
        load(huge);
        ADD_FAILURE();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("the file ends early"), std::string::npos) << e.what();
    }
}

TEST(Ply, ABlockOfDegenerateFacesLeavesTheBoxFinite) {
    // 2^16 + 1 faces, the last (alone in its block of set_geometry's pass) of zero area.
    PlyData d;
    d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (size_t f = 0; f < (1u << 16) + 1; ++f) {
        d.faces.push_back(f + 1 < (1u << 16) + 1 ? std::vector<int32_t>{0, 1, 2}
                                                 : std::vector<int32_t>{0, 0, 1});
        d.face_colors.push_back({0.5f, 0.5f, 0.5f});
    }
    auto s =
        test::shape(fmt::format(R"(<shape type="ply"><string name="filename" value="{}"/></shape>)",
                                write_ply(d, "degenerate_block.ply", "binary_little_endian")));
    BoundingBox b = s->bbox();
    EXPECT_EQ(b.lo.x, 0.f);
    EXPECT_EQ(b.hi.x, 1.f);
    EXPECT_EQ(b.hi.z, 0.f);
}

TEST(Ply, NormalsOfOnlySomeVertexElementsAreRefused) {
    // Two vertex elements, only the second with normals: as row by row, the normals do not
    // cover the vertices, which set_geometry reports.
    std::string path = test::write_temp("two_vertex_elements.ply", "");
    {
        std::ofstream out(path, std::ios::binary);
        out << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
               "property float y\nproperty float z\nelement vertex 3\nproperty float x\n"
               "property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
               "property float nz\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n";
        for (int i = 0; i < 9; ++i) put(out, float(i % 3 == 0), false);
        for (int i = 0; i < 18; ++i) put(out, float(i % 6 == 1), false);
        put(out, uint8_t(3), false);
        for (int32_t i : {0, 1, 2}) put(out, i, false);
    }
    try {
        load(path);
        ADD_FAILURE();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("mesh has 3 normals for 6 vertices"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Ply, ALargeEmittingMeshRendersOnManyThreads) {
    // The area table of an emitting mesh is built on first use, inside the render's tiles:
    // with more triangles than one parallel block, that must neither deadlock nor differ
    // between thread counts.
    PlyData d = random_mesh(2000, 100000, false);
    std::string path = write_ply(d, "emitting.ply", "binary_little_endian");
    std::string xml = test::scene_xml(
        fmt::format(
            R"(<shape type="ply"><string name="filename" value="{}"/><emitter type="area"/></shape>
           <shape type="sphere"><float name="radius" value="0.3"/></shape>)",
            path),
        8, 2);
    Image one = test::render_string(xml, 1), four = test::render_string(xml, 4);
    EXPECT_EQ(one.data, four.data);
}
