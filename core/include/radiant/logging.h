// Warnings and information on stderr.
#pragma once

#include <fmt/format.h>

#include <string>

namespace radiant {

enum class LogLevel { Info, Warn };
/// Writes one line to stderr unless quiet (warnings are always written).
void log(LogLevel level, const std::string &msg);
void set_quiet(bool quiet);
/// No line at all, warnings included: the ranks after rank 0 of a distributed render, which
/// load the same scene and would repeat rank 0's warnings.
void set_silent(bool silent);

template <typename... Args>
void warn(fmt::format_string<Args...> f, Args &&...args) {
    log(LogLevel::Warn, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void info(fmt::format_string<Args...> f, Args &&...args) {
    log(LogLevel::Info, fmt::format(f, std::forward<Args>(args)...));
}

} // namespace radiant
