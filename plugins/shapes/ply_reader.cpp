#include "ply_reader.h"
#include "radiant/logging.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace radiant {

namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Format { Ascii, LittleEndian, BigEndian };

struct Property {
    std::string name;
    Type type = Type::Float32;
    /// Lists store a count of type `count_type`, then that many values of `type`.
    bool list = false;
    Type count_type = Type::UInt8;
};

struct Element {
    std::string name;
    size_t count = 0;
    std::vector<Property> props;
    int find(const std::string &n) const {
        for (size_t i = 0; i < props.size(); ++i)
            if (props[i].name == n && !props[i].list) return int(i);
        return -1;
    }
};

bool parse_type(const std::string &s, Type &t) {
    static const std::map<std::string, Type> names = {
        {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
        {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
        {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
        {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
        {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
        {"float64", Type::Float64}};
    auto it = names.find(s);
    if (it == names.end()) return false;
    t = it->second;
    return true;
}

bool is_integer(Type t) {
    return t != Type::Float32 && t != Type::Float64;
}

/// Reads one value at a time in the file's encoding, as a double (exact for every PLY type).
class ValueReader {
public:
    ValueReader(std::istream &in, Format format) : m_in(in), m_format(format) {}

    double read(Type t) {
        if (m_format == Format::Ascii) {
            std::string token;
            if (!(m_in >> token)) fail("the file ends early");
            char *end = nullptr;
            double v = std::strtod(token.c_str(), &end);
            if (*end != '\0') fail("'{}' is not a number", token);
            return v;
        }
        static constexpr size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
        unsigned char b[8];
        size_t n = sizes[int(t)];
        if (!m_in.read(reinterpret_cast<char *>(b), std::streamsize(n)))
            fail("the file ends early");
        bool little = m_format == Format::LittleEndian;
        if (little != (std::endian::native == std::endian::little))
            for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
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

private:
    template <typename T>
    static double as(const unsigned char *b) {
        T v;
        std::memcpy(&v, b, sizeof v);
        return double(v);
    }
    std::istream &m_in;
    Format m_format;
};

std::vector<Element> parse_header(std::istream &in, Format &format) {
    std::vector<Element> elements;
    std::string line;
    if (!std::getline(in, line) || line.substr(0, 3) != "ply") fail("not a PLY file");
    bool have_format = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string key;
        if (!(words >> key) || key == "comment" || key == "obj_info") continue;
        if (key == "end_header") {
            if (!have_format) fail("the PLY header has no format line");
            return elements;
        }
        if (key == "format") {
            std::string f, version;
            words >> f >> version;
            if (f == "ascii")
                format = Format::Ascii;
            else if (f == "binary_little_endian")
                format = Format::LittleEndian;
            else if (f == "binary_big_endian")
                format = Format::BigEndian;
            else
                fail("unknown PLY format '{}'", f);
            if (version != "1.0") fail("unknown PLY version '{}'", version);
            have_format = true;
        } else if (key == "element") {
            Element e;
            if (!(words >> e.name >> e.count)) fail("bad PLY element line '{}'", line);
            elements.push_back(e);
        } else if (key == "property") {
            if (elements.empty()) fail("PLY property before any element");
            Property p;
            std::string type;
            words >> type;
            if (type == "list") {
                std::string count_type;
                words >> count_type >> type;
                p.list = true;
                if (!parse_type(count_type, p.count_type))
                    fail("unknown PLY type '{}'", count_type);
            }
            if (!parse_type(type, p.type) || !(words >> p.name))
                fail("bad PLY property line '{}'", line);
            elements.back().props.push_back(p);
        } else {
            fail("unknown PLY header line '{}'", line);
        }
    }
    fail("the PLY header has no end_header");
}

/// An attribute being filled: its name and, per channel, the property it reads.
struct AttributeSource {
    std::string name;
    std::vector<int> props;
};

/// Mitsuba 3's grouping of the properties that are not geometry into attributes named
/// `prefix` + ... (see ply_reader.h); warns about the ones it leaves out, as Mitsuba does.
std::vector<AttributeSource> group_attributes(const Element &e, const std::string &prefix,
                                              std::set<std::string> reserved,
                                              const std::string &path) {
    std::vector<AttributeSource> out;
    int r = e.find("r"), g = e.find("g"), b = e.find("b");
    if (r < 0 || g < 0 || b < 0) r = e.find("red"), g = e.find("green"), b = e.find("blue");
    if (r >= 0 && g >= 0 && b >= 0) {
        out.push_back({prefix + "color", {r, g, b}});
        if (is_integer(e.props[r].type))
            warn("mesh '{}': {}color has integer values; colours are expected in [0, 1]", path,
                 prefix);
    }
    reserved.insert({"r", "g", "b", "red", "green", "blue"});
    // Postfix sequences by position: x y z w, r g b a, 0 1 2 3, 1 2 3 4.
    static const char *sequences[4] = {"xr01", "yg12", "zb23", "wa34"};
    std::set<std::string> seen;
    for (size_t i = 0; i < e.props.size();) {
        const Property &p = e.props[i];
        size_t cut = p.name.find_last_of('_');
        if (p.list || reserved.count(p.name) || cut == std::string::npos ||
            cut + 2 != p.name.size()) {
            if (!p.list && !reserved.count(p.name))
                warn("mesh '{}': property '{}' ignored (attributes are named prefix_x, "
                     "prefix_r, prefix_0 or prefix_1)",
                     path, p.name);
            ++i;
            continue;
        }
        std::string stem = p.name.substr(0, cut);
        size_t end = i;
        while (end < e.props.size() && !e.props[end].list && e.props[end].name.size() == cut + 2 &&
               e.props[end].name.compare(0, cut, stem) == 0 && e.props[end].name[cut] == '_')
            ++end;
        const char *category = std::strchr(sequences[0], p.name.back());
        int c = category ? int(category - sequences[0]) : -1;
        bool valid = c >= 0 && (end - i == 1 || end - i == 3) && !seen.count(stem);
        for (size_t k = i; valid && k < end; ++k)
            valid = e.props[k].name.back() == sequences[k - i][c];
        if (valid) {
            AttributeSource a{prefix + stem + (c == 1 ? "_color" : ""), {}};
            for (size_t k = i; k < end; ++k) a.props.push_back(int(k));
            out.push_back(a);
            seen.insert(stem);
        } else {
            warn("mesh '{}': properties {}_* ignored (an attribute has 1 or 3 channels in "
                 "x y z, r g b, 0 1 2 or 1 2 3 order, once)",
                 path, stem);
        }
        i = end;
    }
    return out;
}

/// Reads one element's rows: the scalar values into `row`, the vertex index list into `list`.
void read_row(ValueReader &r, const Element &e, std::vector<double> &row,
              std::vector<uint32_t> &list, int list_prop) {
    for (size_t i = 0; i < e.props.size(); ++i) {
        const Property &p = e.props[i];
        if (!p.list) {
            row[i] = r.read(p.type);
            continue;
        }
        double n = r.read(p.count_type);
        if (int(i) == list_prop) list.clear();
        for (double k = 0; k < n; ++k) {
            double v = r.read(p.type);
            if (int(i) != list_prop) continue;
            if (!(v >= 0 && v < 4294967296.0) || v != std::floor(v))
                fail("vertex index {} is not a non-negative integer", v);
            list.push_back(uint32_t(v));
        }
    }
}

} // namespace

TriangleMesh read_ply(const std::string &path, bool face_normals, bool flip_tex) {
    try {
        std::ifstream in(path, std::ios::binary);
        if (!in) fail("cannot open the file");
        Format format = Format::Ascii;
        std::vector<Element> elements = parse_header(in, format);
        ValueReader reader(in, format);
        TriangleMesh mesh;
        std::vector<double> row;
        std::vector<uint32_t> list;
        for (const Element &e : elements) {
            row.assign(e.props.size(), 0);
            bool vertex = e.name == "vertex", face = e.name == "face";
            if (!vertex && !face) {
                warn("mesh '{}': skipping PLY element '{}'", path, e.name);
                for (size_t n = 0; n < e.count; ++n) read_row(reader, e, row, list, -1);
                continue;
            }
            int pos[3] = {e.find("x"), e.find("y"), e.find("z")};
            int nrm[3] = {e.find("nx"), e.find("ny"), e.find("nz")};
            int uv[2] = {e.find("u"), e.find("v")};
            for (auto [a, b] : {std::pair{"texture_u", "texture_v"}, {"s", "t"}})
                if (uv[0] < 0 || uv[1] < 0) uv[0] = e.find(a), uv[1] = e.find(b);
            bool has_normals = !face_normals && nrm[0] >= 0 && nrm[1] >= 0 && nrm[2] >= 0;
            bool has_uvs = uv[0] >= 0 && uv[1] >= 0;
            int indices = -1;
            for (size_t i = 0; i < e.props.size(); ++i)
                if (e.props[i].list &&
                    (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
                    indices = int(i);
            if (vertex && (pos[0] < 0 || pos[1] < 0 || pos[2] < 0))
                fail("the vertices have no x, y, z");
            if (face && indices < 0) fail("the faces have no vertex_indices");
            std::vector<AttributeSource> sources = group_attributes(
                e, vertex ? "vertex_" : "face_",
                {"x", "y", "z", "nx", "ny", "nz", "u", "v", "texture_u", "texture_v", "s", "t"},
                path);
            size_t first = mesh.attributes.size();
            for (const AttributeSource &s : sources)
                mesh.attributes.push_back({s.name, int(s.props.size()), {}});
            for (size_t n = 0; n < e.count; ++n) {
                read_row(reader, e, row, list, indices);
                size_t copies = 1;
                if (vertex) {
                    mesh.positions.push_back(
                        {float(row[pos[0]]), float(row[pos[1]]), float(row[pos[2]])});
                    if (has_normals)
                        mesh.normals.push_back(
                            {float(row[nrm[0]]), float(row[nrm[1]]), float(row[nrm[2]])});
                    if (has_uvs) {
                        float v = float(row[uv[1]]);
                        mesh.uvs.push_back({float(row[uv[0]]), flip_tex ? 1 - v : v});
                    }
                } else {
                    // Polygons become fans; each triangle carries its face's attributes.
                    copies = list.size() >= 3 ? list.size() - 2 : 0;
                    for (size_t k = 0; k < copies; ++k)
                        mesh.indices.insert(mesh.indices.end(),
                                            {list[0], list[k + 1], list[k + 2]});
                }
                for (size_t a = 0; a < sources.size(); ++a)
                    for (size_t c = 0; c < copies; ++c)
                        for (int p : sources[a].props)
                            mesh.attributes[first + a].values.push_back(float(row[p]));
            }
        }
        return mesh;
    } catch (const Error &e) {
        fail("cannot load mesh '{}': {}", path, e.message());
    }
}

} // namespace radiant
