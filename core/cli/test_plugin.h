// `radiant test-plugin`: runs the checks of check/stat/plugin_checks.h on one plugin.
#pragma once

#include <string>

namespace radiant::cli {

struct TestPluginArgs {
    std::string name;
    /// XML children giving the plugin's parameters.
    std::string params;
    int samples = 100000;
};

/// Prints the table of checks; returns 1 when a required check failed.
int test_plugin(const TestPluginArgs &args);

} // namespace radiant::cli
