// Progressive refinement radiosity (Cohen, Chen, Wallace and Greenberg 1988): repeatedly
// shoots the unshot radiosity of the patch with the most unshot power to every other patch.
// The form factors from each receiver to the shooter are cast when needed and not stored:
// O(n) memory and O(n) form factors per shot. With a bounce limit the unshot radiosity is kept
// per generation (bounce count), so that shooting never adds light beyond the limit.
#include "solver.h"

#include "radiant/scene.h"

#include <tbb/parallel_for.h>

#include <chrono>

namespace radiant::radiosity {

double emitted_power(const PatchMesh &mesh) {
    double p = 0;
    for (const SourceTriangle &s : mesh.sources())
        p += mesh.elements()[s.root].area * double(mesh.elements()[s.root].emit.mean());
    return p;
}

bool SolveOptions::stopped(SolveStats &st) const {
    st.stopped = st.stopped || (stop && stop(st.iterations));
    return st.stopped;
}

uint64_t pair_seed(uint64_t a, uint64_t b, uint64_t c) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (uint64_t v : {a, b, c}) h = (h ^ v) * 0x100000001b3ULL, h ^= h >> 29;
    return h;
}

SolveStats solve_progressive(const Scene &scene, PatchMesh &mesh, const SolveOptions &o) {
    auto start = std::chrono::steady_clock::now();
    mesh.subdivide_uniformly();
    std::vector<uint32_t> leaf = mesh.leaves();
    std::vector<Element> &el = mesh.elements();
    const size_t n = leaf.size();
    // Generation g holds radiosity after g reflections; unlimited solutions need one.
    const size_t gens = o.limited() ? size_t(o.bounces) + 1 : 1;
    std::vector<Color> unshot(gens * n);
    for (size_t i = 0; i < n; ++i) el[leaf[i]].B = unshot[i] = el[leaf[i]].emit;
    const double power = emitted_power(mesh);
    SolveStats st;
    st.patches = n;
    const size_t max_shots = 50 * n + 1000;
    while (power > 0) {
        // The patch and generation with the most unshot power (the last generation is not
        // shot: its light would exceed the bounce limit).
        double best = 0, total = 0;
        size_t bi = 0, bg = 0;
        for (size_t g = 0; g < (o.limited() ? gens - 1 : 1); ++g)
            for (size_t i = 0; i < n; ++i) {
                double p = el[leaf[i]].area * double(unshot[g * n + i].mean());
                total += p;
                if (p > best) best = p, bi = i, bg = g;
            }
        st.residual = total / power;
        if (st.residual < o.residual || best <= 0 || st.iterations >= max_shots) break;
        Color dB = unshot[bg * n + bi];
        unshot[bg * n + bi] = Color();
        const size_t target = o.limited() ? bg + 1 : 0;
        const Element &s = el[leaf[bi]];
        const uint32_t shot = st.iterations++;
        tbb::parallel_for(size_t(0), n, [&](size_t j) {
            Element &r = el[leaf[j]];
            if (j == bi || r.rho.is_black() || !may_see(r.p, r.n, s.p, s.n)) return;
            Rng rng(pair_seed(leaf[j], leaf[bi], shot), o.seed);
            float F = float(form_factor(&scene, r.p, r.n, s.p, rng, o.ff).value);
            Color d = r.rho * dB * F;
            r.B += d;
            unshot[target * n + j] += d;
        });
        st.form_factors += n - 1;
        if (o.stopped(st)) break;
    }
    if (o.ambient && !o.limited() && power > 0) {
        // Cohen et al.'s ambient term: the unshot radiosity, spread uniformly and reflected
        // with the average reflectance over all remaining bounces.
        Color avg, rho_avg;
        double area = 0;
        for (size_t i = 0; i < n; ++i) {
            avg += unshot[i] * el[leaf[i]].area;
            rho_avg += el[leaf[i]].rho * el[leaf[i]].area;
            area += el[leaf[i]].area;
        }
        avg = avg / float(area), rho_avg = rho_avg / float(area);
        Color ambient = avg / (Color(1.f) - rho_avg);
        for (size_t i = 0; i < n; ++i) el[leaf[i]].B += el[leaf[i]].rho * ambient;
    }
    mesh.pull();
    st.elements = el.size();
    st.bytes = el.size() * sizeof(Element) + unshot.size() * sizeof(Color);
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return st;
}

} // namespace radiant::radiosity
