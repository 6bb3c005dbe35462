// Procedural and mesh textures: the checkerboard's pattern, to_uv and mean, bitmap's to_uv,
// rawconstant, and mesh_attribute on PLY files with vertex and face properties (interpolation,
// fans, missing attributes). The expected numbers were checked against Mitsuba 3.6.4 (3.9.1
// where a test says so) scalar_rgb on the same inputs.
#include "common.h"
#include "radiant/image_io.h"
#include "radiant/mesh.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"
#include "radiant/texture.h"
#include "radiant/volume.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

using namespace radiant;

namespace {

std::shared_ptr<Texture> texture(const std::string &type, std::vector<Property> params) {
    Properties props(type, {});
    for (Property &p : params) props.set(std::move(p));
    return std::static_pointer_cast<Texture>(
        PluginRegistry::instance().create(type, PluginKind::Texture, props));
}

Property color(const char *name, float v) {
    return {name, PropertyType::Color, Color(v), {}};
}

SurfaceInteraction at_uv(float u, float v) {
    SurfaceInteraction si;
    si.uv = {u, v};
    return si;
}

// A triangle with colours, a 1-channel and a 3-channel vertex attribute, a property without
// a postfix (ignored, as in Mitsuba), and a face with a scalar and a colour.
const char *AttributePly = R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
property float temp_x
property float w_r
property float w_g
property float w_b
property float lone
element face 1
property list uchar int vertex_indices
property float q_x
property uchar r
property uchar g
property uchar b
end_header
0 0 0 255 128 0 0.5 1 2 3 9
1 0 0 0 255 64 1.5 4 5 6 9
0 1 0 10 20 30 2.5 7 8 9 9
3 0 1 2 0.25 200 100 50
)";

/// The hit of a ray straight down onto (x, y) of the z = 0 mesh in `file`; the scene is kept
/// alive in `scene` because the interaction points at its shape.
SurfaceInteraction hit_mesh(std::unique_ptr<Scene> &scene, const std::string &file, float x,
                            float y) {
    scene = std::make_unique<Scene>(load_scene_string(fmt::format(
        R"(<scene version="3.0.0"><shape type="ply" id="tri"><string name="filename" value="{}"/></shape></scene>)",
        file)));
    return scene->ray_intersect(Ray({x, y, 1}, {0, 0, -1}));
}

std::shared_ptr<Texture> attribute(const std::string &name, float scale = 1) {
    return texture("mesh_attribute", {{"name", PropertyType::String, name, {}},
                                      {"scale", PropertyType::Float, double(scale), {}}});
}

} // namespace

TEST(Checkerboard, PatternDefaultsAndMean) {
    auto t = texture("checkerboard", {color("color0", 0.9f), color("color1", 0.1f)});
    // Mitsuba: color0 where (frac(u) > 1/2) == (frac(v) > 1/2); exactly 1/2 is the lower half.
    struct Case {
        float u, v, expect;
    } cases[] = {{0.25f, 0.25f, 0.9f}, {0.75f, 0.25f, 0.1f}, {0.25f, 0.75f, 0.1f},
                 {0.75f, 0.75f, 0.9f}, {0.5f, 0.5f, 0.9f},   {-0.25f, 0.25f, 0.1f},
                 {1.25f, 0.25f, 0.9f}};
    for (const Case &c : cases) {
        EXPECT_EQ(t->eval(at_uv(c.u, c.v)), Color(c.expect)) << c.u << " " << c.v;
        // Read as a float, the colours swap places, as in Mitsuba 3.9.1 (measured).
        EXPECT_NEAR(t->eval_1(at_uv(c.u, c.v)), c.expect == 0.9f ? 0.1f : 0.9f, 1e-6);
        EXPECT_EQ(t->eval_1_grad(at_uv(c.u, c.v)).x, 0.f);
    }
    EXPECT_NEAR(t->mean().g, 0.5f, 1e-7);
    EXPECT_EQ(*t->maximum(), Color(0.9f));
    auto d = texture("checkerboard", {});
    EXPECT_EQ(d->eval(at_uv(0.1f, 0.1f)), Color(0.4f));
    EXPECT_EQ(d->eval(at_uv(0.6f, 0.1f)), Color(0.2f));
    EXPECT_NEAR(d->mean().r, 0.3f, 1e-7);
}

TEST(Checkerboard, ToUvMovesThePatternAsInMitsuba) {
    auto with = [](Transform tr) {
        return texture("checkerboard", {color("color0", 0.9f),
                                        color("color1", 0.1f),
                                        {"to_uv", PropertyType::Transform, tr, {}}});
    };
    // Rows: translate x 0.5; scale x 2; rotate 90 degrees about z. Columns: uv (0.1, 0.1),
    // (0.3, 0.1), (0.6, 0.1), (0.1, 0.6). Values from Mitsuba 3.6.4.
    const Transform transforms[] = {Transform::translate({0.5f, 0, 7}), Transform::scale({2, 1, 5}),
                                    Transform::rotate({0, 0, 1}, 90)};
    const float expect[3][4] = {
        {0.1f, 0.1f, 0.9f, 0.9f}, {0.9f, 0.1f, 0.9f, 0.1f}, {0.1f, 0.1f, 0.9f, 0.9f}};
    const Point2f uvs[4] = {{0.1f, 0.1f}, {0.3f, 0.1f}, {0.6f, 0.1f}, {0.1f, 0.6f}};
    for (int i = 0; i < 3; ++i) {
        auto t = with(transforms[i]);
        for (int j = 0; j < 4; ++j)
            EXPECT_EQ(t->eval(at_uv(uvs[j].x, uvs[j].y)).r, expect[i][j]) << i << " " << j;
    }
}

TEST(MeshAttribute, VertexAndFaceAttributesOfAPly) {
    std::string file = test::write_temp("attributes.ply", AttributePly);
    std::unique_ptr<Scene> scene;
    // Barycentrics (0.5, 0.2, 0.3) at (0.2, 0.3).
    SurfaceInteraction si = hit_mesh(scene, file, 0.2f, 0.3f);
    ASSERT_TRUE(si.is_valid());
    const Mesh *mesh = si.shape->as_mesh();
    ASSERT_TRUE(mesh);
    ASSERT_EQ(mesh->attributes().size(), 5u);
    auto near = [](Color a, Color b) {
        return std::abs(a.r - b.r) < 1e-4f && std::abs(a.g - b.g) < 1e-4f &&
               std::abs(a.b - b.b) < 1e-4f;
    };
    // Integer colours are kept as stored (0..255), as Mitsuba 3.6 keeps them.
    EXPECT_TRUE(near(attribute("vertex_color")->eval(si), {130.5f, 121, 21.8f}));
    EXPECT_TRUE(near(attribute("vertex_w_color")->eval(si), {3.4f, 4.4f, 5.4f}));
    EXPECT_NEAR(attribute("vertex_temp")->eval_1(si), 1.3f, 1e-5);
    EXPECT_TRUE(near(attribute("vertex_temp")->eval(si), Color(1.3f)));
    EXPECT_NEAR(attribute("face_q", 2)->eval_1(si), 0.5f, 1e-7);
    EXPECT_TRUE(near(attribute("face_color", 0.01f)->eval(si), {2, 1, 0.5f}));
    // A colour read as one value is its luminance.
    EXPECT_NEAR(attribute("face_color")->eval_1(si), Color(200, 100, 50).luminance(), 1e-3);
    // At a vertex the interpolation gives the vertex's own value.
    si = hit_mesh(scene, file, 1e-6f, 1 - 2e-6f);
    EXPECT_TRUE(near(attribute("vertex_w_color")->eval(si), {7, 8, 9}));
}

TEST(MeshAttribute, BinaryPolygonsAndMeshesWithoutAttributes) {
    // A binary big-endian quad (one polygon, split into a fan of two triangles) whose face
    // value must reach both triangles, with float vertex colours.
    std::string file = test::write_temp("quad.ply", "");
    {
        std::ofstream out(file, std::ios::binary);
        out << "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\n"
               "property float y\nproperty float z\nproperty float r\nproperty float g\n"
               "property float b\nelement face 1\nproperty list uchar uint vertex_indices\n"
               "property double id_0\nend_header\n";
        auto put = [&](auto v) {
            unsigned char b[sizeof v];
            std::memcpy(b, &v, sizeof v);
            for (size_t i = sizeof v; i-- > 0;) out.put(char(b[i]));
        };
        const float v[4][6] = {
            {0, 0, 0, 1, 0, 0}, {1, 0, 0, 0, 1, 0}, {1, 1, 0, 0, 0, 1}, {0, 1, 0, 1, 1, 1}};
        for (auto &row : v)
            for (float x : row) put(x);
        out.put(4);
        for (uint32_t i : {0u, 1u, 2u, 3u}) put(i);
        put(7.5);
    }
    std::unique_ptr<Scene> scene;
    for (Point2f p : {Point2f(0.7f, 0.2f), Point2f(0.2f, 0.7f)}) {
        SurfaceInteraction si = hit_mesh(scene, file, p.x, p.y);
        ASSERT_TRUE(si.is_valid());
        EXPECT_EQ(si.shape->as_mesh()->triangle_count(), 2u);
        EXPECT_EQ(attribute("face_id")->eval_1(si), 7.5f);
        // The corners' channel sums are 1, 1, 1 and 3 (white at (0, 1)); in the second fan
        // triangle (0, 2, 3) the white corner's barycentric weight is y - x.
        Color c = attribute("vertex_color")->eval(si);
        EXPECT_NEAR(c.r + c.g + c.b, p.y < p.x ? 1.f : 1 + 2 * (p.y - p.x), 1e-5) << p.x;
    }
    // A mesh whose file has no extra properties stores none.
    std::string plain = test::write_temp(
        "plain.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                     "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    SurfaceInteraction si = hit_mesh(scene, plain, 0.2f, 0.2f);
    EXPECT_TRUE(si.shape->as_mesh()->attributes().empty());
    // Positions, indices and the vertex normals Mitsuba computes for files without them.
    EXPECT_FLOAT_EQ(si.shape->as_mesh()->bytes_per_triangle(), 3 * 12 + 12 + 3 * 12);
}

TEST(MeshAttribute, MissingAttributesAndBadNamesAreErrors) {
    std::string file = test::write_temp("attributes.ply", AttributePly);
    std::unique_ptr<Scene> scene;
    SurfaceInteraction si = hit_mesh(scene, file, 0.2f, 0.3f);
    try {
        attribute("vertex_nope")->eval(si);
        FAIL();
    } catch (const Error &e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("'vertex_nope'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("'tri'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("vertex_color"), std::string::npos) << msg;
    }
    EXPECT_THROW(attribute("color"), Error);
    // Analytic shapes have no attributes; rendering such a scene fails with the message.
    try {
        test::render_string(test::scene_xml(
            R"(<shape type="sphere"><bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"><string name="name" value="vertex_color"/></texture></bsdf></shape><emitter type="constant"/>)"));
        FAIL();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("no mesh attributes"), std::string::npos) << e.what();
    }
}

TEST(Bitmap, ToUvAndItsGradientAsInMitsuba) {
    // A 4x4 grey image read raw; values and gradients from Mitsuba 3.9.1 scalar_rgb at uv
    // (0.3, 0.4), whose bitmap takes the gradient back through to_uv by the chain rule.
    const float texels[16] = {0.0f, 1.0f, 0.0f, 0.5f, 0.2f, 1.0f, 0.7f, 0.5f,
                              0.0f, 0.3f, 0.0f, 0.9f, 0.1f, 1.0f, 0.4f, 0.5f};
    Image img;
    img.width = img.height = 4;
    img.channels = {"R", "G", "B"};
    for (float v : texels) img.data.insert(img.data.end(), {v, v, v});
    const std::string file = std::string(RADIANT_TEST_OUTPUT) + "/to_uv_4x4.exr";
    std::filesystem::create_directories(RADIANT_TEST_OUTPUT);
    write_image(img, file);
    auto with = [&](Transform tr) {
        return texture("bitmap", {{"filename", PropertyType::String, file, {}},
                                  {"raw", PropertyType::Bool, true, {}},
                                  {"to_uv", PropertyType::Transform, tr, {}}});
    };
    struct Case {
        Transform to_uv;
        float value, du, dv;
    } cases[] = {{Transform(), 0.705f, 3.f, -2.2f},
                 {Transform::scale({2, 3, 1}), 0.289f, -6.32f, 7.56f},
                 {Transform::translate({0.1f, 0.2f, 0}) * Transform::rotate({0, 0, 1}, 30),
                  0.0941952f, 2.f, -0.306973f}};
    for (const Case &c : cases) {
        auto t = with(c.to_uv);
        EXPECT_NEAR(t->eval_1(at_uv(0.3f, 0.4f)), c.value, 1e-5);
        Vector2f g = t->eval_1_grad(at_uv(0.3f, 0.4f));
        EXPECT_NEAR(g.x, c.du, 1e-4);
        EXPECT_NEAR(g.y, c.dv, 1e-4);
    }
}

TEST(RawConstant, FloatsAndVectorsAsGiven) {
    // Mitsuba 3.9.1: a vector's eval is its components, its mean their average; an <rgb>
    // value is an error.
    auto v =
        texture("rawconstant", {{"value", PropertyType::Vector, Vector3f(0.5f, 0.25f, 1), {}}});
    EXPECT_EQ(v->eval(at_uv(0.1f, 0.2f)), Color(0.5f, 0.25f, 1));
    EXPECT_NEAR(v->mean().r + v->mean().g + v->mean().b, 1.75f, 1e-6);
    auto f = texture("rawconstant", {{"value", PropertyType::Float, -1.0, {}}});
    EXPECT_EQ(f->eval(at_uv(0.1f, 0.2f)), Color(-1));
    EXPECT_EQ(f->eval_1(at_uv(0.1f, 0.2f)), -1.f);
    EXPECT_THROW(texture("rawconstant", {color("value", 0.5f)}), Error);
    EXPECT_THROW(texture("rawconstant", {}), Error);
}

TEST(VolumeTexture, ReadsTheVolumeAtTheSurfacePoint) {
    // Mitsuba 3.9.1: the value of the nested volume at the point in world space, 0.75 without
    // one; a number or colour becomes a constant volume.
    SurfaceInteraction si = at_uv(0.3f, 0.7f);
    si.p = {0.2f, 0.5f, 0.8f};
    si.dp_du = {1, 0, 0}, si.dp_dv = {0, 1, 0};
    EXPECT_EQ(texture("volume", {})->eval(si), Color(0.75f));
    auto c = texture("volume", {{"volume", PropertyType::Color, Color(0.2f, 0.4f, 0.6f), {}}});
    EXPECT_EQ(c->eval(si), Color(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(c->eval_1_grad(si).x, 0.f);
    EXPECT_EQ(c->eval_1_grad(si).y, 0.f);

    Properties grid("gridvolume", {});
    grid.set({"filename",
              PropertyType::String,
              std::string(RADIANT_SOURCE_DIR) + "/scenes/volumes/colors.vol",
              {}});
    auto volume = std::static_pointer_cast<Volume>(
        PluginRegistry::instance().create("gridvolume", PluginKind::Volume, grid));
    Properties props("volume", {});
    props.set_object("volume", volume, {});
    auto t = std::static_pointer_cast<Texture>(
        PluginRegistry::instance().create("volume", PluginKind::Texture, props));
    // colors.vol's red channel grows along x, its green along y: so do the texture's values
    // as the point moves, whatever uv says.
    EXPECT_EQ(t->eval(si), volume->eval(si.p));
    Vector2f g = t->eval_1_grad(si);
    SurfaceInteraction right = si;
    right.p.x += 0.2f;
    EXPECT_GT(t->eval(right).r, t->eval(si).r);
    EXPECT_NE(g.x, 0.f);
    Color mean = t->mean(), max = *t->maximum();
    for (int k = 0; k < 3; ++k) {
        EXPECT_GT(mean[k], 0.1f);
        EXPECT_LT(mean[k], max[k]);
    }
}
