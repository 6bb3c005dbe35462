#include "png_file.h"
#include "radiant/error.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace radiant::png {

namespace {

struct Source {
    const unsigned char *data;
    size_t size, pos;
};

/// What decode() hands back; its buffers are malloc'ed, because libpng leaves decode() by
/// longjmp on an error, past any destructor.
struct Decoded {
    png_uint_32 width = 0, height = 0;
    int channels = 0, bits = 0;
    unsigned char *pixels = nullptr;
    png_bytep *rows = nullptr;
    char error[256] = {};
};

void read_bytes(png_structp png, png_bytep out, size_t n) {
    auto *s = static_cast<Source *>(png_get_io_ptr(png));
    if (s->size - s->pos < n) png_error(png, "the file ends early");
    std::memcpy(out, s->data + s->pos, n);
    s->pos += n;
}

void on_error(png_structp png, png_const_charp message) {
    auto *d = static_cast<Decoded *>(png_get_error_ptr(png));
    std::snprintf(d->error, sizeof d->error, "%s", message);
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

/// Decodes `src` into `d` (rows of 8- or 16-bit samples, little-endian); false
/// with d.error set on failure. Nothing here may own a resource through a destructor.
bool decode(Source &src, Decoded &d) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d, on_error, on_warning);
    if (!png) return std::snprintf(d.error, sizeof d.error, "out of memory"), false;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        return std::snprintf(d.error, sizeof d.error, "out of memory"), false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        std::free(d.rows), std::free(d.pixels);
        d.rows = nullptr, d.pixels = nullptr;
        if (!d.error[0]) std::snprintf(d.error, sizeof d.error, "out of memory");
        return false;
    }
    png_set_read_fn(png, &src, read_bytes);
    png_read_info(png, info);
    const int type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_swap(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    d.width = png_get_image_width(png, info), d.height = png_get_image_height(png, info);
    d.channels = png_get_channels(png, info), d.bits = png_get_bit_depth(png, info);
    // A corrupt header must not ask for terabytes: 2^29 values (2 GiB of floats) is far beyond
    // any texture or environment map.
    if (double(d.width) * d.height * d.channels > double(1 << 29))
        png_error(png, "its size is too large");
    const size_t row_bytes = png_get_rowbytes(png, info);
    d.pixels = static_cast<unsigned char *>(std::malloc(row_bytes * d.height));
    d.rows = static_cast<png_bytep *>(std::malloc(sizeof(png_bytep) * d.height));
    if (!d.pixels || !d.rows) png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < d.height; ++y) d.rows[y] = d.pixels + y * row_bytes;
    png_read_image(png, d.rows);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

} // namespace

Image read(const std::filesystem::path &file) {
    errno = 0;
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(std::string("cannot open the file") +
                    (errno ? std::string(": ") + std::strerror(errno) : std::string()));
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) throw Error("not a PNG file");
    Source src{bytes.data(), bytes.size(), 0};
    Decoded d;
    const bool ok = decode(src, d);
    struct Free {
        Decoded &d;
        ~Free() { std::free(d.rows), std::free(d.pixels); }
    } release{d};
    if (!ok) throw Error(d.error);
    static const std::vector<std::string> names[] = {
        {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    if (d.channels < 1 || d.channels > 4 || (d.bits != 8 && d.bits != 16))
        throw Error("unsupported PNG layout");
    Image img;
    img.width = int(d.width), img.height = int(d.height);
    img.channels = names[d.channels - 1];
    const size_t n = size_t(d.width) * d.height * d.channels;
    img.data.resize(n);
    // OpenImageIO's conversion (value times the reciprocal of the largest value), so that
    // textures read the same through either reader.
    if (d.bits == 8) {
        for (size_t i = 0; i < n; ++i) img.data[i] = float(d.pixels[i]) * (1.0f / 255);
    } else {
        for (size_t i = 0; i < n; ++i) {
            const unsigned char *b = d.pixels + 2 * i;
            img.data[i] = float(uint16_t(b[0] | b[1] << 8)) * (1.0f / 65535);
        }
    }
    img.metadata["radiant:source_format"] = d.bits == 8 ? "uint8" : "uint16";
    return img;
}

} // namespace radiant::png
