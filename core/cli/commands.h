// The subcommands of the `radiant` program.
#pragma once

#include "radiant/parser.h"

#include <filesystem>
#include <string>
#include <vector>

namespace radiant::cli {

struct RenderArgs {
    std::filesystem::path scene;
    std::vector<std::filesystem::path> outputs;
    ParserOptions parser;
    int threads = 0;
    /// OpenColorIO view for .png/.jpg outputs.
    std::string view = "sRGB";
    bool quiet = false;
};

/// Renders a scene and writes every output; returns the process exit code.
int render(const RenderArgs &args);
/// Lists every plugin on the search path.
int plugins();
/// Loads a scene and shows what it contains and which plugins it loaded.
int info(const std::filesystem::path &scene, const ParserOptions &opts);

} // namespace radiant::cli
