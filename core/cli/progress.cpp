#include "progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace radiant::cli {

ProgressBar::ProgressBar(bool enabled, uint64_t total_samples)
    : m_enabled(enabled), m_total(total_samples), m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {
    m_error = std::nan("");
}

void ProgressBar::set_budgets(uint32_t spp, double seconds, double target_error) {
    m_spp_cap = spp, m_time = seconds, m_target = target_error;
}

void ProgressBar::set_pass(uint32_t passes, uint32_t spp, double error) {
    m_passes = passes, m_spp = spp, m_error = error;
}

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
    constexpr int width = 24;
    int filled = int(fraction * width);
    std::string bar(size_t(filled), '#');
    bar.resize(width, ' ');
    double rate = elapsed > 0 ? fraction * double(m_total) / elapsed : 0;
    // Each budget's ETA: the spp cap at the current rate, the time left, and for the error
    // the samples that relMSE ~ 1/spp asks for.
    double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : INFINITY;
    if (m_time > 0) eta = std::min(eta, std::max(m_time - elapsed, 0.0));
    if (m_target > 0 && std::isfinite(m_error) && m_spp > 0 && rate > 0 && m_spp_cap > 0) {
        double spp_needed = m_spp * m_error / m_target;
        double per_spp = double(m_total) / m_spp_cap / rate;
        eta = std::min(eta, std::max(spp_needed - fraction * m_spp_cap, 0.0) * per_spp);
    }
    std::string error = std::isfinite(m_error) ? fmt::format(", relMSE ~{:.2g}", m_error) : "";
    std::fprintf(stderr,
                 "\rrendering [%s] %5.1f%%  pass %u (%u spp)%s, %s elapsed, ETA %s, "
                 "%.3g samples/s  ",
                 bar.c_str(), 100 * fraction, m_passes, m_spp, error.c_str(),
                 duration(elapsed).c_str(), std::isfinite(eta) ? duration(eta).c_str() : "?", rate);
    std::fflush(stderr);
    m_drawn = true;
}

void ProgressBar::finish() {
    if (m_drawn) std::fprintf(stderr, "\n");
    m_drawn = false;
}

} // namespace radiant::cli
