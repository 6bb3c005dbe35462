#include "ply_header.h"
#include "radiant/error.h"
#include "radiant/logging.h"

#include <cstring>
#include <map>
#include <sstream>

namespace radiant::ply {

namespace {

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

} // namespace

int Element::find(const std::string &n) const {
    for (size_t i = 0; i < props.size(); ++i)
        if (props[i].name == n && !props[i].list) return int(i);
    return -1;
}

Header parse_header(const unsigned char *data, size_t size) {
    Header h;
    size_t pos = 0;
    // Lines as std::getline gives them: up to a '\n' (dropped) or the end of the file.
    auto next_line = [&](std::string &line) {
        if (pos >= size) return false;
        const void *nl = std::memchr(data + pos, '\n', size - pos);
        size_t end = nl ? size_t(static_cast<const unsigned char *>(nl) - data) : size;
        line.assign(reinterpret_cast<const char *>(data + pos), end - pos);
        pos = nl ? end + 1 : size;
        return true;
    };
    std::string line;
    if (!next_line(line) || line.substr(0, 3) != "ply") fail("not a PLY file");
    bool have_format = false;
    while (next_line(line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string key;
        if (!(words >> key) || key == "comment" || key == "obj_info") continue;
        if (key == "end_header") {
            if (!have_format) fail("the PLY header has no format line");
            h.data_offset = pos;
            return h;
        }
        if (key == "format") {
            std::string f, version;
            words >> f >> version;
            if (f == "ascii")
                h.format = Format::Ascii;
            else if (f == "binary_little_endian")
                h.format = Format::LittleEndian;
            else if (f == "binary_big_endian")
                h.format = Format::BigEndian;
            else
                fail("unknown PLY format '{}'", f);
            if (version != "1.0") fail("unknown PLY version '{}'", version);
            have_format = true;
        } else if (key == "element") {
            Element e;
            if (!(words >> e.name >> e.count)) fail("bad PLY element line '{}'", line);
            h.elements.push_back(e);
        } else if (key == "property") {
            if (h.elements.empty()) fail("PLY property before any element");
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
            h.elements.back().props.push_back(p);
        } else {
            fail("unknown PLY header line '{}'", line);
        }
    }
    fail("the PLY header has no end_header");
}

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

} // namespace radiant::ply
