// The checks `radiant test-plugin` runs on media and phase functions: that a medium's majorant
// bounds its extinction and its coefficients are consistent, that delta tracking and ratio
// tracking (two estimators built on the majorant) agree on its transmittance, and that a phase
// function's sampling follows its density.
#pragma once

#include "radiant/medium.h"
#include "stat/plugin_checks.h"

namespace radiant::test {

/// Checks `medium` directly (the tests give it deliberately broken media).
std::vector<CheckResult> check_medium(const Medium &medium, const PluginCheckOptions &opts);
/// Checks the medium plugin `name` with parameters `opts.params`, as the interior of a sphere.
std::vector<CheckResult> check_medium_plugin(const std::string &name,
                                             const PluginCheckOptions &opts);
/// Checks `phase` directly (the tests give it deliberately broken phase functions).
std::vector<CheckResult> check_phase(const PhaseFunction &phase, const PluginCheckOptions &opts);
/// Checks the phase function plugin `name` with parameters `opts.params`.
std::vector<CheckResult> check_phase_plugin(const std::string &name,
                                            const PluginCheckOptions &opts);

} // namespace radiant::test
