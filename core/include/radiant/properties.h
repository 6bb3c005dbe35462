// Typed parameters of one scene object. Every read marks the entry used, so that the loader can
// reject parameters that no plugin looked at (typos, parameters of another plugin).
#pragma once

#include "radiant/color.h"
#include "radiant/error.h"
#include "radiant/object.h"
#include "radiant/transform.h"

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace radiant {

class Texture;
class Volume;

enum class PropertyType { Bool, Integer, Float, String, Point, Vector, Color, Transform, Object };
const char *type_name(PropertyType t);

struct Property {
    std::string name;
    PropertyType type;
    std::variant<bool, int64_t, double, std::string, Vector3f, Color, Transform, ObjectPtr> value;
    SourceLocation loc;
    mutable bool used = false;
};

class Properties {
public:
    Properties() = default;
    Properties(std::string plugin, SourceLocation loc) : m_plugin(std::move(plugin)), m_loc(loc) {}

    const std::string &plugin_name() const { return m_plugin; }
    const SourceLocation &location() const { return m_loc; }

    /// Adds an entry; a repeated name is an error at the second definition.
    void set(Property p);
    /// Adds a nested object; unnamed ones get the names "_arg_0", "_arg_1", ...
    void set_object(std::string name, ObjectPtr obj, SourceLocation loc);
    bool has(const std::string &name) const { return find(name) != nullptr; }
    /// The type of entry `name`, if there is one (for parameters that take several types).
    std::optional<PropertyType> type_of(const std::string &name) const {
        const Property *p = find(name);
        return p ? std::optional(p->type) : std::nullopt;
    }

    bool get_bool(const std::string &name, std::optional<bool> def = {}) const;
    /// An integer read as the type `T` the plugin stores it in (int unless said otherwise): a
    /// value that `T` cannot hold is an error at the parameter, never a silent truncation.
    template <typename T = int>
    T get_int(const std::string &name, std::optional<std::type_identity_t<T>> def = {}) const {
        static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
        if (!has(name) && def) return *def;
        int64_t v = get_int64(name);
        if (!std::in_range<T>(v))
            throw error(name, fmt::format("'{}' must lie in [{}, {}], got {}", name,
                                          std::numeric_limits<T>::min(),
                                          std::numeric_limits<T>::max(), v));
        return T(v);
    }
    /// Accepts an integer too, as Mitsuba does.
    float get_float(const std::string &name, std::optional<float> def = {}) const;
    std::string get_string(const std::string &name, std::optional<std::string> def = {}) const;
    Point3f get_point(const std::string &name, std::optional<Point3f> def = {}) const;
    Vector3f get_vector(const std::string &name, std::optional<Vector3f> def = {}) const;
    /// Accepts rgb, spectrum or a float (grey).
    Color get_color(const std::string &name, std::optional<Color> def = {}) const;
    Transform get_transform(const std::string &name, std::optional<Transform> def = {}) const;
    /// A colour parameter that may also be a nested texture; values become constant textures.
    std::shared_ptr<Texture> get_texture(const std::string &name,
                                         std::optional<Color> def = {}) const;
    /// A float parameter that may also be a nested texture (read with `Texture::eval_1`) or a
    /// colour or spectrum (the mean of its channels, as Mitsuba's srgb texture gives it).
    std::shared_ptr<Texture> get_float_texture(const std::string &name,
                                               std::optional<float> def = {}) const;
    /// A parameter that may be a nested <volume>; a texture, a number or a colour becomes a
    /// constant volume filling the unit cube, as in Mitsuba.
    std::shared_ptr<Volume> get_volume(const std::string &name,
                                       std::optional<Color> def = {}) const;

    /// Nested objects of one kind, in file order; marks them used.
    std::vector<ObjectPtr> take_objects(PluginKind kind) const;
    /// Nested objects of one kind with the names they were given, in file order; marks them used.
    std::vector<std::pair<std::string, ObjectPtr>> take_named_objects(PluginKind kind) const;
    /// The same, ordered by name as Mitsuba 3 lists them (unnamed ones are "_arg_0", "_arg_1",
    /// ... in file order), for plugins whose children have roles by position (blendbsdf).
    std::vector<ObjectPtr> take_objects_by_name(PluginKind kind) const;

    /// Mitsuba parameters that cannot change radiant's image: read and ignored.
    void ignore(std::initializer_list<const char *> names) const;
    /// Mitsuba parameters radiant lacks: using them is an error "not supported yet".
    void unsupported(std::initializer_list<const char *> names) const;

    /// Throws (or, when lenient, reports through `warn`) for every entry nobody read.
    void check_unused(bool lenient, const std::function<void(const std::string &)> &warn) const;

    /// An Error located at entry `name` (or at the object when absent), naming the plugin.
    Error error(const std::string &name, const std::string &msg) const;

private:
    int64_t get_int64(const std::string &name) const;
    const Property *find(const std::string &name) const;
    const Property &require(const std::string &name, PropertyType t) const;

    std::string m_plugin;
    SourceLocation m_loc;
    std::vector<Property> m_entries;
    mutable std::vector<std::string> m_unsupported;
    int m_unnamed = 0;
};

} // namespace radiant
