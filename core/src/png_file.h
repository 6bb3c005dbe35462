// PNG files read with libpng itself: the textures of most scenes are PNGs, and OpenImageIO
// (with its 260 libraries, some 0.3 s and 100 MB at start) is then loaded only for the other
// formats and for display-referred output.
#pragma once

#include "radiant/film.h"

#include <filesystem>

namespace radiant::png {

/// Reads an 8- or 16-bit PNG of any colour type into float channels (value / 255 or / 65535,
/// as OpenImageIO converts them): "Y", "Y A", "R G B" or "R G B A" (palettes and tRNS
/// expanded; alpha kept unassociated, as Mitsuba keeps it). "radiant:source_format" is
/// "uint8" or "uint16". Throws Error with the reason alone (the caller names the file).
Image read(const std::filesystem::path &file);

} // namespace radiant::png
