// High dynamic range film (Mitsuba 3 `hdrfilm`): linear RGB, written as float EXR.
#include "radiant/film.h"
#include "radiant/plugin.h"

namespace radiant {

class HDRFilm final : public Film {
public:
    explicit HDRFilm(const Properties &props) : Film(props) {
        // Storage details of Mitsuba's output; radiant always writes float RGB EXR.
        props.ignore({"file_format", "pixel_format", "component_format", "banner"});
        props.unsupported({"crop_offset_x", "crop_offset_y", "crop_width", "crop_height",
                           "sample_border", "compensate"});
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::HDRFilm, "High dynamic range film (linear float EXR)")
