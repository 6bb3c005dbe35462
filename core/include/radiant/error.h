// The one exception type of radiant: a message with the scene location and plugin involved.
#pragma once

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace radiant {

/// A position in a scene file; empty when an error has no file.
struct SourceLocation {
    std::string file;
    int line = 0, col = 0;
    bool empty() const { return file.empty(); }
    std::string str() const;
};

class Error : public std::runtime_error {
public:
    Error(const std::string &msg, SourceLocation loc = {}, std::string plugin = {});
    const SourceLocation &location() const { return m_loc; }
    const std::string &plugin() const { return m_plugin; }
    /// The message without location and plugin prefix.
    const std::string &message() const { return m_msg; }

private:
    std::string m_msg;
    SourceLocation m_loc;
    std::string m_plugin;
};

/// Throws radiant::Error with a formatted message.
template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> f, Args &&...args) {
    throw Error(fmt::format(f, std::forward<Args>(args)...));
}

} // namespace radiant
