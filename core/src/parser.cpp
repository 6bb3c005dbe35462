#include "radiant/parser.h"
#include "radiant/bsdf.h"
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "spectrum.h"

#include <pugixml.hpp>

#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace radiant {

namespace {

struct File {
    std::string name;
    fs::path dir;
    std::vector<size_t> line_starts;
    pugi::xml_document doc;

    SourceLocation loc(size_t offset) const {
        auto it = std::upper_bound(line_starts.begin(), line_starts.end(), offset);
        size_t line = size_t(it - line_starts.begin());
        return {name, int(line), int(offset - line_starts[line - 1] + 1)};
    }
    SourceLocation loc(pugi::xml_node n) const {
        // offset_debug points at the element name; report the '<' before it.
        ptrdiff_t off = n.offset_debug();
        return loc(size_t(off > 0 ? off - 1 : 0));
    }
};

class Parser {
public:
    explicit Parser(const ParserOptions &opts) : m_opts(opts) {
        for (auto &[k, v] : opts.defines) m_params[k] = v;
    }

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

    void check_attributes(const File &f, pugi::xml_node n,
                          std::initializer_list<const char *> allowed) {
        for (pugi::xml_attribute a : n.attributes()) {
            bool ok = false;
            for (const char *name : allowed) ok |= std::string(a.name()) == name;
            if (!ok)
                throw Error(fmt::format("<{}> has no attribute '{}'", n.name(), a.name()),
                            f.loc(n));
        }
    }

    /// An attribute with $name parameters substituted.
    std::string attr(const File &f, pugi::xml_node n, const char *name, bool required = true) {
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

    std::vector<double> numbers(const File &f, pugi::xml_node n, const std::string &s) {
        std::vector<double> v;
        const char *p = s.data(), *end = s.data() + s.size();
        while (p < end) {
            while (p < end && (std::isspace((unsigned char)*p) || *p == ',')) ++p;
            if (p == end) break;
            double x;
            auto [q, ec] = std::from_chars(p, end, x);
            if (ec != std::errc() || (q < end && !std::isspace((unsigned char)*q) && *q != ','))
                throw Error(fmt::format("'{}' is not a list of numbers", s), f.loc(n));
            v.push_back(x);
            p = q;
        }
        return v;
    }

    Vector3f vec3(const File &f, pugi::xml_node n, float def) {
        if (n.attribute("value")) {
            auto v = numbers(f, n, attr(f, n, "value"));
            if (v.size() == 1) return Vector3f(float(v[0]));
            if (v.size() != 3)
                throw Error(fmt::format("<{}> needs 1 or 3 values, got {}", n.name(), v.size()),
                            f.loc(n));
            return {float(v[0]), float(v[1]), float(v[2])};
        }
        Vector3f r(def);
        const char *axes[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i)
            if (n.attribute(axes[i])) {
                auto v = numbers(f, n, attr(f, n, axes[i]));
                if (v.size() != 1) throw Error("expected one number", f.loc(n));
                r[i] = float(v[0]);
            }
        return r;
    }

    Transform parse_transform(const File &f, pugi::xml_node node) {
        Transform t;
        for (pugi::xml_node c : node.children()) {
            if (c.type() != pugi::node_element) continue;
            std::string tag = c.name();
            Transform op;
            if (tag == "translate") {
                check_attributes(f, c, {"value", "x", "y", "z"});
                op = Transform::translate(vec3(f, c, 0));
            } else if (tag == "scale") {
                check_attributes(f, c, {"value", "x", "y", "z"});
                op = Transform::scale(vec3(f, c, 1));
            } else if (tag == "rotate") {
                check_attributes(f, c, {"value", "x", "y", "z", "angle"});
                auto angle = numbers(f, c, attr(f, c, "angle"));
                if (angle.size() != 1) throw Error("rotate needs one angle", f.loc(c));
                try {
                    op = Transform::rotate(vec3(f, c, 0), float(angle[0]));
                } catch (const Error &e) {
                    throw Error(e.message(), f.loc(c));
                }
            } else if (tag == "matrix") {
                check_attributes(f, c, {"value"});
                auto v = numbers(f, c, attr(f, c, "value"));
                if (v.size() != 16 && v.size() != 9)
                    throw Error(fmt::format("matrix needs 16 or 9 values, got {}", v.size()),
                                f.loc(c));
                Matrix4 m = Matrix4::identity();
                int n = v.size() == 16 ? 4 : 3;
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j) m.m[i][j] = v[i * n + j];
                try {
                    op = Transform(m);
                } catch (const Error &e) {
                    throw Error(e.message(), f.loc(c));
                }
            } else if (tag == "lookat") {
                check_attributes(f, c, {"origin", "target", "up"});
                auto vec = [&](const char *a, bool req) -> Vector3f {
                    if (!req && !c.attribute(a)) return {0, 1, 0};
                    auto v = numbers(f, c, attr(f, c, a));
                    if (v.size() != 3) throw Error(fmt::format("'{}' needs 3 values", a), f.loc(c));
                    return {float(v[0]), float(v[1]), float(v[2])};
                };
                try {
                    op = Transform::look_at(vec("origin", true), vec("target", true),
                                            vec("up", false));
                } catch (const Error &e) {
                    throw Error(e.message(), f.loc(c));
                }
            } else {
                throw Error(fmt::format("<{}> is not a transform operation", tag), f.loc(c));
            }
            t = op * t;
        }
        return t;
    }

    Color parse_spectrum(const File &f, pugi::xml_node n) {
        if (n.attribute("filename")) throw Error("spectrum files are not supported yet", f.loc(n));
        std::string s = attr(f, n, "value");
        if (s.find(':') == std::string::npos) {
            auto v = numbers(f, n, s);
            if (v.size() != 1) throw Error("a uniform spectrum takes one value", f.loc(n));
            return Color(float(v[0]));
        }
        std::vector<float> wl, val;
        std::string item;
        std::stringstream ss(s);
        while (std::getline(ss, item, ',')) {
            size_t colon = item.find(':');
            if (colon == std::string::npos)
                throw Error(fmt::format("'{}' is not wavelength:value", item), f.loc(n));
            auto a = numbers(f, n, item.substr(0, colon)),
                 b = numbers(f, n, item.substr(colon + 1));
            if (a.size() != 1 || b.size() != 1)
                throw Error(fmt::format("'{}' is not wavelength:value", item), f.loc(n));
            if (!wl.empty() && a[0] <= wl.back())
                throw Error("spectrum wavelengths must increase", f.loc(n));
            wl.push_back(float(a[0])), val.push_back(float(b[0]));
        }
        if (wl.size() < 2) throw Error("a spectrum needs at least two wavelengths", f.loc(n));
        Color c = spectrum_to_rgb(wl, val);
        // Outside the sRGB gamut some components go negative; Mitsuba clamps them too.
        if (c.r < 0 || c.g < 0 || c.b < 0) {
            warn("{}: spectrum is outside the sRGB gamut, negative components clamped to 0",
                 f.loc(n).str());
            for (int k = 0; k < 3; ++k) c[k] = std::max(c[k], 0.f);
        }
        return c;
    }

    fs::path resolve(const std::string &file) {
        fs::path p(file);
        if (p.is_absolute()) return p;
        for (auto it = m_search.rbegin(); it != m_search.rend(); ++it)
            if (fs::exists(*it / p)) return *it / p;
        return m_search.empty() ? p : m_search.front() / p;
    }

    /// Parses a property element into `props`; returns false when `n` is not one.
    bool parse_property(const File &f, pugi::xml_node n, Properties &props) {
        std::string tag = n.name();
        Property p;
        p.loc = f.loc(n);
        auto value = [&] { return attr(f, n, "value"); };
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
            if (attr(f, n, "name") == "filename") s = resolve(s).string();
            p.type = PropertyType::String, p.value = s;
        } else if (tag == "point" || tag == "vector") {
            check_attributes(f, n, {"name", "value", "x", "y", "z"});
            p.type = tag == "point" ? PropertyType::Point : PropertyType::Vector;
            p.value = vec3(f, n, 0);
        } else if (tag == "rgb") {
            check_attributes(f, n, {"name", "value"});
            Vector3f v = vec3(f, n, 0);
            p.type = PropertyType::Color, p.value = Color(v.x, v.y, v.z);
        } else if (tag == "spectrum") {
            check_attributes(f, n, {"name", "value", "filename"});
            p.type = PropertyType::Color, p.value = parse_spectrum(f, n);
        } else if (tag == "transform") {
            check_attributes(f, n, {"name"});
            p.type = PropertyType::Transform, p.value = parse_transform(f, n);
        } else {
            return false;
        }
        p.name = attr(f, n, "name");
        props.set(std::move(p));
        return true;
    }

    ObjectPtr parse_object(const File &f, pugi::xml_node n, PluginKind kind) {
        check_attributes(f, n, {"type", "id", "name"});
        std::string type = attr(f, n, "type"), id = attr(f, n, "id", false);
        bool replace =
            kind == PluginKind::Integrator && !m_opts.integrator.empty() && m_integrator_depth == 0;
        if (replace) type = m_opts.integrator;
        Properties props(type, f.loc(n));
        if (!replace) {
            m_integrator_depth += kind == PluginKind::Integrator;
            parse_children(f, n, props);
            m_integrator_depth -= kind == PluginKind::Integrator;
        }
        ObjectPtr obj = PluginRegistry::instance().create(type, kind, props, id);
        if (kind == PluginKind::Shape) {
            auto shape = std::static_pointer_cast<Shape>(obj);
            if (!shape->bsdf())
                shape->set_bsdf(default_bsdf(f.loc(n), shape->emitter() != nullptr));
            if (shape->emitter() && !(shape->surface_area() > 0))
                throw Error("this shape carries an emitter but has zero surface area", f.loc(n),
                            type);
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
                std::string id = attr(f, c, "id");
                auto it = m_ids.find(id);
                if (it == m_ids.end())
                    throw Error(fmt::format("<ref> to unknown id '{}'", id), f.loc(c));
                props.set_object(attr(f, c, "name", false), it->second, f.loc(c));
            } else if (kind_from_tag(tag, kind)) {
                props.set_object(attr(f, c, "name", false), parse_object(f, c, kind), f.loc(c));
            } else {
                throw Error(fmt::format("unknown element <{}>", tag), f.loc(c));
            }
        }
    }

    void parse_scene_children(File &f, pugi::xml_node root) {
        for (pugi::xml_node c : root.children()) {
            if (c.type() != pugi::node_element) continue;
            std::string tag = c.name();
            PluginKind kind;
            if (tag == "default") {
                check_attributes(f, c, {"name", "value"});
                std::string name = attr(f, c, "name");
                if (!m_params.count(name)) m_params[name] = attr(f, c, "value");
            } else if (tag == "path") {
                check_attributes(f, c, {"value"});
                fs::path p = attr(f, c, "value");
                m_search.push_back(p.is_absolute() ? p : f.dir / p);
            } else if (tag == "include") {
                check_attributes(f, c, {"filename"});
                fs::path file = resolve(attr(f, c, "filename"));
                std::ifstream in(file, std::ios::binary);
                if (!in)
                    throw Error(fmt::format("cannot read included file '{}'", file.string()),
                                f.loc(c));
                std::string text((std::istreambuf_iterator<char>(in)), {});
                File &inc = load(text, file.string(), file.parent_path());
                pugi::xml_node r = inc.doc.document_element();
                if (std::string(r.name()) != "scene")
                    throw Error("an included file must have a <scene> root", inc.loc(r));
                parse_scene_children(inc, r);
            } else if (kind_from_tag(tag, kind)) {
                add_top_level(f, c, kind, parse_object(f, c, kind));
            } else {
                throw Error(fmt::format("unknown element <{}>", tag), f.loc(c));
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
            if (m_scene.sensor)
                throw Error("more than one <sensor> is not supported yet", f.loc(n));
            m_scene.sensor = std::static_pointer_cast<Sensor>(obj);
            break;
        case PluginKind::Shape:
            m_scene.shapes.push_back(std::static_pointer_cast<Shape>(obj));
            break;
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
        if (!m_scene.sensor)
            m_scene.sensor = std::static_pointer_cast<Sensor>(
                reg.create("perspective", PluginKind::Sensor, Properties("perspective", loc)));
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
    std::vector<std::unique_ptr<File>> m_files;
    std::shared_ptr<BSDF> m_default_bsdf[2];
    SceneObjects m_scene;
    int m_integrator_depth = 0;
};

} // namespace

SceneObjects load_scene_file(const fs::path &file, const ParserOptions &opts) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read scene file '{}'", file.string()));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    fs::path dir = fs::absolute(file).parent_path();
    return Parser(opts).parse(text, file.string(), dir);
}

SceneObjects load_scene_string(const std::string &xml, const ParserOptions &opts,
                               const std::string &name, const fs::path &base_dir) {
    return Parser(opts).parse(xml, name, base_dir.empty() ? fs::current_path() : base_dir);
}

} // namespace radiant
