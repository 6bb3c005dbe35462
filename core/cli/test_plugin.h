// `radiant test-plugin`: runs the checks of check/stat/plugin_checks.h on one plugin.
#pragma once

#include <string>

namespace radiant::cli {

struct TestPluginArgs {
    std::string name;
    /// XML children giving the plugin's parameters.
    std::string params;
    int samples = 100000;
    /// Samples per pixel of the reference scenes for integrators; 0 skips them.
    unsigned reference_spp = 256;
};

/// Prints the table of checks; returns 1 when a required check failed.
int test_plugin(const TestPluginArgs &args);

} // namespace radiant::cli
