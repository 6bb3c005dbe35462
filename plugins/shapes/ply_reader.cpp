#include "ply_reader.h"
#include "mapped_file.h"
#include "ply_header.h"
#include "radiant/logging.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>

namespace radiant {

using ply::AttributeSource;
using ply::Element;
using ply::Format;
using ply::size_of;
using ply::Type;

namespace {

template <typename T>
double as(const unsigned char *b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return double(v);
}

/// One binary value of type `t` at `src` as a double (exact for every PLY type); `swap` when
/// the file's byte order is not the machine's.
double decode(const unsigned char *src, Type t, bool swap) {
    unsigned char b[8];
    const size_t n = size_of(t);
    std::memcpy(b, src, n);
    if (swap) std::reverse(b, b + n);
    switch (t) {
    case Type::Int8:
        return double(std::bit_cast<int8_t>(b[0]));
    case Type::UInt8:
        return double(b[0]);
    case Type::Int16:
        return as<int16_t>(b);
    case Type::UInt16:
        return as<uint16_t>(b);
    case Type::Int32:
        return as<int32_t>(b);
    case Type::UInt32:
        return as<uint32_t>(b);
    case Type::Float32:
        return as<float>(b);
    case Type::Float64:
        return as<double>(b);
    }
    return 0;
}

bool valid_index(double v) {
    return v >= 0 && v < 4294967296.0 && v == std::floor(v);
}

/// Reads values one after another from the mapped bytes, in the file's encoding.
class ValueReader {
public:
    ValueReader(const unsigned char *begin, const unsigned char *end, Format format)
        : m_p(begin), m_end(end), m_format(format) {}

    double read(Type t) {
        if (m_format == Format::Ascii) {
            // A token as `istream >> std::string` reads one, then strtod over all of it.
            auto space = [](unsigned char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
            while (m_p < m_end && space(*m_p)) ++m_p;
            const unsigned char *start = m_p;
            while (m_p < m_end && !space(*m_p)) ++m_p;
            if (m_p == start) fail("the file ends early");
            std::string token(reinterpret_cast<const char *>(start), size_t(m_p - start));
            char *end = nullptr;
            double v = std::strtod(token.c_str(), &end);
            if (*end != '\0') fail("'{}' is not a number", token);
            return v;
        }
        const size_t n = size_of(t);
        if (size_t(m_end - m_p) < n) fail("the file ends early");
        double v = decode(m_p, t, swap());
        m_p += n;
        return v;
    }
    bool swap() const {
        return (m_format == Format::LittleEndian) != (std::endian::native == std::endian::little);
    }
    const unsigned char *pos() const { return m_p; }
    void seek(const unsigned char *p) { m_p = p; }
    size_t left() const { return size_t(m_end - m_p); }

private:
    const unsigned char *m_p, *m_end;
    Format m_format;
};

/// Reads one element's row: the scalar values into `row`, the vertex index list into `list`.
void read_row(ValueReader &r, const Element &e, std::vector<double> &row,
              std::vector<uint32_t> &list, int list_prop) {
    for (size_t i = 0; i < e.props.size(); ++i) {
        const ply::Property &p = e.props[i];
        if (!p.list) {
            row[i] = r.read(p.type);
            continue;
        }
        double n = r.read(p.count_type);
        if (int(i) == list_prop) list.clear();
        for (double k = 0; k < n; ++k) {
            double v = r.read(p.type);
            if (int(i) != list_prop) continue;
            if (!valid_index(v)) fail("vertex index {} is not a non-negative integer", v);
            list.push_back(uint32_t(v));
        }
    }
}

/// Where each property of a binary row starts (for a list, its count), when every row has
/// the same size: scalars only, or scalars and one list of `list_length` values.
struct Layout {
    std::vector<size_t> offset;
    size_t stride = 0;
};

std::optional<Layout> fixed_layout(const Element &e, size_t list_length) {
    Layout l;
    int lists = 0;
    for (const ply::Property &p : e.props) {
        l.offset.push_back(l.stride);
        if (p.list) {
            if (++lists > 1) return std::nullopt;
            l.stride += size_of(p.count_type) + list_length * size_of(p.type);
        } else {
            l.stride += size_of(p.type);
        }
    }
    if (lists > 0 && list_length == 0) return std::nullopt;
    return l;
}

/// Calls f(n) for every row n < count in parallel; rows are independent, so the result does
/// not depend on the thread count.
template <typename F>
void for_rows(size_t count, F f) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1 << 14),
                      [&](const tbb::blocked_range<size_t> &r) {
                          for (size_t n = r.begin(); n != r.end(); ++n) f(n);
                      });
}

/// What one element's rows fill in the mesh, and where.
struct Target {
    int pos[3], nrm[3], uv[2];
    bool vertex, has_normals, has_uvs, flip_tex;
    int indices = -1;
    std::vector<AttributeSource> sources;
    size_t first_attribute = 0;
    /// The vertices (or triangles) of earlier elements, and their normals and uvs (which
    /// append only where an element has them, so that a mismatch is reported, as row by row).
    size_t base = 0, normal_base = 0, uv_base = 0;

    /// Sizes the mesh for `rows` rows of this element after those of earlier elements; the
    /// element's attributes hold its own rows only.
    void resize(TriangleMesh &m, size_t rows) const {
        if (vertex) {
            m.positions.resize(base + rows);
            if (has_normals) m.normals.resize(normal_base + rows);
            if (has_uvs) m.uvs.resize(uv_base + rows);
        } else {
            m.indices.resize(3 * (base + rows));
        }
        for (size_t a = 0; a < sources.size(); ++a)
            m.attributes[first_attribute + a].values.resize(rows * sources[a].props.size());
    }
    /// Stores row `k` of the element (a vertex, or a triangle of a face), the mesh's vertex or
    /// triangle `base + k`, whose scalar values `get` gives.
    template <typename Get>
    void store(TriangleMesh &m, size_t k, Get get) const {
        const size_t n = base + k;
        if (vertex) {
            m.positions[n] = {float(get(pos[0])), float(get(pos[1])), float(get(pos[2]))};
            if (has_normals)
                m.normals[normal_base + k] = {float(get(nrm[0])), float(get(nrm[1])),
                                              float(get(nrm[2]))};
            if (has_uvs) {
                float v = float(get(uv[1]));
                m.uvs[uv_base + k] = {float(get(uv[0])), flip_tex ? 1 - v : v};
            }
        }
        for (size_t a = 0; a < sources.size(); ++a) {
            float *out = &m.attributes[first_attribute + a].values[k * sources[a].props.size()];
            for (int p : sources[a].props) *out++ = float(get(p));
        }
    }
};

/// Reads the element's rows one by one (any layout, ASCII too).
void read_rows(ValueReader &r, const Element &e, const Target &t, TriangleMesh &m) {
    std::vector<double> row(e.props.size(), 0);
    std::vector<uint32_t> list;
    size_t k = 0;
    for (size_t i = 0; i < e.count; ++i) {
        read_row(r, e, row, list, t.indices);
        // Polygons become fans; each triangle carries its face's attributes.
        size_t copies = t.vertex ? 1 : list.size() >= 3 ? list.size() - 2 : 0;
        t.resize(m, k + copies);
        for (size_t c = 0; c < copies; ++c, ++k) {
            if (!t.vertex) {
                uint32_t *tri = &m.indices[3 * (t.base + k)];
                tri[0] = list[0], tri[1] = list[c + 1], tri[2] = list[c + 2];
            }
            t.store(m, k, [&](int p) { return row[p]; });
        }
    }
}

/// Reads a binary element of fixed row size in parallel, or returns false (and leaves `m` as
/// it was) where read_rows must: its rows differ in size, or one holds a bad vertex index.
bool read_fixed_rows(ValueReader &r, const Element &e, const Target &t, TriangleMesh &m) {
    std::optional<Layout> layout = fixed_layout(e, t.vertex ? 0 : 3);
    if (!layout || (layout->stride > 0 && e.count > r.left() / layout->stride)) return false;
    const unsigned char *data = r.pos();
    const Layout &l = *layout;
    const bool swap = r.swap();
    t.resize(m, e.count);
    std::atomic<bool> irregular = false;
    for_rows(e.count, [&](size_t n) {
        const unsigned char *row = data + n * l.stride;
        auto get = [&](int p) { return decode(row + l.offset[p], e.props[p].type, swap); };
        if (!t.vertex) {
            const ply::Property &p = e.props[t.indices];
            const unsigned char *at = row + l.offset[t.indices];
            bool ok = decode(at, p.count_type, swap) == 3;
            for (int k = 0; k < 3 && ok; ++k) {
                double v = decode(at + size_of(p.count_type) + k * size_of(p.type), p.type, swap);
                ok = valid_index(v);
                m.indices[3 * (t.base + n) + k] = ok ? uint32_t(v) : 0;
            }
            if (!ok) irregular.store(true, std::memory_order_relaxed);
        }
        t.store(m, n, get);
    });
    if (irregular) {
        t.resize(m, 0);
        return false;
    }
    r.seek(data + e.count * l.stride);
    return true;
}

} // namespace

TriangleMesh read_ply(const std::string &path, bool face_normals, bool flip_tex) {
    try {
        MappedFile file(path);
        ply::Header h = ply::parse_header(file.data(), file.size());
        ValueReader reader(file.data() + h.data_offset, file.data() + file.size(), h.format);
        const bool binary = h.format != Format::Ascii;
        TriangleMesh mesh;
        for (const Element &e : h.elements) {
            bool vertex = e.name == "vertex", face = e.name == "face";
            if (!vertex && !face) {
                warn("mesh '{}': skipping PLY element '{}'", path, e.name);
                if (e.props.empty()) continue;
                std::optional<Layout> l = binary ? fixed_layout(e, 0) : std::nullopt;
                if (l && e.count <= reader.left() / l->stride) {
                    reader.seek(reader.pos() + e.count * l->stride);
                    continue;
                }
                std::vector<double> row(e.props.size(), 0);
                std::vector<uint32_t> list;
                for (size_t n = 0; n < e.count; ++n) read_row(reader, e, row, list, -1);
                continue;
            }
            Target t{};
            t.vertex = vertex, t.flip_tex = flip_tex;
            static const char *axes[3][2] = {{"x", "nx"}, {"y", "ny"}, {"z", "nz"}};
            for (int c = 0; c < 3; ++c)
                t.pos[c] = e.find(axes[c][0]), t.nrm[c] = e.find(axes[c][1]);
            t.uv[0] = e.find("u"), t.uv[1] = e.find("v");
            for (auto [a, b] : {std::pair{"texture_u", "texture_v"}, {"s", "t"}})
                if (t.uv[0] < 0 || t.uv[1] < 0) t.uv[0] = e.find(a), t.uv[1] = e.find(b);
            t.has_normals =
                vertex && !face_normals && t.nrm[0] >= 0 && t.nrm[1] >= 0 && t.nrm[2] >= 0;
            t.has_uvs = vertex && t.uv[0] >= 0 && t.uv[1] >= 0;
            for (size_t i = 0; i < e.props.size(); ++i)
                if (e.props[i].list &&
                    (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
                    t.indices = int(i);
            if (vertex && (t.pos[0] < 0 || t.pos[1] < 0 || t.pos[2] < 0))
                fail("the vertices have no x, y, z");
            if (face && t.indices < 0) fail("the faces have no vertex_indices");
            t.sources = ply::group_attributes(
                e, vertex ? "vertex_" : "face_",
                {"x", "y", "z", "nx", "ny", "nz", "u", "v", "texture_u", "texture_v", "s", "t"},
                path);
            t.first_attribute = mesh.attributes.size();
            t.base = vertex ? mesh.positions.size() : mesh.indices.size() / 3;
            t.normal_base = mesh.normals.size(), t.uv_base = mesh.uvs.size();
            for (const AttributeSource &s : t.sources)
                mesh.attributes.push_back({s.name, int(s.props.size()), {}});
            if (!binary || !read_fixed_rows(reader, e, t, mesh)) read_rows(reader, e, t, mesh);
        }
        return mesh;
    } catch (const Error &e) {
        fail("cannot load mesh '{}': {}", path, e.message());
    }
}

} // namespace radiant
