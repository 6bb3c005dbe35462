#include "radiant/parser.h"
#include "mitsuba_plugins.h"
#include "radiant/bsdf.h"
#include "radiant/logging.h"
#include "radiant/plugin_registry.h"
#include "spectrum.h"
#include "xml_values.h"

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace radiant {

namespace {

using namespace xml;

class Parser : public xml::AttrReader {
public:
    explicit Parser(const ParserOptions &opts) : m_opts(opts) {
        for (auto &[k, v] : opts.defines) m_params[k] = v;
    }

    /// Every file the scene names (includes, meshes, textures, spectra), in the order read.
    std::vector<fs::path> inputs;

    SceneObjects parse(const std::string &text, const std::string &name, const fs::path &dir) {
        File &f = load(text, name, dir);
        pugi::xml_node root = f.doc.document_element();
        if (std::string(root.name()) != "scene")
            throw Error(fmt::format("root element is <{}>, expected <scene>", root.name()),
                        f.loc(root));
        check_attributes(f, root, {"version"});
        if (!root.attribute("version"))
            throw Error("<scene> needs a version attribute", f.loc(root));
        m_search.push_back(dir);
        parse_scene_children(f, root);
        return finish(f.loc(root));
    }

private:
    File &load(const std::string &text, const std::string &name, const fs::path &dir) {
        if (m_files.size() > 64) throw Error("too many nested <include>s", {name});
        auto f = std::make_unique<File>();
        f->name = name, f->dir = dir;
        f->line_starts.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') f->line_starts.push_back(i + 1);
        pugi::xml_parse_result r = f->doc.load_buffer(text.data(), text.size());
        if (!r)
            throw Error(fmt::format("XML syntax error: {}", r.description()),
                        f->loc(size_t(std::max<ptrdiff_t>(r.offset, 0))));
        m_files.push_back(std::move(f));
        return *m_files.back();
    }

    /// An attribute with $name parameters substituted.
    std::string operator()(const File &f, pugi::xml_node n, const char *name,
                           bool required = true) const override {
        pugi::xml_attribute a = n.attribute(name);
        if (!a) {
            if (required)
                throw Error(fmt::format("<{}> needs a '{}' attribute", n.name(), name), f.loc(n));
            return {};
        }
        std::string s = a.value(), out;
        for (size_t i = 0; i < s.size(); ++i) {
            if (s[i] != '$') {
                out += s[i];
                continue;
            }
            size_t j = i + 1;
            while (j < s.size() && (std::isalnum((unsigned char)s[j]) || s[j] == '_')) ++j;
            std::string key = s.substr(i + 1, j - i - 1);
            auto it = m_params.find(key);
            if (key.empty() || it == m_params.end())
                throw Error(fmt::format("undefined parameter '${}' (give it with <default> or "
                                        "-D {}=...)",
                                        key, key),
                            f.loc(n));
            out += it->second;
            i = j - 1;
        }
        return out;
    }

    fs::path resolve(const std::string &file) {
        fs::path p(file);
        if (!p.is_absolute()) {
            auto it = std::find_if(m_search.rbegin(), m_search.rend(),
                                   [&](const fs::path &dir) { return fs::exists(dir / p); });
            p = it != m_search.rend() ? *it / p : m_search.empty() ? p : m_search.front() / p;
        }
        inputs.push_back(p);
        return p;
    }

    /// Parses a property element into `props`; returns false when `n` is not one.
    bool parse_property(const File &f, pugi::xml_node n, Properties &props) {
        std::string tag = n.name();
        Property p;
        p.loc = f.loc(n);
        auto value = [&] { return (*this)(f, n, "value"); };
        auto one_number = [&] {
            auto v = numbers(f, n, value());
            if (v.size() != 1) throw Error(fmt::format("<{}> takes one number", tag), p.loc);
            return v[0];
        };
        if (tag == "integer") {
            check_attributes(f, n, {"name", "value"});
            std::string s = value();
            int64_t i;
            auto [q, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
            if (ec != std::errc() || q != s.data() + s.size())
                throw Error(fmt::format("'{}' is not an integer", s), p.loc);
            p.type = PropertyType::Integer, p.value = i;
        } else if (tag == "float") {
            check_attributes(f, n, {"name", "value"});
            p.type = PropertyType::Float, p.value = one_number();
        } else if (tag == "boolean") {
            check_attributes(f, n, {"name", "value"});
            std::string s = value();
            if (s != "true" && s != "false")
                throw Error(fmt::format("'{}' is not a boolean (true or false)", s), p.loc);
            p.type = PropertyType::Bool, p.value = s == "true";
        } else if (tag == "string") {
            check_attributes(f, n, {"name", "value"});
            std::string s = value();
            if ((*this)(f, n, "name") == "filename") s = resolve(s).string();
            p.type = PropertyType::String, p.value = s;
        } else if (tag == "point" || tag == "vector") {
            check_attributes(f, n, {"name", "value", "x", "y", "z"});
            p.type = tag == "point" ? PropertyType::Point : PropertyType::Vector;
            p.value = vec3(f, n, 0, *this);
        } else if (tag == "rgb") {
            check_attributes(f, n, {"name", "value"});
            Vector3f v = vec3(f, n, 0, *this);
            p.type = PropertyType::Color, p.value = Color(v.x, v.y, v.z);
        } else if (tag == "spectrum" && n.attribute("type")) {
            std::string type = (*this)(f, n, "type");
            if (!is_spectrum_type(type)) throw unknown_element(f, n);
            check_attributes(f, n, {"type", "name"});
            Properties sp(type, p.loc);
            parse_children(f, n, sp);
            bool clamped = false;
            Color c = spectrum_type_to_rgb(
                sp,
                spectrum_use((*this)(f, n, "name"), std::string(n.parent().name()) == "emitter"),
                &clamped);
            sp.check_unused(PluginRegistry::instance().lenient(),
                            [](const std::string &msg) { warn("{}", msg); });
            if (clamped)
                warn("{}: {} spectrum is outside the sRGB gamut or above 1; clamped to ({}, {}, "
                     "{}) as Mitsuba clamps",
                     p.loc.str(), type, c.r, c.g, c.b);
            p.type = PropertyType::Color, p.value = c;
        } else if (tag == "spectrum") {
            check_attributes(f, n, {"name", "value", "filename"});
            // Mitsuba reads a spectrum directly inside an <emitter> as an emission spectrum.
            SpectrumUse use =
                spectrum_use((*this)(f, n, "name"), std::string(n.parent().name()) == "emitter");
            fs::path file;
            if (n.attribute("filename")) file = resolve((*this)(f, n, "filename"));
            p.type = PropertyType::Color, p.value = parse_spectrum(f, n, *this, int(use), file);
        } else if (tag == "transform") {
            check_attributes(f, n, {"name"});
            p.type = PropertyType::Transform, p.value = parse_transform(f, n, *this);
        } else {
            return false;
        }
        p.name = (*this)(f, n, "name");
        props.set(std::move(p));
        return true;
    }

    ObjectPtr parse_object(const File &f, pugi::xml_node n, PluginKind kind) {
        // Objects nest by recursion; a bound keeps a hostile file from overflowing the stack
        // (Mitsuba scenes nest a handful of levels: shape, bsdf, texture, ...).
        if (m_object_depth == max_object_depth)
            throw Error(fmt::format("objects are nested more than {} deep", max_object_depth),
                        f.loc(n));
        check_attributes(f, n, {"type", "id", "name"});
        std::string type = (*this)(f, n, "type"), id = (*this)(f, n, "id", false);
        bool replace =
            kind == PluginKind::Integrator && !m_opts.integrator.empty() && m_integrator_depth == 0;
        if (replace) type = m_opts.integrator;
        Properties props(type, f.loc(n));
        m_integrator_depth += kind == PluginKind::Integrator;
        ++m_object_depth;
        parse_children(f, n, props);
        --m_object_depth;
        m_integrator_depth -= kind == PluginKind::Integrator;
        // A replacing integrator keeps the parameters it shares with the scene's (max_depth,
        // hide_emitters); the others belonged to another plugin and are only warned about.
        ObjectPtr obj = PluginRegistry::instance().create(type, kind, props, id, replace);
        if (kind == PluginKind::Shape) {
            auto shape = std::static_pointer_cast<Shape>(obj);
            if (!shape->bsdf())
                shape->set_bsdf(default_bsdf(f.loc(n), shape->emitter() != nullptr));
            if (shape->emitter() && !(shape->surface_area() > 0))
                throw Error("this shape carries an emitter but has zero surface area", f.loc(n),
                            type);
            if (shape->bsdf()->bssrdf() && !m_subsurface)
                m_subsurface = Subsurface{f.loc(n), type, shape->bsdf()->plugin_name()};
        }
        if (!id.empty()) {
            if (m_ids.count(id)) throw Error(fmt::format("id '{}' is used twice", id), f.loc(n));
            m_ids[id] = obj;
        }
        return obj;
    }

    void parse_children(const File &f, pugi::xml_node node, Properties &props) {
        for (pugi::xml_node c : node.children()) {
            if (c.type() != pugi::node_element) continue;
            if (parse_property(f, c, props)) continue;
            std::string tag = c.name();
            PluginKind kind;
            if (tag == "ref") {
                check_attributes(f, c, {"id", "name"});
                std::string id = (*this)(f, c, "id");
                auto it = m_ids.find(id);
                if (it == m_ids.end())
                    throw Error(fmt::format("<ref> to unknown id '{}'", id), f.loc(c));
                props.set_object((*this)(f, c, "name", false), it->second, f.loc(c));
            } else if (kind_from_tag(tag, kind)) {
                props.set_object((*this)(f, c, "name", false), parse_object(f, c, kind), f.loc(c));
            } else {
                throw unknown_element(f, c);
            }
        }
    }

    /// The error for an element radiant does not know; a Mitsuba 3 object radiant lacks (a
    /// <medium>, a <spectrum type=...>) is named with the page that lists what is supported.
    Error unknown_element(const File &f, pugi::xml_node c) const {
        std::string tag = c.name(), type = (*this)(f, c, "type", false);
        const char *mitsuba_tag = type.empty() ? nullptr : mitsuba_plugin_tag(type);
        if (mitsuba_tag && tag == mitsuba_tag)
            return Error(fmt::format("the Mitsuba 3 {} plugin '{}' is not supported by radiant "
                                     "yet; docs/scene-format.md (section \"Mitsuba 3 plugins\") "
                                     "lists every Mitsuba 3 plugin and what radiant supports",
                                     tag, type),
                         f.loc(c));
        return Error(fmt::format("unknown element <{}>", tag), f.loc(c));
    }

    void parse_scene_children(File &f, pugi::xml_node root) {
        for (pugi::xml_node c : root.children()) {
            if (c.type() != pugi::node_element) continue;
            std::string tag = c.name();
            PluginKind kind;
            if (tag == "default") {
                check_attributes(f, c, {"name", "value"});
                std::string name = (*this)(f, c, "name");
                if (!m_params.count(name)) m_params[name] = (*this)(f, c, "value");
            } else if (tag == "path") {
                check_attributes(f, c, {"value"});
                fs::path p = (*this)(f, c, "value");
                m_search.push_back(p.is_absolute() ? p : f.dir / p);
            } else if (tag == "include") {
                check_attributes(f, c, {"filename"});
                fs::path file = resolve((*this)(f, c, "filename"));
                fs::path self = fs::weakly_canonical(f.name);
                if (fs::weakly_canonical(file) == self ||
                    std::find(m_including.begin(), m_including.end(), fs::weakly_canonical(file)) !=
                        m_including.end())
                    throw Error(
                        fmt::format("<include> cycle: '{}' is already being read", file.string()),
                        f.loc(c));
                std::ifstream in(file, std::ios::binary);
                if (!in)
                    throw Error(fmt::format("cannot read included file '{}'", file.string()),
                                f.loc(c));
                std::string text((std::istreambuf_iterator<char>(in)), {});
                File &inc = load(text, file.string(), file.parent_path());
                pugi::xml_node r = inc.doc.document_element();
                if (std::string(r.name()) != "scene")
                    throw Error("an included file must have a <scene> root", inc.loc(r));
                m_including.push_back(self);
                parse_scene_children(inc, r);
                m_including.pop_back();
            } else if (kind_from_tag(tag, kind)) {
                add_top_level(f, c, kind, parse_object(f, c, kind));
            } else {
                throw unknown_element(f, c);
            }
        }
    }

    void add_top_level(const File &f, pugi::xml_node n, PluginKind kind, ObjectPtr obj) {
        switch (kind) {
        case PluginKind::Integrator:
            if (m_scene.integrator) throw Error("a scene takes one <integrator>", f.loc(n));
            m_scene.integrator = std::static_pointer_cast<Integrator>(obj);
            break;
        case PluginKind::Sensor:
            m_scene.sensors.push_back(std::static_pointer_cast<Sensor>(obj));
            break;
        case PluginKind::Shape: {
            auto shape = std::static_pointer_cast<Shape>(obj);
            if (shape->sensor()) m_scene.sensors.push_back(shape->sensor());
            // A shapegroup only shows through instances that <ref> it.
            if (!shape->group_shapes()) m_scene.shapes.push_back(shape);
            break;
        }
        case PluginKind::Emitter: {
            auto em = std::static_pointer_cast<Emitter>(obj);
            if (em->flags() & EmitterSurface)
                throw Error(
                    fmt::format("emitter '{}' must be nested in a <shape>", em->plugin_name()),
                    f.loc(n));
            m_scene.emitters.push_back(em);
            break;
        }
        case PluginKind::BSDF:
        case PluginKind::Texture:
        case PluginKind::Medium:
        case PluginKind::PhaseFunction:
        case PluginKind::Volume:
            if (obj->id().empty())
                throw Error(
                    fmt::format("a top-level <{}> needs an id to be referenced", kind_tag(kind)),
                    f.loc(n));
            break;
        default:
            throw Error(fmt::format("a <{}> cannot appear at the top of a scene", kind_tag(kind)),
                        f.loc(n));
        }
    }

    /// Mitsuba's default material for shapes that name none: diffuse, and black on emitters
    /// so that a light does not also reflect.
    std::shared_ptr<BSDF> default_bsdf(const SourceLocation &loc, bool emitter) {
        std::shared_ptr<BSDF> &bsdf = m_default_bsdf[emitter];
        if (!bsdf) {
            Properties props("diffuse", loc);
            if (emitter) props.set({"reflectance", PropertyType::Float, 0.0, loc});
            bsdf = std::static_pointer_cast<BSDF>(
                PluginRegistry::instance().create("diffuse", PluginKind::BSDF, props));
        }
        return bsdf;
    }

    SceneObjects finish(const SourceLocation &loc) {
        auto &reg = PluginRegistry::instance();
        if (!m_scene.integrator) {
            std::string type = m_opts.integrator.empty() ? "path" : m_opts.integrator;
            m_scene.integrator = std::static_pointer_cast<Integrator>(
                reg.create(type, PluginKind::Integrator, Properties(type, loc)));
        }
        if (m_scene.sensors.empty())
            m_scene.sensors.push_back(std::static_pointer_cast<Sensor>(
                reg.create("perspective", PluginKind::Sensor, Properties("perspective", loc))));
        if (m_opts.sensor < 0 || size_t(m_opts.sensor) >= m_scene.sensors.size())
            throw Error(fmt::format("sensor {} was asked for, but the scene has {} (numbered from "
                                    "0 in file order)",
                                    m_opts.sensor, m_scene.sensors.size()),
                        loc);
        m_scene.sensor = m_scene.sensors[size_t(m_opts.sensor)];
        // Every scene passes here with its final integrator: one that ignores BSSRDFs would
        // render the material as its bare boundary (a clear dielectric) without a word.
        if (m_subsurface && !m_scene.integrator->supports_subsurface())
            throw Error(fmt::format("integrator '{}' does not render subsurface scattering (bsdf "
                                    "'{}' of this {}); use path, photonmapper or sppm",
                                    m_scene.integrator->plugin_name(), m_subsurface->bsdf,
                                    m_subsurface->shape),
                        m_subsurface->loc);
        Sampler &s = m_scene.sensor->sampler();
        if (m_opts.spp >= 0) s.set_sample_count(uint32_t(m_opts.spp));
        if (m_opts.seed >= 0) s.set_seed(uint64_t(m_opts.seed));
        if (s.sample_count() == 0) throw Error("sample_count must be at least 1", loc);
        return std::move(m_scene);
    }

    ParserOptions m_opts;
    std::map<std::string, std::string> m_params;
    std::map<std::string, ObjectPtr> m_ids;
    std::vector<fs::path> m_search;
    /// Files whose <include>s are being read, outermost first (to report cycles).
    std::vector<fs::path> m_including;
    std::vector<std::unique_ptr<File>> m_files;
    std::shared_ptr<BSDF> m_default_bsdf[2];
    /// The first shape whose material has a BSSRDF, for the integrator's refusal.
    struct Subsurface {
        SourceLocation loc;
        std::string shape, bsdf;
    };
    std::optional<Subsurface> m_subsurface;
    SceneObjects m_scene;
    int m_integrator_depth = 0;
    static constexpr int max_object_depth = 100;
    int m_object_depth = 0;
};

} // namespace

SceneObjects load_scene_file(const fs::path &file, const ParserOptions &opts,
                             std::vector<fs::path> *inputs) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read scene file '{}'", file.string()));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    fs::path dir = fs::absolute(file).parent_path();
    Parser parser(opts);
    SceneObjects objects = parser.parse(text, file.string(), dir);
    if (inputs) {
        *inputs = {file};
        inputs->insert(inputs->end(), parser.inputs.begin(), parser.inputs.end());
    }
    return objects;
}

SceneObjects load_scene_string(const std::string &xml, const ParserOptions &opts,
                               const std::string &name, const fs::path &base_dir) {
    return Parser(opts).parse(xml, name, base_dir.empty() ? fs::current_path() : base_dir);
}

} // namespace radiant
