// Hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991). Every pair of input triangles
// that can see each other starts with one link; a link is refined (the larger element split
// into its four children) while the power it carries, estimated from the solid angle of the
// source seen from the receiver, exceeds epsilon_bf of the emitted power, or its form factor
// exceeds epsilon_f, down to the patch size. The solution is iterated by gathering over the
// links and a push-pull sweep; links are then refined again with the new radiosities, until
// no link changes. Links grow as O(n + k^2) for n patches and k input triangles.
#include "solver.h"

#include "radiant/logging.h"
#include "radiant/scene.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

namespace radiant::radiosity {

namespace {

struct Link {
    uint32_t recv, src;
    float F = -1;
    bool partial = false;
};

class Hierarchy {
public:
    Hierarchy(const Scene &scene, PatchMesh &mesh, const SolveOptions &o)
        : m_scene(scene), m_mesh(mesh), m_o(o), m_power(emitted_power(mesh)) {}

    /// Whether the link from q to p is to be split; a partially occluded link (some of its
    /// form factor's rays blocked) is refined down to a 64 times lower power: occlusion
    /// boundaries are where coarse elements leak light through walls.
    bool wants_refinement(uint32_t p, uint32_t q, bool partial = false) const {
        const auto &el = m_mesh.elements();
        if (!m_mesh.can_subdivide(p) && !m_mesh.can_subdivide(q)) return false;
        float F = std::min(1.f, solid_angle(el[p].centroid(), el[q].p) * InvPi);
        if (F > m_o.epsilon_f) return true;
        double threshold = m_o.epsilon_bf * m_power * (partial ? 1.0 / 64 : 1);
        return F * el[p].area * (el[p].rho * el[q].B).mean() > threshold;
    }

    /// Links q -> p, split as the refinement criterion asks (at least once when `split`);
    /// appends them to `out`.
    void refine(uint32_t p, uint32_t q, std::vector<Link> &out, bool split = false) {
        {
            const auto &el = m_mesh.elements();
            if (el[p].rho.is_black() || !may_see(el[p].p, el[p].n, el[q].p, el[q].n)) return;
        }
        if (!(split && (m_mesh.can_subdivide(p) || m_mesh.can_subdivide(q))) &&
            !wants_refinement(p, q)) {
            out.push_back({p, q});
            return;
        }
        const auto &el = m_mesh.elements();
        bool split_q =
            m_mesh.can_subdivide(q) && (!m_mesh.can_subdivide(p) || el[q].area > el[p].area);
        uint32_t s = split_q ? q : p;
        m_mesh.subdivide(s);
        uint32_t c = m_mesh.elements()[s].child;
        for (uint32_t k = 0; k < 4; ++k) split_q ? refine(p, c + k, out) : refine(c + k, q, out);
    }

    /// Casts the form factors of the links that have none yet.
    void cast(std::vector<Link> &links, SolveStats &st) {
        const auto &el = m_mesh.elements();
        tbb::parallel_for(size_t(0), links.size(), [&](size_t i) {
            Link &l = links[i];
            if (l.F >= 0) return;
            Rng rng(pair_seed(l.recv, l.src, 0), m_o.seed);
            FormFactorEstimate f =
                form_factor(&m_scene, el[l.recv].p, el[l.recv].n, el[l.src].p, rng, m_o.ff);
            l.F = float(f.value), l.partial = f.partial;
        });
        std::erase_if(links, [](const Link &l) { return l.F <= 0; });
    }

    /// Jacobi iterations of gathering and push-pull, from the emission when the bounces are
    /// limited (exactly that many), otherwise from the current solution until converged.
    void solve(const std::vector<Link> &links, SolveStats &st) {
        auto &el = m_mesh.elements();
        if (m_o.limited()) {
            for (Element &e : el) e.B = e.emit;
            m_mesh.pull();
        }
        uint32_t max_iter = m_o.limited() ? m_o.bounces : 500;
        for (uint32_t it = 0; it < max_iter; ++it) {
            for (Element &e : el) e.gathered = Color();
            for (const Link &l : links) el[l.recv].gathered += el[l.src].B * l.F;
            double change = 0;
            for (const SourceTriangle &s : m_mesh.sources()) change += push_pull(s.root, Color());
            st.residual = m_power > 0 ? change / m_power : 0;
            ++st.iterations;
            if (m_o.stopped(st) || (!m_o.limited() && st.residual < m_o.residual)) break;
        }
    }

private:
    /// Pushes gathered radiosity down to the leaves, which reflect it, and pulls the
    /// area-weighted result back up; returns the power by which the leaves changed.
    double push_pull(uint32_t e, Color down) {
        auto &el = m_mesh.elements();
        Color g = down + el[e].gathered;
        if (el[e].is_leaf()) {
            Color b = el[e].emit + el[e].rho * g;
            double change = el[e].area * double(std::abs((b - el[e].B).mean()));
            el[e].B = b;
            return change;
        }
        double change = 0;
        Color sum;
        uint32_t c = el[e].child;
        for (uint32_t k = 0; k < 4; ++k) {
            change += push_pull(c + k, g);
            sum += el[c + k].B * el[c + k].area;
        }
        el[e].B = sum / el[e].area;
        return change;
    }

    const Scene &m_scene;
    PatchMesh &m_mesh;
    const SolveOptions &m_o;
    double m_power;
};

} // namespace

SolveStats solve_hierarchical(const Scene &scene, PatchMesh &mesh, const SolveOptions &o) {
    auto start = std::chrono::steady_clock::now();
    SolveStats st;
    for (Element &e : mesh.elements()) e.B = e.emit;
    Hierarchy h(scene, mesh, o);
    std::vector<Link> links;
    const auto roots = mesh.sources();
    for (const SourceTriangle &p : roots)
        for (const SourceTriangle &q : roots)
            if (p.root != q.root) h.refine(p.root, q.root, links);
    st.form_factors += links.size();
    h.cast(links, st);
    h.solve(links, st);
    // Refine again with the radiosities now known (BF refinement), until no link splits.
    for (int pass = 0; pass < 8 && !st.stopped; ++pass) {
        std::vector<Link> next;
        size_t split = 0;
        for (const Link &l : links) {
            if (h.wants_refinement(l.recv, l.src, l.partial)) {
                ++split;
                h.refine(l.recv, l.src, next, true);
            } else {
                next.push_back(l);
            }
        }
        // Casting the new links is the slow part: a spent budget stops before it.
        if (split == 0 || o.stopped(st)) break;
        for (const Link &l : next) st.form_factors += l.F < 0;
        h.cast(next, st);
        links = std::move(next);
        h.solve(links, st);
    }
    st.links = links.size();
    st.elements = mesh.elements().size();
    st.patches = 0;
    for (const Element &e : mesh.elements()) st.patches += e.is_leaf();
    st.bytes = st.elements * sizeof(Element) + links.capacity() * sizeof(Link);
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return st;
}

} // namespace radiant::radiosity
