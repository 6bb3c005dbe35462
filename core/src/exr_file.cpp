#include "exr_file.h"
#include "radiant/error.h"

#include <fmt/format.h>

#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <algorithm>
#include <cctype>

namespace radiant::exr {

namespace {

/// A channel's rank in its layer: R, G, B, A first (as OpenImageIO reads them), then the rest.
int special_rank(std::string suffix) {
    std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    static const char *order[][2] = {{"r", "red"}, {"g", "green"}, {"b", "blue"}, {"a", "alpha"}};
    for (int i = 0; i < 4; ++i)
        if (suffix == order[i][0] || suffix == order[i][1]) return i;
    return 4;
}

struct Channel {
    std::string name, layer;
    int rank, position;
    Imf::PixelType type;
};

} // namespace

Image read(const std::filesystem::path &file) {
    try {
        Imf::InputFile in(file.c_str());
        const Imf::Header &header = in.header();
        const Imath::Box2i dw = header.dataWindow();
        const int64_t width = int64_t(dw.max.x) - dw.min.x + 1;
        const int64_t height = int64_t(dw.max.y) - dw.min.y + 1;
        std::vector<Channel> channels;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            std::string name = it.name();
            size_t dot = name.rfind('.');
            std::string layer = dot == std::string::npos ? "" : name.substr(0, dot);
            channels.push_back({name, layer, special_rank(name.substr(dot + 1)),
                                int(channels.size()), it.channel().type});
        }
        std::sort(channels.begin(), channels.end(), [](const Channel &a, const Channel &b) {
            return std::tie(a.layer, a.rank, a.position) < std::tie(b.layer, b.rank, b.position);
        });
        // A corrupt header must not ask for terabytes: 2^29 values (2 GiB of floats) is far
        // beyond any texture or environment map.
        const double values = double(width) * double(height) * double(channels.size());
        if (width <= 0 || height <= 0 || channels.empty() || values > double(1 << 29))
            throw Error(fmt::format("its size {}x{} with {} channel(s) is invalid or too large",
                                    width, height, channels.size()));
        Image img;
        img.width = int(width), img.height = int(height);
        const size_t nc = channels.size();
        img.data.resize(size_t(values));
        Imf::FrameBuffer fb;
        bool all_half = true, all_uint = true;
        for (size_t c = 0; c < nc; ++c) {
            img.channels.push_back(channels[c].name);
            all_half &= channels[c].type == Imf::HALF;
            all_uint &= channels[c].type == Imf::UINT;
            fb.insert(channels[c].name,
                      Imf::Slice::Make(Imf::FLOAT, img.data.data() + c, dw, nc * sizeof(float),
                                       size_t(width) * nc * sizeof(float)));
        }
        in.setFrameBuffer(fb);
        in.readPixels(dw.min.y, dw.max.y);
        for (auto it = header.begin(); it != header.end(); ++it) {
            const Imf::Attribute &a = it.attribute();
            if (auto *s = dynamic_cast<const Imf::StringAttribute *>(&a))
                img.metadata[it.name()] = s->value();
            else if (auto *i = dynamic_cast<const Imf::IntAttribute *>(&a))
                img.metadata[it.name()] = std::to_string(i->value());
            else if (auto *f = dynamic_cast<const Imf::FloatAttribute *>(&a))
                img.metadata[it.name()] = fmt::format("{}", f->value());
        }
        img.metadata["radiant:source_format"] = all_half ? "half" : all_uint ? "uint" : "float";
        return img;
    } catch (const Error &) {
        throw;
    } catch (const std::exception &e) {
        std::string what = e.what();
        throw Error(what.substr(0, what.find('\n')));
    }
}

void write(const Image &img, const std::filesystem::path &file) {
    try {
        Imf::Header header(img.width, img.height);
        header.compression() = Imf::ZIP_COMPRESSION;
        for (const auto &[k, v] : img.metadata) header.insert(k, Imf::StringAttribute(v));
        Imf::FrameBuffer fb;
        const size_t nc = img.channels.size();
        for (size_t c = 0; c < nc; ++c) {
            header.channels().insert(img.channels[c], Imf::Channel(Imf::FLOAT));
            fb.insert(
                img.channels[c],
                Imf::Slice(Imf::FLOAT,
                           const_cast<char *>(reinterpret_cast<const char *>(img.data.data() + c)),
                           nc * sizeof(float), size_t(img.width) * nc * sizeof(float)));
        }
        Imf::OutputFile out(file.c_str(), header);
        out.setFrameBuffer(fb);
        out.writePixels(img.height);
    } catch (const Error &) {
        throw;
    } catch (const std::exception &e) {
        std::string what = e.what();
        throw Error(what.substr(0, what.find('\n')));
    }
}

} // namespace radiant::exr
