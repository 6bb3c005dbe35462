// The benchmarks' scenes: a reference scene of scenes/validation/list.txt at its list
// settings, with fixed sets of rays to trace through it.
#pragma once

#include "radiant/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace radiant::bench {

struct Loaded {
    std::unique_ptr<Scene> scene;
    /// Camera rays through random film positions, camera rays in scanline order (neighbours
    /// in a batch are neighbouring pixels), and rays bounced once off the first hit in a
    /// random direction of the upper hemisphere.
    std::vector<Ray> camera, coherent, bounce;
};

/// Loads list scene `name` once (later calls return the same object); thread-safe.
Loaded &load(const std::string &name);

} // namespace radiant::bench
