// OpenEXR files read and written with OpenEXR itself: nearly every run writes or reads one, and
// OpenImageIO (with its 260 libraries) is loaded only for the other formats.
#pragma once

#include "radiant/film.h"

#include <filesystem>

namespace radiant::exr {

/// Reads a scanline or tiled EXR into float channels, ordered as OpenImageIO orders them:
/// by layer, then R, G, B, A, then the rest in the file's order. String, int and float
/// attributes become metadata; "radiant:source_format" is "half", "float" or "uint".
/// Throws Error with the reason alone (the caller names the file).
Image read(const std::filesystem::path &file);
/// Writes `img` as float channels with ZIP compression and its metadata as string attributes;
/// throws Error with the reason alone.
void write(const Image &img, const std::filesystem::path &file);

} // namespace radiant::exr
