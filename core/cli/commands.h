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
    /// Budgets (0: none): seconds, estimated relMSE; fixed pass size in spp (0: doubling).
    double time = 0, target_error = 0;
    uint32_t pass_spp = 0;
    /// Seconds between checkpoints to OUT.state (0: none), and a state to continue from.
    double checkpoint_every = 0;
    std::filesystem::path resume;
    /// A display-referred preview written every `preview_every` seconds, between passes.
    std::filesystem::path preview;
    double preview_every = 10;
};

/// Renders a scene and writes every output; returns the process exit code.
int render(const RenderArgs &args);
struct CompareArgs {
    std::string test, ref, test_var, ref_var;
    uint32_t spp_test = 0, spp_ref = 0;
    std::filesystem::path out_dir;
    /// Judge by Mitsuba 3's render-test criterion instead of radiant's tests.
    bool mitsuba_criterion = false;
};

/// Compares a render with a reference; exit code 1 when the statistical tests (or Mitsuba's
/// criterion) fail.
int compare(const CompareArgs &args);
/// Lists every plugin on the search path.
int plugins();
/// Loads a scene and shows what it contains and which plugins it loaded.
int info(const std::filesystem::path &scene, const ParserOptions &opts);

} // namespace radiant::cli
