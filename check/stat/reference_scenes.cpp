#include "stat/reference_scenes.h"

#include "radiant/error.h"
#include "radiant/integrator.h"
#include "radiant/parser.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"
#include "radiant/sensor.h"

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace radiant::test {

fs::path reference_root() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        fs::path installed = exe.parent_path().parent_path() / "share" / "radiant";
        if (fs::exists(installed / "scenes/validation/list.txt")) return installed;
    }
    fs::path source = RADIANT_SOURCE_DIR;
    if (fs::exists(source / "scenes/validation/list.txt")) return source;
    return {};
}

/// The type of the first <integrator> of `s`'s scene file.
static std::string first_integrator_type(const fs::path &root, const RefScene &s) {
    std::ifstream in(root / s.file);
    std::string xml((std::istreambuf_iterator<char>(in)), {});
    const std::string tag = "<integrator type=\"";
    size_t pos = xml.find(tag);
    if (pos == std::string::npos) throw Error(fmt::format("{} names no integrator", s.file));
    pos += tag.size();
    return xml.substr(pos, xml.find('"', pos) - pos);
}

std::vector<RefScene> read_reference_list(const fs::path &root) {
    std::vector<RefScene> list;
    std::ifstream in(root / "scenes/validation/list.txt");
    std::string line;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        RefScene s;
        if (!(words >> s.name >> s.file)) continue;
        for (std::string kv; words >> kv;) {
            if (kv.rfind("!spp=", 0) == 0)
                s.test_spp = uint32_t(std::stoul(kv.substr(5)));
            else if (kv.rfind("!ref=", 0) == 0)
                s.reference = kv.substr(5);
            else if (kv.rfind("!integrator=", 0) == 0)
                s.integrator = kv.substr(12);
            else if (kv[0] == '!')
                s.flags.insert(kv.substr(1));
            else
                s.defines[kv.substr(0, kv.find('='))] = kv.substr(kv.find('=') + 1);
        }
        if (s.flags.count("own-integrator")) s.integrator = first_integrator_type(root, s);
        if (!s.flags.count("speed-only")) list.push_back(s);
    }
    return list;
}

Estimate render_reference_scene(const fs::path &root, const RefScene &s,
                                const std::map<std::string, std::string> &defines,
                                const std::string &from, const std::string &to, uint32_t spp,
                                uint32_t seed, bool moments) {
    std::ifstream in(root / s.file);
    std::string xml((std::istreambuf_iterator<char>(in)), {});
    // !integrator=NAME: the first integrator element names NAME instead.
    if (std::string named = s.integrator.empty() ? s.integrator : first_integrator_type(root, s);
        named != s.integrator) {
        const std::string tag = "<integrator type=\"";
        xml.replace(xml.find(tag + named + '"'), tag.size() + named.size(), tag + s.integrator);
    }
    if (!from.empty()) {
        size_t pos = xml.find(from);
        if (pos == std::string::npos)
            throw Error(fmt::format("{} has no '{}' to replace", s.file, from));
        xml.replace(pos, from.size(), to);
    }
    ParserOptions opts;
    opts.defines = s.defines;
    for (auto &[k, v] : defines) opts.defines[k] = v;
    opts.spp = spp;
    opts.seed = seed;
    SceneObjects objs = load_scene_string(xml, opts, s.file, (root / s.file).parent_path());
    if (moments) {
        Properties props("moment", {});
        props.set_object("", objs.integrator, {});
        objs.integrator = std::static_pointer_cast<Integrator>(
            PluginRegistry::instance().create("moment", PluginKind::Integrator, props));
    }
    Scene scene(std::move(objs));
    scene.integrator().preprocess(scene, {});
    scene.integrator().render(scene, {});
    return make_estimate(scene.sensor().film().develop(), nullptr, moments ? spp : 0);
}

std::string scene_integrator(const RefScene &s) {
    if (!s.integrator.empty()) return s.integrator;
    return s.flags.count("volpath") ? "volpath" : "path";
}

std::string integrator_tag(const RefScene &s) {
    return fmt::format("<integrator type=\"{}\">", scene_integrator(s));
}

Estimate read_reference(const fs::path &root, const RefScene &s) {
    const std::string &name = s.reference.empty() ? s.name : s.reference;
    return read_estimate((root / "scenes/refs" / (name + ".exr")).string(),
                         (root / "scenes/refs" / (name + "-var.exr")).string(), 0);
}

} // namespace radiant::test
