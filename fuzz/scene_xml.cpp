// Fuzzes the Mitsuba XML scene loader: parsing, parameter substitution, transforms, spectra and
// every plugin constructor a scene can name. Only radiant::Error may come out.
#include "fuzz_target.h"
#include "radiant/logging.h"
#include "radiant/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    radiant::set_quiet(true);
    std::string xml(reinterpret_cast<const char *>(data), size);
    try {
        radiant::load_scene_string(xml, {}, "fuzz.xml");
    } catch (const radiant::Error &) {
    }
    return 0;
}
