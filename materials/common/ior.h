// Named indices of refraction, as Mitsuba 3 names them.
#pragma once

#include "radiant/color.h"
#include "radiant/properties.h"

#include <string>

namespace radiant {

/// An IOR parameter given as a number or as a name ("bk7", "water", ...); throws listing the
/// names for an unknown one.
float read_ior(const Properties &props, const std::string &name, const std::string &def);

/// RGB complex IOR (eta, k) of a named conductor ("Au", "Cu", ..., "none" for a perfect mirror),
/// as Mitsuba 3's RGB variants reduce its measured spectra. Returns false for an unknown name.
bool conductor_ior(const std::string &material, Color &eta, Color &k);
/// The conductor names, for error messages.
std::string conductor_names();

} // namespace radiant
