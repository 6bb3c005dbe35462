#include "xml_values.h"
#include "radiant/logging.h"
#include "spectrum.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace radiant::xml {

void check_attributes(const File &f, pugi::xml_node n,
                      std::initializer_list<const char *> allowed) {
    for (pugi::xml_attribute a : n.attributes()) {
        bool ok = false;
        for (const char *name : allowed) ok |= std::string(a.name()) == name;
        if (!ok)
            throw Error(fmt::format("<{}> has no attribute '{}'", n.name(), a.name()), f.loc(n));
    }
}

std::vector<double> numbers(const File &f, pugi::xml_node n, const std::string &s) {
    std::vector<double> v;
    const char *p = s.data(), *end = s.data() + s.size();
    while (p < end) {
        while (p < end && (std::isspace((unsigned char)*p) || *p == ',')) ++p;
        if (p == end) break;
        double x;
        auto [q, ec] = std::from_chars(p, end, x);
        if (ec != std::errc() || (q < end && !std::isspace((unsigned char)*q) && *q != ','))
            throw Error(fmt::format("'{}' is not a list of numbers", s), f.loc(n));
        v.push_back(x);
        p = q;
    }
    return v;
}

Vector3f vec3(const File &f, pugi::xml_node n, float def, const AttrReader &attr) {
    if (n.attribute("value")) {
        auto v = numbers(f, n, attr(f, n, "value"));
        if (v.size() == 1) return Vector3f(float(v[0]));
        if (v.size() != 3)
            throw Error(fmt::format("<{}> needs 1 or 3 values, got {}", n.name(), v.size()),
                        f.loc(n));
        return {float(v[0]), float(v[1]), float(v[2])};
    }
    Vector3f r(def);
    const char *axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        if (n.attribute(axes[i])) {
            auto v = numbers(f, n, attr(f, n, axes[i]));
            if (v.size() != 1) throw Error("expected one number", f.loc(n));
            r[i] = float(v[0]);
        }
    return r;
}

Transform parse_transform(const File &f, pugi::xml_node node, const AttrReader &attr) {
    Transform t;
    for (pugi::xml_node c : node.children()) {
        if (c.type() != pugi::node_element) continue;
        std::string tag = c.name();
        Transform op;
        if (tag == "translate") {
            check_attributes(f, c, {"value", "x", "y", "z"});
            op = Transform::translate(vec3(f, c, 0, attr));
        } else if (tag == "scale") {
            check_attributes(f, c, {"value", "x", "y", "z"});
            Vector3f v = vec3(f, c, 1, attr);
            if (v.x == 0 || v.y == 0 || v.z == 0)
                throw Error("a scale by zero makes the transform singular", f.loc(c));
            op = Transform::scale(v);
        } else if (tag == "rotate") {
            check_attributes(f, c, {"value", "x", "y", "z", "angle"});
            auto angle = numbers(f, c, attr(f, c, "angle"));
            if (angle.size() != 1) throw Error("rotate needs one angle", f.loc(c));
            Vector3f axis = vec3(f, c, 0, attr);
            // Mitsuba 3 uses the axis as written; so does radiant, so that files render alike.
            if (std::abs(squared_norm(axis) - 1) > 1e-4f)
                warn("{}: rotate axis ({}, {}, {}) is not unit length; as in Mitsuba 3 it is used "
                     "as given, which also scales and shears (normalize it for a rotation)",
                     f.loc(c).str(), axis.x, axis.y, axis.z);
            try {
                op = Transform::rotate(axis, float(angle[0]), false);
            } catch (const Error &e) {
                throw Error(e.message(), f.loc(c));
            }
        } else if (tag == "matrix") {
            check_attributes(f, c, {"value"});
            auto v = numbers(f, c, attr(f, c, "value"));
            if (v.size() != 16 && v.size() != 9)
                throw Error(fmt::format("matrix needs 16 or 9 values, got {}", v.size()), f.loc(c));
            Matrix4 m = Matrix4::identity();
            int n = v.size() == 16 ? 4 : 3;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) m.m[i][j] = v[i * n + j];
            try {
                op = Transform(m);
            } catch (const Error &e) {
                throw Error(e.message(), f.loc(c));
            }
        } else if (tag == "lookat") {
            check_attributes(f, c, {"origin", "target", "up"});
            auto vec = [&](const char *a, bool req) -> Vector3f {
                if (!req && !c.attribute(a)) return {0, 1, 0};
                auto v = numbers(f, c, attr(f, c, a));
                if (v.size() != 3) throw Error(fmt::format("'{}' needs 3 values", a), f.loc(c));
                return {float(v[0]), float(v[1]), float(v[2])};
            };
            try {
                op = Transform::look_at(vec("origin", true), vec("target", true), vec("up", false));
            } catch (const Error &e) {
                throw Error(e.message(), f.loc(c));
            }
        } else {
            throw Error(fmt::format("<{}> is not a transform operation", tag), f.loc(c));
        }
        t = op * t;
    }
    return t;
}

/// Reads a Mitsuba .spd file: lines of "wavelength value", '#' starts a comment.
static void read_spd(const File &f, pugi::xml_node n, const std::filesystem::path &file,
                     std::vector<double> &wl, std::vector<double> &val) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".spd")
        throw Error(fmt::format("spectrum file '{}' must be a .spd file (lines of wavelength "
                                "and value), as Mitsuba requires",
                                file.string()),
                    f.loc(n));
    std::ifstream in(file);
    if (!in) throw Error(fmt::format("cannot read spectrum file '{}'", file.string()), f.loc(n));
    std::string line;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
        line = line.substr(0, line.find('#'));
        auto v = numbers(f, n, line);
        if (v.empty()) continue;
        if (v.size() != 2)
            throw Error(
                fmt::format("{}:{}: expected a wavelength and a value", file.string(), lineno),
                f.loc(n));
        wl.push_back(v[0]), val.push_back(v[1]);
    }
}

Color parse_spectrum(const File &f, pugi::xml_node n, const AttrReader &attr, int use_int,
                     const std::filesystem::path &file) {
    auto use = SpectrumUse(use_int);
    std::vector<double> wl, val;
    if (!file.empty()) {
        if (n.attribute("value"))
            throw Error("a <spectrum> takes a value or a filename, not both", f.loc(n));
        read_spd(f, n, file, wl, val);
    } else {
        std::string s = attr(f, n, "value");
        if (s.find(':') == std::string::npos) {
            auto v = numbers(f, n, s);
            if (v.size() != 1) throw Error("a uniform spectrum takes one value", f.loc(n));
            return uniform_spectrum_to_rgb(v[0], use);
        }
        std::string item;
        std::stringstream ss(s);
        while (std::getline(ss, item, ',')) {
            size_t colon = item.find(':');
            if (colon == std::string::npos)
                throw Error(fmt::format("'{}' is not wavelength:value", item), f.loc(n));
            auto a = numbers(f, n, item.substr(0, colon)),
                 b = numbers(f, n, item.substr(colon + 1));
            if (a.size() != 1 || b.size() != 1)
                throw Error(fmt::format("'{}' is not wavelength:value", item), f.loc(n));
            wl.push_back(a[0]), val.push_back(b[0]);
        }
    }
    for (size_t i = 1; i < wl.size(); ++i)
        if (!(wl[i] > wl[i - 1])) throw Error("spectrum wavelengths must increase", f.loc(n));
    if (wl.size() < 2) throw Error("a spectrum needs at least two wavelengths", f.loc(n));
    bool clamped = false;
    Color c = spectrum_to_rgb(wl, val, use, &clamped);
    // Outside the sRGB gamut (or above 1 for a reflectance) Mitsuba clamps, and so does radiant.
    if (clamped)
        warn("{}: spectrum is outside the sRGB gamut{}; clamped to ({}, {}, {}) as Mitsuba does",
             f.loc(n).str(), use == SpectrumUse::Bounded ? " or above 1" : "", c.r, c.g, c.b);
    return c;
}

} // namespace radiant::xml
