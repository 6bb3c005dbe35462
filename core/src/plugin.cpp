#include "mitsuba_plugins.h"
#include "radiant/emitter.h"
#include "radiant/integrator.h"
#include "radiant/logging.h"
#include "radiant/plugin_registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

namespace fs = std::filesystem;

namespace radiant {

static constexpr const char *EntryPoint = "radiant_plugin_info";

PluginRegistry &PluginRegistry::instance() {
    static PluginRegistry registry;
    return registry;
}

PluginRegistry::PluginRegistry() {
    set_search_path({});
}

void PluginRegistry::set_search_path(const std::vector<fs::path> &extra) {
    std::lock_guard lock(m_mutex);
    m_path = extra;
    if (const char *env = std::getenv("RADIANT_PLUGIN_PATH")) {
        std::string s = env;
        for (size_t start = 0; start <= s.size();) {
            size_t end = s.find(':', start);
            if (end == std::string::npos) end = s.size();
            if (end > start) m_path.emplace_back(s.substr(start, end - start));
            start = end + 1;
        }
    }
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) m_path.push_back(exe.parent_path().parent_path() / "lib" / "radiant" / "plugins");
    // Beside the core library too: a host that is not the program (the Python module, whose
    // executable is the interpreter) finds the plugins installed with the core.
    Dl_info info{};
    if (dladdr(reinterpret_cast<void *>(&PluginRegistry::instance), &info) && info.dli_fname) {
        fs::path beside_core =
            fs::weakly_canonical(fs::path(info.dli_fname).parent_path() / "radiant" / "plugins");
        if (std::find(m_path.begin(), m_path.end(), beside_core) == m_path.end())
            m_path.push_back(beside_core);
    }
}

static size_t edit_distance(const std::string &a, const std::string &b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}

/// Plugin names (file stems) found on the path.
static std::set<std::string> available(const std::vector<fs::path> &path) {
    std::set<std::string> names;
    for (const fs::path &dir : path) {
        std::error_code ec;
        for (auto &entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == ".so") names.insert(entry.path().stem().string());
    }
    return names;
}

const PluginInfo *PluginRegistry::open(const fs::path &file, const std::string &name) {
    void *handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw Error(fmt::format("cannot open plugin '{}': {}", file.string(), dlerror()));
    auto entry = reinterpret_cast<const PluginInfo *(*)()>(dlsym(handle, EntryPoint));
    if (!entry)
        throw Error(fmt::format("'{}' is not a radiant plugin (it has no {} entry point)",
                                file.string(), EntryPoint));
    const PluginInfo *info = entry();
    if (info->abi_version != PluginAbiVersion)
        throw Error(fmt::format("plugin '{}' ({}) was built for plugin ABI {}, this radiant has "
                                "ABI {}; rebuild the plugin",
                                name, file.string(), info->abi_version, PluginAbiVersion));
    // Libraries stay open for the life of the process: objects created by them use their code.
    return info;
}

const PluginInfo &PluginRegistry::get(const std::string &name, PluginKind kind) {
    const PluginInfo *info = &find(name, kind);
    if (info->kind != kind)
        throw Error(fmt::format("plugin '{}' is a {} plugin and cannot be used as a <{}>", name,
                                kind_tag(info->kind), kind_tag(kind)));
    return *info;
}

/// Whether `file` exists; false (not an exception) for a name the file system refuses, such as
/// a plugin type longer than a file name may be (found by fuzzing the scene loader).
static bool plugin_file_exists(const fs::path &file) {
    std::error_code ec;
    return fs::exists(file, ec);
}

std::optional<PluginKind> PluginRegistry::kind_of(const std::string &name) {
    for (const Entry &e : m_loaded)
        if (e.name == name) return e.info->kind;
    for (const fs::path &dir : m_path) {
        fs::path file = dir / (name + ".so");
        if (!plugin_file_exists(file)) continue;
        try {
            const PluginInfo *info = open(file, name);
            m_loaded.push_back({name, info});
            return info->kind;
        } catch (const Error &) {
            return std::nullopt;
        }
    }
    return std::nullopt;
}

const PluginInfo &PluginRegistry::find(const std::string &name, std::optional<PluginKind> kind) {
    std::lock_guard lock(m_mutex);
    const PluginInfo *info = nullptr;
    for (const Entry &e : m_loaded)
        if (e.name == name) info = e.info;
    if (!info) {
        for (const fs::path &dir : m_path) {
            fs::path file = dir / (name + ".so");
            if (plugin_file_exists(file)) {
                info = open(file, name);
                m_loaded.push_back({name, info});
                break;
            }
        }
    }
    if (!info) {
        // A Mitsuba 3 plugin radiant lacks gets one clear message naming it and the page that
        // lists what radiant supports.
        if (const char *tag = mitsuba_plugin_tag(name))
            throw Error(fmt::format("the Mitsuba 3 {} plugin '{}' is not supported by radiant "
                                    "yet; docs/scene-format.md (section \"Mitsuba 3 plugins\") "
                                    "lists every Mitsuba 3 plugin and what radiant supports",
                                    tag, name));
        std::string msg = fmt::format("unknown plugin '{}'", name);
        std::vector<std::pair<size_t, std::string>> close;
        const size_t limit = std::max<size_t>(2, name.size() / 2);
        for (const std::string &n : available(m_path)) {
            size_t d = edit_distance(name, n);
            if (d <= limit && (!kind || kind_of(n) == kind)) close.push_back({d, n});
        }
        std::sort(close.begin(), close.end());
        if (!close.empty()) {
            msg += "; did you mean";
            for (size_t i = 0; i < close.size() && i < 3 && close[i].first <= close[0].first + 1;
                 ++i)
                msg += (i ? ", '" : " '") + close[i].second + "'";
            msg += "?";
        }
        msg += "; searched";
        for (size_t i = 0; i < m_path.size(); ++i) msg += (i ? ", " : " ") + m_path[i].string();
        if (m_path.empty()) msg += " no folders";
        throw Error(msg);
    }
    return *info;
}

ObjectPtr PluginRegistry::create(const std::string &name, PluginKind kind, const Properties &props,
                                 const std::string &id, bool lenient) {
    const PluginInfo *info;
    try {
        info = &get(name, kind);
    } catch (const Error &e) {
        throw Error(e.message(), props.location());
    }
    ObjectPtr obj;
    try {
        obj = info->factory(props);
    } catch (const Error &e) {
        if (!e.location().empty() || !e.plugin().empty()) throw;
        throw Error(e.message(), props.location(), name);
    } catch (const std::exception &e) {
        throw Error(e.what(), props.location(), name);
    }
    obj->set_identity(name, id);
    if (kind == PluginKind::Emitter) {
        // Every emitter takes Mitsuba's sampling_weight; the scene's emitter table uses it.
        float weight = props.get_float("sampling_weight", 1.f);
        if (!(weight >= 0 && std::isfinite(weight)))
            throw Error(fmt::format("sampling_weight must be finite and >= 0, not {}", weight),
                        props.location(), name);
        static_cast<Emitter &>(*obj).set_sampling_weight(weight);
    }
    if (kind == PluginKind::Integrator) {
        // Mitsuba's timeout (seconds; negative or 0: none) is read for every integrator.
        float timeout = props.get_float("timeout", -1.f);
        if (!std::isfinite(timeout))
            throw Error(fmt::format("timeout must be finite, not {}", timeout), props.location(),
                        name);
        static_cast<Integrator &>(*obj).set_timeout(std::max(timeout, 0.f));
    }
    props.check_unused(m_lenient || lenient, [](const std::string &msg) { warn("{}", msg); });
    return obj;
}

std::vector<PluginInfo> PluginRegistry::list_all() {
    std::vector<PluginInfo> out;
    for (const std::string &name : available(m_path)) {
        try {
            for (const fs::path &dir : m_path)
                if (plugin_file_exists(dir / (name + ".so"))) {
                    out.push_back(*open(dir / (name + ".so"), name));
                    break;
                }
        } catch (const Error &e) {
            warn("{}", e.what());
        }
    }
    return out;
}

std::vector<std::string> PluginRegistry::loaded() const {
    std::lock_guard lock(m_mutex);
    std::vector<std::string> names;
    for (const Entry &e : m_loaded) names.push_back(e.name);
    return names;
}

} // namespace radiant
