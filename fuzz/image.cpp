// Fuzzes image input as textures and environment maps read it: the first byte picks EXR (even)
// or PNG (odd), the rest is the file, read with radiant::read_image.
#include "fuzz_target.h"
#include "radiant/error.h"
#include "radiant/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size == 0) return 0;
    const char *ext = data[0] % 2 ? ".png" : ".exr";
    std::string file = radiant::fuzz::write_input(std::string("image") + ext, data + 1, size - 1);
    try {
        radiant::read_image(file);
    } catch (const radiant::Error &) {
    }
    return 0;
}
