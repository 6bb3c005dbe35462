// Named indices of refraction, as Mitsuba 3 names them.
#pragma once

#include "radiant/color.h"
#include "radiant/properties.h"

#include <memory>
#include <string>

namespace radiant {

/// An IOR parameter given as a number or as a name ("bk7", "water", ...); throws listing the
/// names for an unknown one.
float read_ior(const Properties &props, const std::string &name, const std::string &def);

/// The complex IOR of a conductor BSDF: `material` (Mitsuba's named metals, default "none", a
/// perfect mirror) or explicit `eta` and `k`, as Mitsuba's RGB variants reduce its measured
/// spectra. Explicit `eta` and `k` may be textures. Throws for an unknown name or when both
/// forms are given.
void read_conductor_ior(const Properties &props, std::shared_ptr<Texture> &eta,
                        std::shared_ptr<Texture> &k);

} // namespace radiant
