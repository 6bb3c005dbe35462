#include "progress.h"

#include <fmt/format.h>

#include <cstdio>

namespace radiant::cli {

ProgressBar::ProgressBar(bool enabled, uint64_t total_samples)
    : m_enabled(enabled), m_total(total_samples), m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {}

static std::string duration(double s) {
    int t = int(s + 0.5);
    return t >= 3600 ? fmt::format("{}h{:02}m", t / 3600, t / 60 % 60)
                     : fmt::format("{}m{:02}s", t / 60, t % 60);
}

void ProgressBar::update(double fraction) {
    if (!m_enabled) return;
    auto now = std::chrono::steady_clock::now();
    if (fraction < 1 && now - m_last < std::chrono::milliseconds(100)) return;
    m_last = now;
    double elapsed = std::chrono::duration<double>(now - m_start).count();
    constexpr int width = 30;
    int filled = int(fraction * width);
    std::string bar(size_t(filled), '#');
    bar.resize(width, ' ');
    double rate = elapsed > 0 ? fraction * double(m_total) / elapsed : 0;
    std::string eta = fraction > 0 ? duration(elapsed * (1 - fraction) / fraction) : "?";
    std::fprintf(stderr, "\rrendering [%s] %5.1f%%  %s elapsed, ETA %s, %.3g samples/s  ",
                 bar.c_str(), 100 * fraction, duration(elapsed).c_str(), eta.c_str(), rate);
    std::fflush(stderr);
    m_drawn = true;
}

void ProgressBar::finish() {
    if (m_drawn) std::fprintf(stderr, "\n");
    m_drawn = false;
}

} // namespace radiant::cli
