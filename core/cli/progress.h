// A progress bar on stderr with ETA and samples per second.
#pragma once

#include <chrono>
#include <cstdint>

namespace radiant::cli {

class ProgressBar {
public:
    /// Draws nothing when `enabled` is false (--quiet, or stderr is not a terminal).
    ProgressBar(bool enabled, uint64_t total_samples);
    /// Redraws at most ten times a second; `fraction` in [0, 1].
    void update(double fraction);
    /// Ends the line.
    void finish();

private:
    bool m_enabled;
    uint64_t m_total;
    std::chrono::steady_clock::time_point m_start, m_last;
    bool m_drawn = false;
};

} // namespace radiant::cli
