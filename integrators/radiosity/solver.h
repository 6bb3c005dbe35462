// The two radiosity solvers over a PatchMesh, and what they report.
#pragma once

#include "formfactor.h"
#include "mesher.h"

#include <cstddef>
#include <functional>
#include <limits>

namespace radiant::radiosity {

struct SolveStats {
    size_t patches = 0, elements = 0, links = 0, form_factors = 0, bytes = 0;
    uint32_t iterations = 0;
    double residual = 0, seconds = 0;
    /// Whether `SolveOptions::stop` ended the solve.
    bool stopped = false;
};

struct SolveOptions {
    FormFactorOptions ff;
    /// Light bounces the solution keeps (radiosity leaving a patch after at most this many
    /// reflections); unlimited by default.
    uint32_t bounces = std::numeric_limits<uint32_t>::max();
    /// Stop when the unshot (progressive) or changing (hierarchical) power is below this
    /// fraction of the emitted power.
    double residual = 1e-3;
    /// Hierarchical refinement thresholds: brightness-weighted (power a link carries, relative
    /// to the emitted power) and form factor.
    double epsilon_bf = 1e-4, epsilon_f = 0.5;
    /// Stochastic Jacobi: rays per patch in the first iteration (later ones shoot fewer, in
    /// proportion to the power left).
    uint32_t rays_per_patch = 256;
    /// Progressive refinement's ambient term (Cohen et al. 1988) added to the final solution.
    bool ambient = true;
    uint64_t seed = 0;
    /// Asked after each iteration (shot, for progressive refinement) with the iterations done;
    /// true ends the solve there, with the solution so far (budgets, interrupts, and a resumed
    /// render that must stop where the saved one did).
    std::function<bool(uint32_t)> stop;
    bool stopped(SolveStats &st) const;
    bool limited() const { return bounces != std::numeric_limits<uint32_t>::max(); }
};

/// Progressive refinement (Cohen et al. 1988) over the uniformly subdivided mesh.
SolveStats solve_progressive(const Scene &scene, PatchMesh &mesh, const SolveOptions &o);
/// Stochastic Jacobi radiosity (Bekaert et al.) over the uniformly subdivided mesh; its
/// "form factors" are the rays shot.
SolveStats solve_stochastic(const Scene &scene, PatchMesh &mesh, const SolveOptions &o);
/// Hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991) with BF refinement.
SolveStats solve_hierarchical(const Scene &scene, PatchMesh &mesh, const SolveOptions &o);

/// Total emitted power (area times emitted radiosity, mean over channels) of the roots.
double emitted_power(const PatchMesh &mesh);
/// A per-pair seed, so that the estimates are independent of the evaluation order.
uint64_t pair_seed(uint64_t a, uint64_t b, uint64_t c);

} // namespace radiant::radiosity
