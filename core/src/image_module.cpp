// libradiant-images.so: OpenImageIO and OpenColorIO behind the ImageModule table.
#include "image_module.h"
#include "radiant/error.h"

#include <fmt/ranges.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <dlfcn.h>

namespace fs = std::filesystem;

namespace radiant {

namespace {

namespace OCIO = OCIO_NAMESPACE;

OCIO::ConstConfigRcPtr ocio_config() {
    static OCIO::ConstConfigRcPtr config = [] {
        fs::path file;
        if (const char *env = std::getenv("RADIANT_OCIO_CONFIG"))
            file = env;
        else {
            std::error_code ec;
            fs::path exe = fs::read_symlink("/proc/self/exe", ec);
            file = exe.parent_path().parent_path() / "share/radiant/ocio/config.ocio";
            // A host that is not the program (the Python module) has the config installed
            // beside this library instead: <lib>/../share/radiant/ocio.
            Dl_info info{};
            if (!fs::exists(file) && dladdr(reinterpret_cast<void *>(&ocio_config), &info) &&
                info.dli_fname)
                file = fs::path(info.dli_fname).parent_path().parent_path() /
                       "share/radiant/ocio/config.ocio";
        }
        try {
            return OCIO::Config::CreateFromFile(file.c_str());
        } catch (const OCIO::Exception &e) {
            throw Error(fmt::format("cannot load the OpenColorIO config '{}': {}", file.string(),
                                    e.what()));
        }
    }();
    return config;
}

std::vector<std::string> display_views() {
    auto config = ocio_config();
    std::vector<std::string> views;
    const char *display = config->getDefaultDisplay();
    for (int i = 0; i < config->getNumViews(display); ++i)
        views.emplace_back(config->getView(display, i));
    return views;
}

/// RGB of `img` made display-referred by `view`, quantized to 8 bits.
std::vector<uint8_t> to_display(const Image &img, const std::string &view) {
    auto config = ocio_config();
    auto views = display_views();
    if (std::find(views.begin(), views.end(), view) == views.end())
        throw Error(
            fmt::format("unknown view '{}' (the config has: {})", view, fmt::join(views, ", ")));
    size_t n = size_t(img.width) * img.height, c = img.channels.size();
    std::vector<float> rgb(n * 3);
    for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < 3; ++k) rgb[i * 3 + k] = img.data[i * c + std::min(k, c - 1)];
    try {
        auto proc = config->getProcessor(OCIO::ROLE_SCENE_LINEAR, config->getDefaultDisplay(),
                                         view.c_str(), OCIO::TRANSFORM_DIR_FORWARD);
        OCIO::PackedImageDesc desc(rgb.data(), img.width, img.height, 3);
        proc->getDefaultCPUProcessor()->apply(desc);
    } catch (const OCIO::Exception &e) {
        throw Error(fmt::format("OpenColorIO: {}", e.what()));
    }
    std::vector<uint8_t> out(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i) {
        float v = std::isfinite(rgb[i]) ? std::clamp(rgb[i], 0.f, 1.f) : 0.f;
        out[i] = uint8_t(std::lround(v * 255.f));
    }
    return out;
}

void write_display(const Image &img, const fs::path &file, const std::string &view) {
    std::vector<uint8_t> ldr = to_display(img, view);
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw Error(OIIO::geterror());
    OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
    for (auto &[k, v] : img.metadata) spec.attribute(k, v);
    if (!(out->open(file.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, ldr.data()) &&
          out->close()))
        throw Error(out->geterror());
}

/// The first line of an OpenImageIO error (it stacks one line per layer that failed: "Read
/// error: hit end of file", then libpng's and the reader's own words for it).
std::string first_line(const std::string &message) {
    return message.substr(0, message.find('\n'));
}

Image read(const fs::path &file) {
    // The reader of the file's extension, opened directly: OpenImageIO's ImageInput::open would,
    // on a file that reader refuses, try every other format in turn (slow, and reported as the
    // last format's failure). Only an extension no reader claims goes through that detection.
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(file.string());
    OIIO::ImageSpec opened;
    if (!in) {
        in = OIIO::ImageInput::open(file.string());
        if (!in) throw Error(first_line(OIIO::geterror()));
    } else if (!in->open(file.string(), opened)) {
        throw Error(first_line(in->geterror()));
    }
    const OIIO::ImageSpec &spec = in->spec();
    // A corrupt header must not ask for terabytes: 2^29 values (2 GiB of floats) is far beyond
    // any texture or environment map.
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 ||
        double(spec.width) * spec.height * spec.nchannels > double(1 << 29))
        throw Error(fmt::format("its size {}x{} with {} channel(s) is invalid or too large",
                                spec.width, spec.height, spec.nchannels));
    Image img;
    img.width = spec.width, img.height = spec.height;
    img.channels = spec.channelnames;
    img.data.resize(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.data.data()))
        throw Error(first_line(in->geterror()));
    for (const auto &p : spec.extra_attribs) img.metadata[p.name().string()] = p.get_string();
    img.metadata["radiant:source_format"] = spec.format.c_str();
    return img;
}

} // namespace

} // namespace radiant

extern "C" __attribute__((visibility("default"))) const radiant::ImageModule *
radiant_image_module() {
    static const radiant::ImageModule module{radiant::read, radiant::write_display,
                                             radiant::display_views};
    return &module;
}
