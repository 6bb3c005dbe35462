// A progress bar on stderr: passes, samples per second, the error estimate where there is one,
// and the ETA to whichever budget ends the render first.
#pragma once

#include <chrono>
#include <cstdint>

namespace radiant::cli {

class ProgressBar {
public:
    /// Draws nothing when `enabled` is false (--quiet, or stderr is not a terminal).
    ProgressBar(bool enabled, uint64_t total_samples);
    /// The budgets the ETA looks at: the spp cap, seconds and target relMSE (0: none).
    void set_budgets(uint32_t spp, double seconds, double target_error);
    /// What the last completed pass reached: passes, spp, estimated relMSE (NaN: none).
    void set_pass(uint32_t passes, uint32_t spp, double error);
    /// Redraws at most ten times a second; `fraction` of the spp cap, in [0, 1].
    void update(double fraction);
    /// Ends the line.
    void finish();

private:
    bool m_enabled;
    uint64_t m_total;
    uint32_t m_spp_cap = 0, m_passes = 0, m_spp = 0;
    double m_time = 0, m_target = 0, m_error = 0;
    std::chrono::steady_clock::time_point m_start, m_last;
    bool m_drawn = false;
};

} // namespace radiant::cli
