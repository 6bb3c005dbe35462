// A PLY file's header: its elements, their properties and the file's encoding, and Mitsuba 3's
// grouping of the extra properties into mesh attributes. ply_reader.cpp reads the data.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace radiant::ply {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Format { Ascii, LittleEndian, BigEndian };

/// Bytes of one binary value of type `t`.
inline size_t size_of(Type t) {
    static constexpr size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[int(t)];
}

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
    /// The index of the scalar property `n`, or -1.
    int find(const std::string &n) const;
};

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
    /// Where the data starts: the byte after the end_header line.
    size_t data_offset = 0;
};

/// Parses the header at the start of `data`; throws radiant::Error on a malformed one.
Header parse_header(const unsigned char *data, size_t size);

/// An attribute being filled: its name and, per channel, the property it reads.
struct AttributeSource {
    std::string name;
    std::vector<int> props;
};

/// Mitsuba 3's grouping of the properties of `e` that are not geometry (`reserved`) into
/// attributes named `prefix` + ... (see ply_reader.h); warns about the ones it leaves out, as
/// Mitsuba does.
std::vector<AttributeSource> group_attributes(const Element &e, const std::string &prefix,
                                              std::set<std::string> reserved,
                                              const std::string &path);

} // namespace radiant::ply
