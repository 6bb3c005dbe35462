// Saving and loading a radiosity solution: the element trees and the leaves' radiosity,
// stamped with a hash of what the solution depends on (every input triangle, its reflectance
// and emission, and the bounce limit) but not the camera, so that other views of the same
// scene render from it without solving again.
#pragma once

#include "mesher.h"

#include <string>

namespace radiant::radiosity {

/// Hash of the unsubdivided mesh (positions, reflectance, emission) and the bounce limit.
uint64_t solution_hash(const PatchMesh &mesh, uint32_t bounces);
void save_solution(const std::string &file, const PatchMesh &mesh, uint64_t hash);
/// Rebuilds the trees of a fresh mesh from the file; throws when the file belongs to another
/// scene (hash mismatch) or is not a solution file.
void load_solution(const std::string &file, PatchMesh &mesh, uint64_t hash);

} // namespace radiant::radiosity
