// Image files through OpenImageIO.
#pragma once

#include "radiant/film.h"

#include <filesystem>

namespace radiant {

/// Writes `img` atomically (a temporary file in the same folder, then a rename). `.exr` is
/// written as linear float with the image's metadata.
void write_image(const Image &img, const std::filesystem::path &file);
/// Reads any format OpenImageIO knows into float channels.
Image read_image(const std::filesystem::path &file);

} // namespace radiant
