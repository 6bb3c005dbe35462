// The image formats other than EXR, and display-referred output, come from a module that links
// OpenImageIO and OpenColorIO (libradiant-images.so beside libradiant-core.so). image_io.cpp
// loads it on first use, so a run that reads and writes only EXR never maps those libraries.
#pragma once

#include "radiant/film.h"

#include <filesystem>
#include <string>
#include <vector>

namespace radiant {

struct ImageModule {
    /// Reads any format OpenImageIO knows into float channels ("radiant:source_format" names
    /// the file's pixel type); throws Error with the reason alone.
    Image (*read)(const std::filesystem::path &file);
    /// Writes the RGB of `img` 8-bit and display-referred through OpenColorIO's `view`, in the
    /// format of the file's extension; throws Error with the reason alone.
    void (*write_display)(const Image &img, const std::filesystem::path &file,
                          const std::string &view);
    /// Views of the shipped OpenColorIO config.
    std::vector<std::string> (*display_views)();
};

} // namespace radiant

/// The module's one entry point.
extern "C" const radiant::ImageModule *radiant_image_module();
