// Image files through OpenImageIO.
#pragma once

#include "radiant/film.h"

#include <filesystem>
#include <string>
#include <vector>

namespace radiant {

/// Views of the shipped OpenColorIO config for display-referred output.
std::vector<std::string> display_views();

/// Writes `img` atomically (a temporary file in the same folder, then a rename). `.exr` is
/// written as linear float with the image's metadata; `.png` and `.jpg` are written 8-bit,
/// display-referred through OpenColorIO with `view` ("sRGB" or "filmic") of radiant's config
/// (share/radiant/ocio/config.ocio beside the program, or $RADIANT_OCIO_CONFIG).
void write_image(const Image &img, const std::filesystem::path &file,
                 const std::string &view = "sRGB");
/// Reads any format OpenImageIO knows into float channels. The metadata entry
/// "radiant:source_format" names the file's own pixel type ("uint8", "half", "float", ...).
Image read_image(const std::filesystem::path &file);

/// An image as linear RGB texels, row by row from the top.
struct ColorImage {
    int width = 0, height = 0;
    std::vector<Color> texels;
};
/// Reads an image for use as texels, as Mitsuba's Bitmap conversion does: one channel is
/// broadcast to grey, channels past RGB are dropped, and integer formats are sRGB-encoded
/// values decoded to linear unless `raw`. Float formats are taken as they are.
ColorImage read_color_image(const std::filesystem::path &file, bool raw = false);

} // namespace radiant
