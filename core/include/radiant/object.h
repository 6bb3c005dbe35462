// Base class of every plugin object, and the kinds of plugins a scene is made of.
#pragma once

#include <memory>
#include <string>

namespace radiant {

enum class PluginKind {
    Integrator,
    Sensor,
    Film,
    Filter,
    Sampler,
    Shape,
    BSDF,
    Emitter,
    Texture,
    Medium,
    PhaseFunction,
    Volume
};

/// The XML tag of a kind ("bsdf", "rfilter", ...).
const char *kind_tag(PluginKind kind);
/// Inverse of kind_tag; returns false for a tag that names no plugin kind.
bool kind_from_tag(const std::string &tag, PluginKind &kind);

class Object {
public:
    virtual ~Object() = default;
    /// What this object is; fixed per class.
    virtual PluginKind kind() const = 0;
    /// The plugin name it was created from ("diffuse"), set by the registry.
    const std::string &plugin_name() const { return m_plugin_name; }
    /// The scene's `id` attribute, empty when the element had none.
    const std::string &id() const { return m_id; }
    void set_identity(std::string plugin, std::string id) {
        m_plugin_name = std::move(plugin), m_id = std::move(id);
    }

private:
    std::string m_plugin_name, m_id;
};

using ObjectPtr = std::shared_ptr<Object>;

} // namespace radiant
