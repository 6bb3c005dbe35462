// Checkpoints: a sample-based render's state saved to a file, to resume it later bit for bit.
#pragma once

#include "radiant/integrator.h"
#include "radiant/parser.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace radiant {

/// What a saved state must match to be resumed: each part is checked on its own, so that a
/// refusal says which one differs.
struct CheckpointKey {
    std::string version = RADIANT_VERSION;
    /// FNV-1a hashes of the scene file, of every other file it names (includes, meshes,
    /// textures) in the order read, and of the parameters (-D values and --integrator).
    uint64_t scene = 0, inputs = 0, parameters = 0;
    uint64_t seed = 0;
};

/// The key of a scene loaded from `inputs` (the scene file first, as `load_scene_file` lists
/// them) with `opts`, rendered with `seed`. Throws when a file cannot be read.
CheckpointKey checkpoint_key(const std::vector<std::filesystem::path> &inputs,
                             const ParserOptions &opts, uint64_t seed);
/// Writes `state` under `key` to `path` atomically (a temporary file, then a rename).
void write_checkpoint(const std::filesystem::path &path, const CheckpointKey &key,
                      const RenderState &state);
/// Reads the state saved at `path`; throws one clear line when it is not a radiant state or
/// was saved for another version, scene, input file, parameter set or seed than `key`.
RenderState read_checkpoint(const std::filesystem::path &path, const CheckpointKey &key);

} // namespace radiant
