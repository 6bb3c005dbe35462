#include "radiant/error.h"
#include "radiant/logging.h"

#include <atomic>
#include <cstdio>

namespace radiant {

std::string SourceLocation::str() const {
    return line > 0 ? fmt::format("{}:{}:{}", file, line, col) : file;
}

static std::string compose(const std::string &msg, const SourceLocation &loc,
                           const std::string &plugin) {
    std::string s;
    if (!loc.empty()) s += loc.str() + ": ";
    if (!plugin.empty()) s += plugin + ": ";
    return s + msg;
}

Error::Error(const std::string &msg, SourceLocation loc, std::string plugin)
    : std::runtime_error(compose(msg, loc, plugin)), m_msg(msg), m_loc(std::move(loc)),
      m_plugin(std::move(plugin)) {}

static std::atomic<bool> g_quiet{false}, g_silent{false};

void set_quiet(bool quiet) {
    g_quiet = quiet;
}

void set_silent(bool silent) {
    g_silent = silent;
}

void log(LogLevel level, const std::string &msg) {
    if ((level == LogLevel::Info && g_quiet) || g_silent) return;
    std::fprintf(stderr, "%s%s\n", level == LogLevel::Warn ? "warning: " : "", msg.c_str());
}

} // namespace radiant
