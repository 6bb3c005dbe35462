// `radiant converge`: error against time at doubling sample counts, beside Mitsuba 3.
#pragma once

#include "radiant/parser.h"

#include <filesystem>
#include <string>
#include <vector>

namespace radiant::cli {

struct ConvergeArgs {
    std::filesystem::path scene, ref, ref_var, out_dir = "converge";
    /// Integrator plugins to compare; empty: the scene's own.
    std::vector<std::string> integrators;
    double budget = 60;
    uint32_t max_spp = 1u << 16;
    int threads = 0;
    bool mitsuba = false;
    /// Mitsuba variants to time with --mitsuba.
    std::vector<std::string> mitsuba_variants = {"scalar_rgb"};
    ParserOptions parser;
};

/// Renders at 1, 2, 4, ... spp (a fresh seed each step) until the time budget per integrator
/// is spent; writes radiant.csv (and mitsuba-VARIANT.csv with --mitsuba) and converge.png to
/// out_dir.
int converge(const ConvergeArgs &args);

} // namespace radiant::cli
