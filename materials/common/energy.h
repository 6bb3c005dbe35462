// Mitsuba 0.6's guard against reflectance parameters that create energy.
#pragma once

#include "radiant/properties.h"
#include "radiant/texture.h"

#include <initializer_list>
#include <utility>

namespace radiant {

/// When the per-channel sum of the named textures' maxima exceeds 1, warns and returns the
/// factor 0.99 / that sum by which Mitsuba 0.6 scales all of them; otherwise 1. Reads the
/// BSDF's `ensure_energy_conservation` (default true; false turns the check off). Textures
/// whose maximum is unknown before rendering (mesh_attribute) are not checked.
float energy_conservation_scale(
    const Properties &props,
    std::initializer_list<std::pair<const char *, const Texture *>> textures);

} // namespace radiant
