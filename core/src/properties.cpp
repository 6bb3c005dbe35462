#include "radiant/properties.h"
#include "radiant/texture.h"
#include "radiant/volume.h"

#include <algorithm>
#include <cmath>

namespace radiant {

const char *type_name(PropertyType t) {
    switch (t) {
    case PropertyType::Bool:
        return "boolean";
    case PropertyType::Integer:
        return "integer";
    case PropertyType::Float:
        return "float";
    case PropertyType::String:
        return "string";
    case PropertyType::Point:
        return "point";
    case PropertyType::Vector:
        return "vector";
    case PropertyType::Color:
        return "rgb";
    case PropertyType::Transform:
        return "transform";
    case PropertyType::Object:
        return "object";
    }
    return "?";
}

Error Properties::error(const std::string &name, const std::string &msg) const {
    const Property *p = find(name);
    return Error(msg, p ? p->loc : m_loc, m_plugin);
}

void Properties::set(Property p) {
    if (const Property *old = find(p.name))
        throw Error(
            fmt::format("parameter '{}' is given twice (first at {})", p.name, old->loc.str()),
            p.loc, m_plugin);
    m_entries.push_back(std::move(p));
}

void Properties::set_object(std::string name, ObjectPtr obj, SourceLocation loc) {
    if (name.empty()) name = fmt::format("_arg_{}", m_unnamed++);
    set(Property{std::move(name), PropertyType::Object, std::move(obj), std::move(loc)});
}

const Property *Properties::find(const std::string &name) const {
    for (const Property &p : m_entries)
        if (p.name == name) return &p;
    return nullptr;
}

const Property &Properties::require(const std::string &name, PropertyType t) const {
    const Property *p = find(name);
    if (!p) throw Error(fmt::format("missing required parameter '{}'", name), m_loc, m_plugin);
    if (p->type != t)
        throw Error(fmt::format("parameter '{}' has type {}, expected {}", name, type_name(p->type),
                                type_name(t)),
                    p->loc, m_plugin);
    p->used = true;
    return *p;
}

#define RADIANT_GETTER(Ret, method, PType, Stored)                                                 \
    Ret Properties::method(const std::string &name, std::optional<Ret> def) const {                \
        if (!has(name) && def) return *def;                                                        \
        return Ret(std::get<Stored>(require(name, PType).value));                                  \
    }
RADIANT_GETTER(bool, get_bool, PropertyType::Bool, bool)
RADIANT_GETTER(std::string, get_string, PropertyType::String, std::string)
RADIANT_GETTER(Transform, get_transform, PropertyType::Transform, Transform)
#undef RADIANT_GETTER

// A <point> and a <vector> are one type to Mitsuba 3 (an array of three), and a `load_dict`
// scene gives a plain list for either: each getter takes both.
Point3f Properties::get_point(const std::string &name, std::optional<Point3f> def) const {
    if (!has(name) && def) return *def;
    const Property *p = find(name);
    PropertyType t =
        p && p->type == PropertyType::Vector ? PropertyType::Vector : PropertyType::Point;
    return Point3f(std::get<Vector3f>(require(name, t).value));
}

Vector3f Properties::get_vector(const std::string &name, std::optional<Vector3f> def) const {
    if (!has(name) && def) return *def;
    const Property *p = find(name);
    PropertyType t =
        p && p->type == PropertyType::Point ? PropertyType::Point : PropertyType::Vector;
    return std::get<Vector3f>(require(name, t).value);
}

int64_t Properties::get_int64(const std::string &name) const {
    return std::get<int64_t>(require(name, PropertyType::Integer).value);
}

float Properties::get_float(const std::string &name, std::optional<float> def) const {
    const Property *p = find(name);
    if (!p && def) return *def;
    if (p && p->type == PropertyType::Integer) {
        p->used = true;
        return float(std::get<int64_t>(p->value));
    }
    return float(std::get<double>(require(name, PropertyType::Float).value));
}

Color Properties::get_color(const std::string &name, std::optional<Color> def) const {
    const Property *p = find(name);
    if (!p && def) return *def;
    Color c = p && (p->type == PropertyType::Float || p->type == PropertyType::Integer)
                  ? Color(get_float(name))
                  : std::get<Color>(require(name, PropertyType::Color).value);
    // No colour (reflectance, radiance, IOR) is meaningful below zero; Mitsuba renders such
    // values as something else without a word.
    if (!(c.r >= 0 && c.g >= 0 && c.b >= 0 && std::isfinite(c.r + c.g + c.b)))
        throw Error(fmt::format("'{}' must be finite and non-negative, got ({}, {}, {})", name, c.r,
                                c.g, c.b),
                    p->loc, m_plugin);
    return c;
}

std::shared_ptr<Texture> Properties::get_texture(const std::string &name,
                                                 std::optional<Color> def) const {
    const Property *p = find(name);
    if (p && p->type == PropertyType::Object) {
        p->used = true;
        auto tex = std::dynamic_pointer_cast<Texture>(std::get<ObjectPtr>(p->value));
        if (!tex)
            throw Error(fmt::format("parameter '{}' expects a texture or a colour, got a <{}>",
                                    name, kind_tag(std::get<ObjectPtr>(p->value)->kind())),
                        p->loc, m_plugin);
        return tex;
    }
    return std::make_shared<ConstantTexture>(get_color(name, def));
}

std::shared_ptr<Texture> Properties::get_float_texture(const std::string &name,
                                                       std::optional<float> def) const {
    const Property *p = find(name);
    if (p && p->type == PropertyType::Object) return get_texture(name);
    if (p && p->type == PropertyType::Color) {
        // A colour or spectrum given for a float (Mitsuba takes it as a texture): the mean of
        // its channels, which is what Mitsuba's srgb texture returns as a single value.
        p->used = true;
        Color c = std::get<Color>(p->value);
        return std::make_shared<ConstantTexture>(Color((c.r + c.g + c.b) / 3));
    }
    return std::make_shared<ConstantTexture>(Color(get_float(name, def)));
}

std::shared_ptr<Volume> Properties::get_volume(const std::string &name,
                                               std::optional<Color> def) const {
    const Property *p = find(name);
    if (p && p->type == PropertyType::Object) {
        const ObjectPtr &obj = std::get<ObjectPtr>(p->value);
        if (obj->kind() == PluginKind::Volume) {
            p->used = true;
            return std::static_pointer_cast<Volume>(obj);
        }
        if (obj->kind() != PluginKind::Texture)
            throw Error(fmt::format("parameter '{}' expects a volume, a texture or a colour, got "
                                    "a <{}>",
                                    name, kind_tag(obj->kind())),
                        p->loc, m_plugin);
    }
    std::shared_ptr<Texture> tex = get_texture(name, def);
    try {
        return std::make_shared<ConstantVolume>(tex, Transform());
    } catch (const Error &e) {
        throw error(name, e.message());
    }
}

std::vector<ObjectPtr> Properties::take_objects(PluginKind kind) const {
    std::vector<ObjectPtr> out;
    for (const Property &p : m_entries) {
        if (p.type != PropertyType::Object) continue;
        const ObjectPtr &obj = std::get<ObjectPtr>(p.value);
        if (obj->kind() != kind) continue;
        p.used = true;
        out.push_back(obj);
    }
    return out;
}

std::vector<std::pair<std::string, ObjectPtr>>
Properties::take_named_objects(PluginKind kind) const {
    std::vector<std::pair<std::string, ObjectPtr>> out;
    for (const Property &p : m_entries) {
        if (p.type != PropertyType::Object) continue;
        const ObjectPtr &obj = std::get<ObjectPtr>(p.value);
        if (obj->kind() != kind) continue;
        p.used = true;
        out.emplace_back(p.name, obj);
    }
    return out;
}

std::vector<ObjectPtr> Properties::take_objects_by_name(PluginKind kind) const {
    std::vector<const Property *> found;
    for (const Property &p : m_entries)
        if (p.type == PropertyType::Object && std::get<ObjectPtr>(p.value)->kind() == kind)
            found.push_back(&p);
    std::stable_sort(found.begin(), found.end(),
                     [](const Property *a, const Property *b) { return a->name < b->name; });
    std::vector<ObjectPtr> out;
    for (const Property *p : found) {
        p->used = true;
        out.push_back(std::get<ObjectPtr>(p->value));
    }
    return out;
}

void Properties::ignore(std::initializer_list<const char *> names) const {
    for (const char *n : names)
        if (const Property *p = find(n)) p->used = true;
}

void Properties::unsupported(std::initializer_list<const char *> names) const {
    for (const char *n : names) m_unsupported.emplace_back(n);
}

void Properties::check_unused(bool lenient,
                              const std::function<void(const std::string &)> &warn) const {
    for (const Property &p : m_entries) {
        if (p.used) continue;
        std::string msg;
        bool is_unsupported =
            std::find(m_unsupported.begin(), m_unsupported.end(), p.name) != m_unsupported.end();
        if (is_unsupported)
            msg = fmt::format("parameter '{}' is not supported yet", p.name);
        else if (p.type == PropertyType::Object)
            msg = fmt::format("a nested <{}> is not accepted here",
                              kind_tag(std::get<ObjectPtr>(p.value)->kind()));
        else
            msg = fmt::format("unknown parameter '{}'", p.name);
        Error err(msg, p.loc, m_plugin);
        if (!lenient) throw err;
        warn(err.what());
    }
}

} // namespace radiant
