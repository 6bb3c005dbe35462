// The measurement behind `radiant converge` and the Python module's `converge`: error against
// time at doubling sample counts.
#pragma once

#include "radiant/compare.h"
#include "radiant/scene.h"

#include <functional>
#include <vector>

namespace radiant {

struct ConvergePoint {
    uint32_t spp = 0;
    /// Preprocess and render, as a user waits for them.
    double seconds = 0;
    /// relmse_corrected against the reference.
    double relmse = 0;
};

/// Renders `scene` at 1, 2, 4, ... spp until `budget` seconds are spent or `max_spp` is passed,
/// with seed 1000 * `series` + step + 1 at each step (a fresh seed per step, different for each
/// series); calls `on_point` after each step. A cancelled render (`opts.cancel`) ends the
/// series without its point.
std::vector<ConvergePoint>
converge_series(Scene &scene, const Estimate &ref, size_t series, double budget, uint32_t max_spp,
                const RenderOptions &opts,
                const std::function<void(const ConvergePoint &)> &on_point = {});

} // namespace radiant
