// The reference scenes of scenes/validation/list.txt: reading the list, rendering a scene with
// the moment integrator around its integrator (or another one), and reading its Mitsuba 3
// reference. Shared by the reference tests and `radiant test-plugin`.
#pragma once

#include "radiant/compare.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace radiant::test {

struct RefScene {
    std::string name, file;
    std::map<std::string, std::string> defines;
    /// Words after '!' in the list: whitted, mis-blind, speed-only, ...
    std::set<std::string> flags;
    /// Samples per pixel of the reference test (!spp=N in the list; 0: the suite's default),
    /// for scenes too noisy for the power checks at the default.
    uint32_t test_spp = 0;
    /// Another scene whose reference this one shares (!ref=NAME), for an image that must
    /// equal another's; empty: its own.
    std::string reference;
    /// The integrator the tests render the scene with, where its flags do not say: the one a
    /// !own-integrator scene names (direct, ptracer), or NAME of !integrator=NAME, which
    /// replaces the one the file names (the reference stays the file's); empty otherwise.
    std::string integrator;
};

/// The folder holding scenes/validation and scenes/refs: the source tree, or share/radiant
/// beside an installed program. Empty when neither exists.
std::filesystem::path reference_root();

/// The list's scenes, without those marked !speed-only.
std::vector<RefScene> read_reference_list(const std::filesystem::path &root);

/// Renders `s` at `spp` with `seed`, wrapped in `moment` (unless `moments` is false: the
/// estimate then has no variance), after replacing the first `from` in
/// the scene text by `to` and applying `defines` over the list's. Throws when `from` is absent.
/// `from` sees the scene with the integrator of !integrator=NAME already in place.
Estimate render_reference_scene(const std::filesystem::path &root, const RefScene &s,
                                const std::map<std::string, std::string> &defines,
                                const std::string &from, const std::string &to, uint32_t spp,
                                uint32_t seed, bool moments = true);

/// The Mitsuba 3 reference of `s` (mean and per-sample variance).
Estimate read_reference(const std::filesystem::path &root, const RefScene &s);

/// The text of the integrator element the list's scenes use.
inline const std::string PathIntegratorTag = "<integrator type=\"path\">";

/// The integrator a scene renders with: NAME for !integrator=NAME, its own for the
/// !own-integrator scenes, `volpath` for the other !volpath scenes (participating media,
/// which `path` ignores), `path` for the rest.
std::string scene_integrator(const RefScene &s);
/// Its integrator element, the text a test replaces to render the scene with another one.
std::string integrator_tag(const RefScene &s);

} // namespace radiant::test
