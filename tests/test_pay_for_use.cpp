// A scene pays only for what it uses: plugins it names, buffers it asks for, mesh attributes
// its files have.
#include "common.h"
#include "radiant/mesh.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace radiant;

namespace {

std::string obj_file(bool normals, bool uvs) {
    std::string text = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n";
    if (normals) text += "vn 0 0 1\n";
    if (uvs) text += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    std::string f = normals && uvs ? "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
                    : normals      ? "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
                    : uvs          ? "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n"
                                   : "f 1 2 3\nf 1 3 4\n";
    return test::write_temp(fmt::format("quad{}{}.obj", normals, uvs), text + f);
}

} // namespace

TEST(Needs, DiffuseSceneLoadsExactlyThePluginsItNames) {
    std::string xml = test::scene_xml(R"(<shape type="obj"><string name="filename" value=")" +
                                      obj_file(false, false) + R"("/>
        <bsdf type="diffuse"/><emitter type="area"/></shape>)");
    Scene scene(load_scene_string(xml));
    auto loaded = PluginRegistry::instance().loaded();
    std::sort(loaded.begin(), loaded.end());
    std::vector<std::string> expected = {"area",        "box", "diffuse", "hdrfilm",
                                         "independent", "obj", "path",    "perspective"};
    EXPECT_EQ(loaded, expected);
}

TEST(Needs, SecondMomentsOnlyWithMoment) {
    auto render = [](const std::string &integrator) {
        Scene scene(load_scene_string(test::scene_xml(
            "<shape type=\"sphere\"/><emitter type=\"constant\"/>", 8, 2, integrator)));
        scene.integrator().render(scene, {});
        return std::pair(scene.sensor().film().has_moments(),
                         scene.sensor().film().develop().channels.size());
    };
    EXPECT_EQ(render("<integrator type=\"path\"/>"), std::pair(false, size_t(3)));
    EXPECT_EQ(render(R"(<integrator type="moment"><integrator type="path"/></integrator>)"),
              std::pair(true, size_t(6)));
}

TEST(Needs, MeshesStoreNormalsAndUvsOnlyWhenTheFileHasThem) {
    // Per triangle: 4 vertices * 12 bytes / 2 triangles = 24 for positions, 12 for indices;
    // normals add 24, uvs 16. A file without normals gets Mitsuba's generated vertex normals
    // unless face_normals is set, which is how such a mesh stores none, and keeps a face frame
    // (24) instead.
    auto bytes = [](bool normals, bool uvs, bool face_normals = true) {
        auto objs = load_scene_string(
            test::scene_xml(R"(<shape type="obj"><string name="filename" value=")" +
                            obj_file(normals, uvs) + "\"/><boolean name=\"face_normals\" value=\"" +
                            (face_normals ? "true" : "false") + "\"/></shape>"));
        const Mesh *m = objs.shapes.at(0)->as_mesh();
        EXPECT_EQ(m->has_normals(), !face_normals);
        EXPECT_EQ(m->has_uvs(), uvs);
        return m->bytes_per_triangle();
    };
    EXPECT_FLOAT_EQ(bytes(false, false), 60.f);
    EXPECT_FLOAT_EQ(bytes(true, false, false), 60.f);
    EXPECT_FLOAT_EQ(bytes(false, false, false), 60.f);
    EXPECT_FLOAT_EQ(bytes(false, true), 76.f);
    EXPECT_FLOAT_EQ(bytes(true, true, false), 76.f);
    EXPECT_FLOAT_EQ(bytes(true, true), 76.f); // face_normals drops the file's normals too
}

TEST(Needs, ImageLibrariesOnlyForFormatsOtherThanExrAndPng) {
    std::string file = test::write_temp("images.xml", test::scene_xml(R"(<shape type="sphere"/>
        <emitter type="constant"/>)",
                                                                      4, 1));
    std::string dir = std::filesystem::path(file).parent_path().string();
    // The dynamic loader names every library it maps.
    auto exr = test::run_radiant("render " + file + " -q -o " + dir + "/a.exr", "LD_DEBUG=files ");
    ASSERT_EQ(exr.exit_code, 0) << exr.output;
    EXPECT_EQ(exr.output.find("libOpenImageIO"), std::string::npos);
    EXPECT_EQ(exr.output.find("libOpenColorIO"), std::string::npos);
    auto png = test::run_radiant("render " + file + " -q -o " + dir + "/a.png", "LD_DEBUG=files ");
    ASSERT_EQ(png.exit_code, 0) << png.output;
    EXPECT_NE(png.output.find("libOpenImageIO"), std::string::npos);
    EXPECT_NE(png.output.find("libOpenColorIO"), std::string::npos);
    // A PNG texture is read with libpng alone.
    std::string textured = test::write_temp(
        "textured.xml", test::scene_xml(fmt::format(R"(<shape type="sphere"><bsdf type="diffuse">
            <texture type="bitmap" name="reflectance"><string name="filename" value="{}"/>
            </texture></bsdf></shape><emitter type="constant"/>)",
                                                    dir + "/a.png"),
                                        4, 1));
    auto tex =
        test::run_radiant("render " + textured + " -q -o " + dir + "/b.exr", "LD_DEBUG=files ");
    ASSERT_EQ(tex.exit_code, 0) << tex.output;
    EXPECT_NE(tex.output.find("libpng"), std::string::npos);
    EXPECT_EQ(tex.output.find("libOpenImageIO"), std::string::npos);
}

TEST(Needs, MpiOnlyUnderAnMpiLauncher) {
    std::string file = test::write_temp("plain.xml", test::scene_xml(R"(<shape type="sphere"/>
        <emitter type="constant"/>)",
                                                                     4, 1));
    std::string dir = std::filesystem::path(file).parent_path().string();
    auto plain =
        test::run_radiant("render " + file + " -q -o " + dir + "/plain.exr", "LD_DEBUG=files ");
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_EQ(plain.output.find("libradiant-mpi"), std::string::npos);
    EXPECT_EQ(plain.output.find("libmpi"), std::string::npos);
}
