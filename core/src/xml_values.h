// Pieces of the XML parser that read values: source locations, attribute checks, number
// lists, vectors, transforms and spectra (private to core/src).
#pragma once

#include "radiant/color.h"
#include "radiant/error.h"
#include "radiant/transform.h"

#include <pugixml.hpp>

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace radiant::xml {

/// One scene file: its name for messages, its folder and where its lines start.
struct File {
    std::string name;
    std::filesystem::path dir;
    std::vector<size_t> line_starts;
    pugi::xml_document doc;

    SourceLocation loc(size_t offset) const {
        auto it = std::upper_bound(line_starts.begin(), line_starts.end(), offset);
        size_t line = size_t(it - line_starts.begin());
        return {name, int(line), int(offset - line_starts[line - 1] + 1)};
    }
    SourceLocation loc(pugi::xml_node n) const {
        // offset_debug points at the element name; report the '<' before it.
        ptrdiff_t off = n.offset_debug();
        return loc(size_t(off > 0 ? off - 1 : 0));
    }
};

/// Reads attribute `name` of `n` with $name parameters substituted; the parser provides it.
class AttrReader {
public:
    virtual ~AttrReader() = default;
    virtual std::string operator()(const File &f, pugi::xml_node n, const char *name,
                                   bool required = true) const = 0;
};

/// Throws for an attribute of `n` that is not in `allowed`.
void check_attributes(const File &f, pugi::xml_node n, std::initializer_list<const char *> allowed);
/// Numbers separated by commas or spaces.
std::vector<double> numbers(const File &f, pugi::xml_node n, const std::string &s);
/// A point or vector from value="x, y, z" (or one value for all) or x/y/z attributes.
Vector3f vec3(const File &f, pugi::xml_node n, float def, const AttrReader &attr);
/// The operations of a <transform>, composed in file order.
Transform parse_transform(const File &f, pugi::xml_node node, const AttrReader &attr);
/// A <spectrum>: a uniform value, wavelength:value pairs, or the .spd file `file` (already
/// resolved; empty when the element has no filename), converted to RGB for `use` (one of
/// spectrum.h's SpectrumUse values) as Mitsuba 3's RGB variants do.
Color parse_spectrum(const File &f, pugi::xml_node n, const AttrReader &attr, int use,
                     const std::filesystem::path &file);

} // namespace radiant::xml
