#include "radiant/image_io.h"
#include "radiant/error.h"

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <unistd.h>

namespace fs = std::filesystem;

namespace radiant {

void write_image(const Image &img, const fs::path &file) {
    std::string ext = file.extension().string();
    if (ext != ".exr")
        throw Error(fmt::format("cannot write '{}': only .exr output is supported yet",
                                file.string()));
    // Same folder and extension, so the rename is atomic and OIIO picks the right format.
    fs::path tmp = file.parent_path() /
                   fmt::format(".{}.{}.tmp{}", file.stem().string(), getpid(), ext);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw Error(fmt::format("cannot write '{}': {}", file.string(), OIIO::geterror()));
    OIIO::ImageSpec spec(img.width, img.height, int(img.channels.size()), OIIO::TypeDesc::FLOAT);
    spec.channelnames = img.channels;
    spec.attribute("compression", "zip");
    for (auto &[k, v] : img.metadata) spec.attribute(k, v);
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.data.data()) ||
        !out->close()) {
        std::string err = out->geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        throw Error(fmt::format("cannot write '{}': {}", file.string(), err));
    }
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(fmt::format("cannot move the image into place at '{}'", file.string()));
    }
}

Image read_image(const fs::path &file) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw Error(fmt::format("cannot read image '{}': {}", file.string(), OIIO::geterror()));
    const OIIO::ImageSpec &spec = in->spec();
    Image img;
    img.width = spec.width, img.height = spec.height;
    img.channels = spec.channelnames;
    img.data.resize(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.data.data()))
        throw Error(fmt::format("cannot read image '{}': {}", file.string(), in->geterror()));
    for (const auto &p : spec.extra_attribs) img.metadata[p.name().string()] = p.get_string();
    return img;
}

} // namespace radiant
