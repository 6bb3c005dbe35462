// Image files: EXR through OpenEXR and PNG through libpng here, the other formats through the
// OpenImageIO module.
#include "radiant/image_io.h"
#include "exr_file.h"
#include "image_module.h"
#include "png_file.h"
#include "radiant/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <dlfcn.h>
#include <fcntl.h>
#include <mutex>
#include <unistd.h>

namespace fs = std::filesystem;

namespace radiant {

namespace {

/// The OpenImageIO module, loaded on the first image that is neither EXR nor PNG (or on the
/// first display-referred output).
const ImageModule &image_module() {
    static const ImageModule *module = [] {
        Dl_info info{};
        dladdr(reinterpret_cast<void *>(&read_image), &info);
        fs::path file =
            fs::path(info.dli_fname ? info.dli_fname : "").parent_path() / "libradiant-images.so";
        void *handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle)
            throw Error(
                fmt::format("cannot load the image module '{}': {}", file.string(), dlerror()));
        auto entry =
            reinterpret_cast<const ImageModule *(*)()>(dlsym(handle, "radiant_image_module"));
        if (!entry) throw Error(fmt::format("'{}' is not radiant's image module", file.string()));
        return entry();
    }();
    return *module;
}

} // namespace

std::vector<std::string> display_views() {
    return image_module().display_views();
}

void write_image(const Image &img, const fs::path &file, const std::string &view) {
    std::string ext = file.extension().string();
    bool display = ext == ".png" || ext == ".jpg" || ext == ".jpeg";
    if (ext != ".exr" && !display)
        throw Error(
            fmt::format("cannot write '{}': the format must be .exr, .png or .jpg", file.string()));
    // Same folder and extension, so the rename is atomic and the writer picks the right format.
    fs::path tmp =
        file.parent_path() / fmt::format(".{}.{}.tmp{}", file.stem().string(), getpid(), ext);
    try {
        if (display)
            image_module().write_display(img, tmp, view);
        else
            exr::write(img, tmp);
    } catch (const Error &e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw Error(fmt::format("cannot write '{}': {}", file.string(), e.message()));
    }
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(fmt::format("cannot move the image into place at '{}'", file.string()));
    }
}

// Where AddressSanitizer and UndefinedBehaviorSanitizer write their reports (present only in
// a sanitizer build).
extern "C" [[gnu::weak]] void __sanitizer_set_report_fd(void *fd);

/// Runs `read` with the process's stderr sent to /dev/null: libpng and OpenEXR print their own
/// messages there on a damaged file, and radiant reports every error in one line of its own.
/// Anything else written to stderr meanwhile is lost too, so reads are serialized; a sanitizer
/// report still reaches the real stderr.
template <typename F>
static auto without_library_messages(F &&read) {
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    std::fflush(stderr);
    struct Restore {
        int saved = dup(STDERR_FILENO);
        ~Restore() {
            std::fflush(stderr);
            dup2(saved, STDERR_FILENO);
            if (__sanitizer_set_report_fd)
                __sanitizer_set_report_fd(reinterpret_cast<void *>(intptr_t(STDERR_FILENO)));
            close(saved);
        }
    } restore;
    if (__sanitizer_set_report_fd)
        __sanitizer_set_report_fd(reinterpret_cast<void *>(intptr_t(restore.saved)));
    int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    close(null);
    return read();
}

Image read_image(const fs::path &file) {
    try {
        if (file.extension() == ".exr")
            return without_library_messages([&] { return exr::read(file); });
        std::string ext = file.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        if (ext == ".png") return png::read(file);
        return without_library_messages([&] { return image_module().read(file); });
    } catch (const Error &e) {
        throw Error(fmt::format("cannot read image '{}': {}", file.string(), e.message()));
    }
}

ColorImage read_color_image(const std::filesystem::path &file, bool raw) {
    Image img = read_image(file);
    const std::string &format = img.metadata["radiant:source_format"];
    const bool srgb = !raw && format != "half" && format != "float" && format != "double";
    auto linear = [](float v) {
        return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
    };
    ColorImage out;
    out.width = img.width, out.height = img.height;
    const size_t nc = img.channels.size();
    out.texels.resize(size_t(img.width) * img.height);
    for (size_t i = 0; i < out.texels.size(); ++i) {
        const float *p = &img.data[i * nc];
        Color c = nc >= 3 ? Color(p[0], p[1], p[2]) : Color(p[0]);
        if (srgb)
            for (int k = 0; k < 3; ++k) c[k] = linear(c[k]);
        out.texels[i] = c;
    }
    return out;
}

} // namespace radiant
