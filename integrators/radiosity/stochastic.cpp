// Stochastic Jacobi radiosity (Bekaert, Neumann, Sbert et al., incremental shooting): each
// iteration shoots the radiosity that the previous one received, as rays from points
// uniform on the patches, picked in proportion to their unshot power, in cosine-distributed
// directions; a ray's hit patch receives the power the ray carries, times its reflectance.
// No form factor is ever computed or stored: the rays sample them. Each iteration is one
// bounce, so a bounce limit is an iteration count. Rays are traced in fixed chunks summed in
// order, so the result does not depend on the thread count.
#include "solver.h"

#include "radiant/discrete.h"
#include "radiant/scene.h"
#include "radiant/warp.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

namespace radiant::radiosity {

SolveStats solve_stochastic(const Scene &scene, PatchMesh &mesh, const SolveOptions &o) {
    auto start = std::chrono::steady_clock::now();
    mesh.subdivide_uniformly();
    std::vector<uint32_t> leaf = mesh.leaves();
    std::vector<Element> &el = mesh.elements();
    const size_t n = leaf.size();
    std::vector<uint32_t> index_of(el.size(), 0);
    std::vector<Color> unshot(n);
    for (size_t i = 0; i < n; ++i) {
        index_of[leaf[i]] = uint32_t(i);
        el[leaf[i]].B = unshot[i] = el[leaf[i]].emit;
    }
    const double power = emitted_power(mesh);
    const float eps = 1e-5f * mesh.scene_diagonal();
    constexpr size_t Chunks = 64;
    std::vector<std::vector<Color>> received(Chunks, std::vector<Color>(n));
    SolveStats st;
    st.patches = n;
    const uint32_t max_iter = o.limited() ? o.bounces : 1000;
    for (uint32_t it = 0; it < max_iter && power > 0; ++it) {
        std::vector<float> p(n);
        double total = 0;
        for (size_t i = 0; i < n; ++i) total += p[i] = el[leaf[i]].area * unshot[i].mean();
        st.residual = total / power;
        if (!o.limited() && st.residual < o.residual) break;
        DiscreteDistribution pick(p);
        if (pick.empty()) break;
        // Rays in proportion to the power left: `rays_per_patch` per patch for the emission.
        const size_t rays = std::max<size_t>(n, size_t(double(o.rays_per_patch) * n * st.residual));
        tbb::parallel_for(size_t(0), Chunks, [&](size_t c) {
            std::vector<Color> &acc = received[c];
            std::fill(acc.begin(), acc.end(), Color());
            Rng rng(pair_seed(it, c, 7), o.seed);
            for (size_t r = c; r < rays; r += Chunks) {
                float u = rng.next();
                uint32_t i = pick.sample(u);
                const Element &s = el[leaf[i]];
                // The ray carries the patch's unshot power divided by its pick probability.
                Color carried = unshot[i] * (s.area * float(total) / (p[i] * float(rays)));
                float su = std::sqrt(rng.next()), v = rng.next();
                Point3f x = s.p[0] * (1 - su) + s.p[1] * (su * (1 - v)) + s.p[2] * (su * v);
                Vector3f d = Frame(s.n).to_world(
                    warp::square_to_cosine_hemisphere({rng.next(), rng.next()}));
                SurfaceInteraction y = scene.ray_intersect(Ray(x, d, eps, Inf));
                if (!y.is_valid()) continue;
                float b1, b2;
                uint32_t e = mesh.locate(y, b1, b2);
                if (e == NoChild || dot(el[e].n, d) >= 0 || !(el[e].area > 0)) continue;
                acc[index_of[e]] += el[e].rho * carried / el[e].area;
            }
        });
        std::fill(unshot.begin(), unshot.end(), Color());
        for (size_t c = 0; c < Chunks; ++c)
            for (size_t j = 0; j < n; ++j) unshot[j] += received[c][j];
        for (size_t j = 0; j < n; ++j) el[leaf[j]].B += unshot[j];
        st.form_factors += rays;
        ++st.iterations;
        if (o.stopped(st)) break;
    }
    mesh.pull();
    st.elements = el.size();
    st.bytes = el.size() * (sizeof(Element) + sizeof(uint32_t)) + (Chunks + 1) * n * sizeof(Color);
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return st;
}

} // namespace radiant::radiosity
