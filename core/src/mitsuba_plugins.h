// The plugins of Mitsuba 3.6.4, by kind, so that a scene asking for one radiant lacks gets an
// error that says so (private to core/src). Only the message uses it: the core still opens
// plugins by name alone.
#pragma once

#include <string>

namespace radiant {

/// The XML tag of Mitsuba 3 plugin `name` ("bsdf", "shape", ... "spectrum"), or null when
/// Mitsuba 3 has no plugin of that name.
const char *mitsuba_plugin_tag(const std::string &name);

} // namespace radiant
