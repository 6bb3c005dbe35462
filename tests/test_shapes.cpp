// Shapes: hits, normals and flip_normals, uvs, area sampling, triangle meshes of themselves,
// mesh files (OBJ, ASCII and binary PLY) and their errors.
#include "common.h"
#include "radiant/mesh.h"
#include "radiant/scene.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

using namespace radiant;

namespace {

std::shared_ptr<Shape> shape(const std::string &xml) {
    auto objs = load_scene_string("<scene version=\"3.0.0\">" + xml + "</scene>");
    return objs.shapes.at(0);
}

double mesh_area(const TriangleMesh &m) {
    double a = 0;
    for (size_t f = 0; f < m.indices.size(); f += 3) {
        Point3f p0 = m.positions[m.indices[f]], p1 = m.positions[m.indices[f + 1]],
                p2 = m.positions[m.indices[f + 2]];
        a += 0.5 * norm(cross(p1 - p0, p2 - p0));
    }
    return a;
}

/// The hit of a ray from `o` along `d` against the single shape of a scene.
SurfaceInteraction hit(const std::string &xml, Point3f o, Vector3f d) {
    Scene scene(load_scene_string("<scene version=\"3.0.0\">" + xml + "</scene>"));
    return scene.ray_intersect(Ray(o, normalize(d)));
}

const char *Transformed = R"(<transform name="to_world"><scale value="2"/>
    <rotate x="1" angle="30"/><translate x="0.5" y="-1" z="0.25"/></transform>)";

} // namespace

TEST(Shapes, EveryShapeMeshesItselfWithItsArea) {
    for (const char *type : {"rectangle", "cube", "sphere", "disk"}) {
        auto s = shape(fmt::format("<shape type=\"{}\">{}</shape>", type, Transformed));
        double expected = s->surface_area();
        TriangleMesh m = s->to_mesh();
        // Curved shapes are tessellated, so their mesh is a little smaller.
        EXPECT_NEAR(mesh_area(m) / expected, 1.0, std::string(type) == "sphere" ? 5e-3 : 2e-3)
            << type;
        EXPECT_GT(m.indices.size(), 0u);
        for (int i = 0; i < 200; ++i) {
            PositionSample ps = s->sample_position({(i % 20 + 0.5f) / 20, (i / 20 + 0.5f) / 10});
            EXPECT_NEAR(ps.pdf * expected, 1.0, 1e-4) << type;
            EXPECT_NEAR(norm(ps.n), 1.0, 1e-5) << type;
        }
    }
    EXPECT_NEAR(shape("<shape type=\"sphere\"><float name=\"radius\" value=\"2\"/></shape>")
                    ->surface_area(),
                16 * Pi, 1e-3);
    EXPECT_NEAR(shape("<shape type=\"disk\"/>")->surface_area(), Pi, 1e-5);
    EXPECT_NEAR(shape("<shape type=\"cube\"/>")->surface_area(), 24, 1e-5);
}

TEST(Shapes, HitsNormalsAndFlipNormals) {
    struct Case {
        const char *type;
        float t;
    } cases[] = {{"rectangle", 3}, {"disk", 3}, {"sphere", 2}, {"cube", 2}};
    for (auto [type, t] : cases) {
        for (bool flip : {false, true}) {
            std::string xml = fmt::format(
                "<shape type=\"{}\"><boolean name=\"flip_normals\" value=\"{}\"/></shape>", type,
                flip ? "true" : "false");
            SurfaceInteraction si = hit(xml, {0, 0, 3}, {0, 0, -1});
            ASSERT_TRUE(si.is_valid()) << type;
            EXPECT_NEAR(si.t, t, 1e-5) << type;
            EXPECT_NEAR(si.n.z, flip ? -1 : 1, 1e-5) << type;
            EXPECT_NEAR(si.sh_frame.n.z, flip ? -1 : 1, 1e-5) << type;
            EXPECT_NEAR(si.wi.z, flip ? -1 : 1, 1e-5) << type;
        }
    }
    // Misses and rays leaving the surface.
    EXPECT_FALSE(hit("<shape type=\"sphere\"/>", {3, 3, 3}, {0, 0, -1}).is_valid());
    EXPECT_FALSE(hit("<shape type=\"disk\"/>", {1.5f, 0, 3}, {0, 0, -1}).is_valid());
    SurfaceInteraction inside = hit("<shape type=\"sphere\"/>", {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(inside.is_valid());
    EXPECT_NEAR(inside.t, 1, 1e-5);
}

TEST(Shapes, UvsFollowMitsuba) {
    // rectangle: uv = ((x + 1) / 2, (y + 1) / 2).
    SurfaceInteraction r = hit("<shape type=\"rectangle\"/>", {0.5f, -0.5f, 2}, {0, 0, -1});
    EXPECT_NEAR(r.uv.x, 0.75, 1e-5);
    EXPECT_NEAR(r.uv.y, 0.25, 1e-5);
    // sphere: u = phi / 2pi about +Z, v = theta / pi from +Z.
    SurfaceInteraction s = hit("<shape type=\"sphere\"/>", {0, 3, 0}, {0, -1, 0});
    EXPECT_NEAR(s.uv.x, 0.25, 1e-4);
    EXPECT_NEAR(s.uv.y, 0.5, 1e-4);
}

TEST(Shapes, SphereRejectsNonUniformScale) {
    EXPECT_THROW(
        shape(
            R"(<shape type="sphere"><transform name="to_world"><scale x="1" y="2" z="1"/></transform></shape>)"),
        Error);
    EXPECT_THROW(shape(R"(<shape type="sphere"><float name="radius" value="0"/></shape>)"), Error);
}

TEST(Shapes, MeshFilesAsciiAndBinary) {
    std::string obj = test::write_temp(
        "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
    std::string ply_ascii = test::write_temp("tri_ascii.ply", R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
3 0 1 2
)");
    std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    std::string ply_binary = test::write_temp("tri_binary.ply", "");
    {
        std::ofstream out(ply_binary, std::ios::binary);
        out << header;
        float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        out.write(reinterpret_cast<const char *>(v), sizeof v);
        unsigned char n = 3;
        int idx[3] = {0, 1, 2};
        out.write(reinterpret_cast<const char *>(&n), 1);
        out.write(reinterpret_cast<const char *>(idx), sizeof idx);
    }
    for (auto [type, file] : {std::pair{"obj", obj}, {"ply", ply_ascii}, {"ply", ply_binary}}) {
        auto s = shape(fmt::format(
            R"(<shape type="{}"><string name="filename" value="{}"/></shape>)", type, file));
        const Mesh *m = s->as_mesh();
        ASSERT_TRUE(m) << file;
        EXPECT_EQ(m->triangle_count(), 1u) << file;
        EXPECT_NEAR(m->surface_area(), 0.5, 1e-6) << file;
        // No normals in the file: Mitsuba's generated vertex normals (tests/test_serialized.cpp).
        EXPECT_TRUE(m->has_normals()) << file;
        EXPECT_EQ(m->has_uvs(), std::string(type) == "obj") << file;
    }
    try {
        load_scene_string(
            R"(<scene version="3.0.0"><shape type="obj"><string name="filename" value="/nonexistent.obj"/></shape></scene>)",
            {}, "m.xml");
        FAIL();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("m.xml:1:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot load mesh"), std::string::npos) << e.what();
    }
}

TEST(Shapes, TangentsAreTheDerivativesOfPositionInUv) {
    for (const char *type : {"rectangle", "cube", "sphere", "disk"}) {
        std::string xml = fmt::format("<shape type=\"{}\">{}</shape>", type, Transformed);
        Point3f o(0.5f + 0.3f, -1 + 0.2f, 5);
        SurfaceInteraction a = hit(xml, o, {0, 0, -1});
        ASSERT_TRUE(a.is_valid()) << type;
        // The shading frame's first axis follows dp/du (Mitsuba's convention).
        Vector3f s = normalize(a.dp_du - a.sh_frame.n * dot(a.sh_frame.n, a.dp_du));
        EXPECT_NEAR(dot(s, a.sh_frame.s), 1, 1e-5) << type;
        for (Vector3f step : {Vector3f(1e-3f, 0, 0), Vector3f(0, 1e-3f, 0)}) {
            SurfaceInteraction b = hit(xml, o + step, {0, 0, -1});
            ASSERT_TRUE(b.is_valid()) << type;
            Vector3f predicted = a.dp_du * (b.uv.x - a.uv.x) + a.dp_dv * (b.uv.y - a.uv.y);
            Vector3f actual = b.p - a.p;
            EXPECT_LT(norm(predicted - actual), 0.02f * norm(actual)) << type;
        }
    }
}

TEST(SDFGrid, ASphereSampledOnAGridIsHitAsTheSphere) {
    // tests/data/sphere-sdf.vol: the distance to a sphere of radius 0.35 at the unit cube's
    // centre on a 16^3 grid, placed by to_world as a sphere of radius r = 0.7 at the origin
    // (grid spacing h = 2 / 15). Trilinear interpolation errs by at most h^2 / 8 times the sum
    // of the second derivatives along the axes, which for a distance to a sphere is 2 / r: the
    // zero set lies within h^2 / (4 r) of the sphere, and a ray aimed within 0.6 of the centre
    // meets it at a cosine of at least sqrt(1 - (0.6 / r)^2), which scales that along the ray.
    // The gradient errs by about h / (2 r) per axis: the normals lie within sqrt(3) h / (2 r)
    // radians of radial. No ray may be lost between voxels, and the smooth shading normals
    // must be closer to radial than the gradient.
    const double h = 2.0 / 15, r = 0.7, cos_min = std::sqrt(1 - (0.6 / r) * (0.6 / r));
    const double max_t_error = h * h / (4 * r) / cos_min + 1e-4;
    const double min_cos = std::cos(std::sqrt(3.0) * h / (2 * r));
    double worst_shading[2];
    for (int mode = 0; mode < 2; ++mode) {
        const char *normals = mode == 0 ? "smooth" : "analytic";
        Scene scene(load_scene_string(fmt::format(R"(<scene version="3.0.0"><shape type="sdfgrid">
            <string name="filename" value="{}/tests/data/sphere-sdf.vol"/>
            <string name="normals" value="{}"/>
            <transform name="to_world"><translate x="-0.5" y="-0.5" z="-0.5"/><scale value="2"/></transform>
            </shape></scene>)",
                                                  RADIANT_SOURCE_DIR, normals)));
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-1, 1);
        int missed = 0;
        double worst_t = 0, worst_geometric = 1;
        worst_shading[mode] = 1;
        for (int i = 0; i < 2000; ++i) {
            Vector3f a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
            if (!(norm(a) > 0.1f) || !(norm(b) > 0)) continue;
            Point3f o = Point3f(0) + normalize(a) * 3;
            Point3f target = Point3f(0) + normalize(b) * (0.6f * std::abs(u(rng)));
            Ray ray(o, normalize(target - o));
            SurfaceInteraction si = scene.ray_intersect(ray);
            if (!si.is_valid()) {
                ++missed;
                continue;
            }
            // The analytic sphere's nearer hit.
            double bq = dot(Vector3f(o), ray.d), c = dot(Vector3f(o), Vector3f(o)) - r * r;
            double t = -bq - std::sqrt(bq * bq - c);
            worst_t = std::max(worst_t, std::abs(si.t - t));
            Vector3f radial = normalize(Vector3f(si.p));
            worst_geometric = std::min(worst_geometric, double(dot(si.n, radial)));
            worst_shading[mode] = std::min(worst_shading[mode], double(dot(si.sh_frame.n, radial)));
        }
        EXPECT_EQ(missed, 0) << normals;
        EXPECT_LT(worst_t, max_t_error) << normals;
        EXPECT_GT(worst_geometric, min_cos) << normals;
        EXPECT_GT(worst_shading[mode], min_cos) << normals;
    }
    EXPECT_GT(worst_shading[0], worst_shading[1]) << "smooth normals must beat the gradient";
}

TEST(SDFGrid, RefusesWhatMitsubaRefuses) {
    auto error = [](const std::string &body) {
        try {
            load_scene_string(fmt::format(
                R"(<scene version="3.0.0"><shape type="sdfgrid">{}</shape></scene>)", body));
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    std::string sphere = fmt::format(
        R"(<string name="filename" value="{}/tests/data/sphere-sdf.vol"/>)", RADIANT_SOURCE_DIR);
    EXPECT_NE(error(sphere + R"(<emitter type="area"/>)").find("cannot be an area emitter"),
              std::string::npos);
    EXPECT_NE(error(sphere + R"(<string name="normals" value="flat"/>)").find("normals must be"),
              std::string::npos);
    EXPECT_NE(error(fmt::format(R"(<string name="filename" value="{}/scenes/volumes/colors.vol"/>)",
                                RADIANT_SOURCE_DIR))
                  .find("one channel"),
              std::string::npos);
    EXPECT_NE(error("").find("needs a filename"), std::string::npos);
}

TEST(Shapes, FaceFramesGiveTheBitsOfFramesComputedAtTheHit) {
    // A mesh without vertex normals keeps each triangle's normal and frame up to
    // Mesh::FaceFrameLimit triangles and computes them at each hit past it: the same triangles
    // on either side of the limit must give the same surface interactions, bit for bit.
    // Triangle 0 is plain, 1 has uvs of no area (the tangents' fallback), 2 has edges so short
    // against its uvs that dp/du is under from_tangent's threshold (Frame(n)'s fallback).
    const char *vertices = "0 0 0 0 0\n1 0.2 0 1 0.1\n0.3 1 0.5 0.2 1\n"
                           "2 0 0 0.5 0.5\n3 0 1 0.5 0.5\n2 1 0.2 0.5 0.5\n"
                           "0 0 5 0 0\n1e-7 0 5 1e6 0\n0 1e-7 5 0 1e6\n";
    auto ply = [&](const std::string &name, uint32_t faces) {
        std::string text = fmt::format("ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\n"
                                       "property float y\nproperty float z\nproperty float u\n"
                                       "property float v\nelement face {}\nproperty list uchar "
                                       "int vertex_indices\nend_header\n{}3 0 1 2\n3 3 4 5\n"
                                       "3 6 7 8\n",
                                       faces, vertices);
        for (uint32_t f = 3; f < faces; ++f) text += "3 0 1 2\n";
        return test::write_temp(name, text);
    };
    const std::string few = ply("frames_few.ply", 3),
                      many = ply("frames_many.ply", Mesh::FaceFrameLimit + 1);
    for (const char *flip : {"false", "true"}) {
        auto load = [&](const std::string &file) {
            return shape(fmt::format(R"(<shape type="ply"><string name="filename" value="{}"/>
                <boolean name="face_normals" value="true"/>
                <boolean name="flip_normals" value="{}"/></shape>)",
                                     file, flip));
        };
        auto cached = load(few), computed = load(many);
        ASSERT_EQ(computed->as_mesh()->triangle_count(), Mesh::FaceFrameLimit + 1);
        // 9 vertices of 12 + 8 bytes, 12 bytes of indices a triangle, 24 of frame.
        EXPECT_FLOAT_EQ(cached->as_mesh()->bytes_per_triangle(), 9 * 20 / 3.f + 12 + 24);
        EXPECT_FLOAT_EQ(computed->as_mesh()->bytes_per_triangle(),
                        9 * 20 / float(Mesh::FaceFrameLimit + 1) + 12);
        Ray ray(Point3f(0.2f, 0.3f, 9), normalize(Vector3f(0.1f, -0.2f, -1)));
        for (uint32_t prim = 0; prim < 3; ++prim)
            for (Point2f b : {Point2f(0.2f, 0.3f), Point2f(0.7f, 0.1f), Point2f(0, 0)}) {
                SurfaceInteraction a = cached->compute_surface_interaction(ray, 2, prim, b),
                                   c = computed->compute_surface_interaction(ray, 2, prim, b);
                for (auto [x, y] :
                     {std::pair(a.p, c.p), std::pair(a.p_error, c.p_error), std::pair(a.n, c.n),
                      std::pair(a.sh_frame.s, c.sh_frame.s), std::pair(a.sh_frame.t, c.sh_frame.t),
                      std::pair(a.sh_frame.n, c.sh_frame.n), std::pair(a.dp_du, c.dp_du),
                      std::pair(a.dp_dv, c.dp_dv), std::pair(a.wi, c.wi)})
                    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0)
                        << "triangle " << prim << ", flip " << flip << ": (" << x.x << ", " << x.y
                        << ", " << x.z << ") against (" << y.x << ", " << y.y << ", " << y.z << ")";
                EXPECT_EQ(std::memcmp(&a.uv, &c.uv, sizeof a.uv), 0);
                // The two fallbacks are taken.
                if (prim == 1) {
                    EXPECT_TRUE(a.dp_du == Frame(a.n * (flip[0] == 't' ? -1.f : 1.f)).s);
                }
                if (prim == 2) {
                    EXPECT_TRUE(a.sh_frame.s == Frame(a.n).s);
                }
            }
    }
}
