// A plugin that claims another ABI version: loading it must fail cleanly.
#include "radiant/plugin.h"

extern "C" __attribute__((visibility("default"))) const radiant::PluginInfo *radiant_plugin_info() {
    static const radiant::PluginInfo info{radiant::PluginAbiVersion + 1000,
                                          radiant::PluginKind::BSDF, "badabi",
                                          "built for another ABI", nullptr};
    return &info;
}
