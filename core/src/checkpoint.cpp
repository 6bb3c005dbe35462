#include "radiant/checkpoint.h"
#include "radiant/error.h"

#include <fstream>
#include <iterator>
#include <unistd.h>

namespace fs = std::filesystem;

namespace radiant {

namespace {

// The format's version is the last character before the newline: 2 added `RenderState::extra`.
constexpr char Magic[] = "radiant render state 2\n";

struct Fnv {
    uint64_t h = 1469598103934665603ull;
    void add(const void *data, size_t n) {
        const auto *p = static_cast<const unsigned char *>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    }
    void add(const std::string &s) {
        uint64_t n = s.size();
        add(&n, sizeof n);
        add(s.data(), s.size());
    }
};

uint64_t hash_file(const fs::path &file, Fnv &fnv) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read '{}' to fingerprint the scene", file.string()));
    fnv.add(std::string((std::istreambuf_iterator<char>(in)), {}));
    return fnv.h;
}

template <typename T>
void put(std::ostream &out, const T &v) {
    out.write(reinterpret_cast<const char *>(&v), sizeof v);
}
template <typename T>
bool get(std::istream &in, T &v) {
    return bool(in.read(reinterpret_cast<char *>(&v), sizeof v));
}
void put_string(std::ostream &out, const std::string &s) {
    put(out, uint64_t(s.size()));
    out.write(s.data(), std::streamsize(s.size()));
}
bool get_string(std::istream &in, std::string &s) {
    uint64_t n;
    if (!get(in, n) || n > 4096) return false;
    s.resize(n);
    return bool(in.read(s.data(), std::streamsize(n)));
}

} // namespace

CheckpointKey checkpoint_key(const std::vector<fs::path> &inputs, const ParserOptions &opts,
                             uint64_t seed) {
    CheckpointKey key;
    Fnv scene, rest, params;
    if (!inputs.empty()) key.scene = hash_file(inputs.front(), scene);
    for (size_t i = 1; i < inputs.size(); ++i) key.inputs = hash_file(inputs[i], rest);
    for (const auto &[name, value] : opts.defines) params.add(name), params.add(value);
    params.add(opts.integrator);
    params.add(&opts.sensor, sizeof opts.sensor);
    key.parameters = params.h;
    key.seed = seed;
    return key;
}

void write_checkpoint(const fs::path &path, const CheckpointKey &key, const RenderState &state) {
    fs::path tmp = path;
    tmp += fmt::format(".tmp{}", getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw Error(fmt::format("cannot write the render state '{}'", tmp.string()));
        out.write(Magic, sizeof Magic - 1);
        put_string(out, key.version);
        put(out, key.scene), put(out, key.inputs), put(out, key.parameters), put(out, key.seed);
        put(out, state.spp);
        for (const auto *list : {&state.tiles, &state.moments}) {
            put(out, uint64_t(list->size()));
            for (const auto &tile : *list) {
                put(out, uint64_t(tile.size()));
                out.write(reinterpret_cast<const char *>(tile.data()),
                          std::streamsize(tile.size() * sizeof(double)));
            }
        }
        put(out, uint64_t(state.extra.size()));
        out.write(reinterpret_cast<const char *>(state.extra.data()),
                  std::streamsize(state.extra.size() * sizeof(double)));
        if (!out.flush())
            throw Error(fmt::format("cannot write the render state '{}'", tmp.string()));
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(fmt::format("cannot write the render state '{}'", path.string()));
    }
}

RenderState read_checkpoint(const fs::path &path, const CheckpointKey &key) {
    auto refuse = [&](const std::string &why) -> Error {
        return Error(fmt::format("cannot resume from '{}': {}", path.string(), why));
    };
    std::ifstream in(path, std::ios::binary);
    if (!in) throw refuse("cannot read it");
    std::string magic(sizeof Magic - 1, '\0');
    if (!in.read(magic.data(), std::streamsize(magic.size())) ||
        magic.substr(0, magic.size() - 2) != std::string(Magic, sizeof Magic - 3))
        throw refuse("it is not a radiant render state");
    if (magic != Magic) throw refuse("it was saved by another radiant version");
    CheckpointKey saved;
    RenderState state;
    if (!get_string(in, saved.version) || !get(in, saved.scene) || !get(in, saved.inputs) ||
        !get(in, saved.parameters) || !get(in, saved.seed) || !get(in, state.spp))
        throw refuse("the file is truncated or damaged");
    if (saved.version != key.version)
        throw refuse(
            fmt::format("it was saved by radiant {}, this is {}", saved.version, key.version));
    if (saved.scene != key.scene) throw refuse("it was saved for another scene file");
    if (saved.inputs != key.inputs)
        throw refuse("a file the scene names (an include, mesh or texture) has changed");
    if (saved.parameters != key.parameters)
        throw refuse("it was saved with other parameters (-D, --integrator or --sensor)");
    if (saved.seed != key.seed)
        throw refuse(fmt::format("it was saved with seed {}, this render has seed {}", saved.seed,
                                 key.seed));
    auto read_doubles = [&](std::vector<double> &v) {
        uint64_t n;
        if (!get(in, n) || n > (uint64_t(1) << 32))
            throw refuse("the file is truncated or damaged");
        v.resize(n);
        if (!in.read(reinterpret_cast<char *>(v.data()), std::streamsize(n * sizeof(double))))
            throw refuse("the file is truncated or damaged");
    };
    for (auto *list : {&state.tiles, &state.moments}) {
        uint64_t tiles = 0;
        if (!get(in, tiles) || tiles > (uint64_t(1) << 24))
            throw refuse("the file is truncated or damaged");
        list->resize(tiles);
        for (auto &tile : *list) read_doubles(tile);
    }
    read_doubles(state.extra);
    return state;
}

} // namespace radiant
