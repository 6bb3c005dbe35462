// Reads Mitsuba 3 XML scene files into plugin objects.
#pragma once

#include "radiant/scene.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace radiant {

struct ParserOptions {
    /// -D name=value overrides of <default> values.
    std::map<std::string, std::string> defines;
    /// Replaces the scene's integrator type (--integrator), keeping the parameters the new one
    /// reads (the rest are warned about).
    std::string integrator;
    /// Replaces the sampler's sample_count (--spp) and seed (--seed) when set.
    int64_t spp = -1;
    int64_t seed = -1;
    /// Which of the scene's sensors renders, in file order (--sensor, Mitsuba's -s).
    int64_t sensor = 0;
};

/// Parses `file` and creates every object it declares. Errors carry file:line:col. `inputs`,
/// when given, receives `file` and every file the scene names (includes, meshes, textures).
SceneObjects load_scene_file(const std::filesystem::path &file, const ParserOptions &opts = {},
                             std::vector<std::filesystem::path> *inputs = nullptr);
/// The same for a scene given as a string; `name` is used in error messages and relative
/// file names resolve against `base_dir` (default: the current folder).
SceneObjects load_scene_string(const std::string &xml, const ParserOptions &opts = {},
                               const std::string &name = "<string>",
                               const std::filesystem::path &base_dir = {});

} // namespace radiant
