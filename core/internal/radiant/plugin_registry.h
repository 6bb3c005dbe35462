// The plugin registry: finds plugin libraries by name and opens each only when asked for.
// The scene loader, the program and the tests use it; plugins do not (not installed).
#pragma once

#include "radiant/plugin.h"

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace radiant {

class PluginRegistry {
public:
    static PluginRegistry &instance();

    /// Search order, first match wins: `extra` (--plugin-path), RADIANT_PLUGIN_PATH, then
    /// <program folder>/../lib/radiant/plugins.
    void set_search_path(const std::vector<std::filesystem::path> &extra);
    const std::vector<std::filesystem::path> &search_path() const { return m_path; }

    /// The plugin called `name`, opened on first request. Throws when it is missing, was built
    /// for another ABI, or is not of kind `kind`.
    const PluginInfo &get(const std::string &name, PluginKind kind);
    /// The plugin called `name`, of whatever kind (for `radiant test-plugin`). When it is
    /// missing, the error suggests similar names, only plugins of kind `kind` if given.
    const PluginInfo &find(const std::string &name, std::optional<PluginKind> kind = {});
    /// Creates an object from a plugin; checks that every parameter was read (with `lenient`,
    /// unread ones are only warned about).
    ObjectPtr create(const std::string &name, PluginKind kind, const Properties &props,
                     const std::string &id = {}, bool lenient = false);
    /// Opens every plugin library on the search path (for `radiant plugins`).
    std::vector<PluginInfo> list_all();
    /// Names of the plugins opened so far, in the order they were opened.
    std::vector<std::string> loaded() const;

    /// Reject unknown parameters (default) or only warn about them.
    void set_lenient(bool lenient) { m_lenient = lenient; }
    bool lenient() const { return m_lenient; }

private:
    PluginRegistry();
    const PluginInfo *open(const std::filesystem::path &file, const std::string &name);
    /// The kind of the plugin library `name` (opening it), or none if it cannot be opened.
    std::optional<PluginKind> kind_of(const std::string &name);

    struct Entry {
        std::string name;
        const PluginInfo *info;
    };
    std::vector<std::filesystem::path> m_path;
    std::vector<Entry> m_loaded;
    bool m_lenient = false;
    mutable std::recursive_mutex m_mutex;
};

} // namespace radiant
