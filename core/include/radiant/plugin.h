// What a plugin library exports: its entry point, stamped with the plugin ABI version. The
// registry that finds and opens plugins is internal (radiant/plugin_registry.h).
#pragma once

#include "radiant/object.h"
#include "radiant/properties.h"

#include <memory>

namespace radiant {

/// Bumped whenever the SDK headers change beyond comments and whitespace; core/abi-hashes.txt
/// records the headers' hash for each version and tests/test_abi.cpp enforces it.
constexpr int PluginAbiVersion = 19;

using PluginFactory = ObjectPtr (*)(const Properties &);

/// What a plugin library's entry point `radiant_plugin_info` returns.
struct PluginInfo {
    int abi_version;
    PluginKind kind;
    const char *name;
    const char *description;
    PluginFactory factory;
};

} // namespace radiant

#ifndef RADIANT_PLUGIN_NAME
#define RADIANT_PLUGIN_NAME "unnamed"
#endif

/// Registers `Class` as the one plugin of this library; its name comes from the CMake target.
#define RADIANT_EXPORT_PLUGIN(Class, Description)                                                  \
    extern "C" __attribute__((visibility("default"))) const radiant::PluginInfo *                  \
    radiant_plugin_info() {                                                                        \
        static const radiant::PluginInfo info{                                                     \
            radiant::PluginAbiVersion, Class::Kind, RADIANT_PLUGIN_NAME, Description,              \
            [](const radiant::Properties &p) -> radiant::ObjectPtr {                               \
                return std::make_shared<Class>(p);                                                 \
            }};                                                                                    \
        return &info;                                                                              \
    }
