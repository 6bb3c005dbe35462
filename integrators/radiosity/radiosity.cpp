// Radiosity (finite-element diffuse global illumination): the scene is meshed into patches,
// their radiosities are solved once in preprocess (progressive refinement or hierarchical
// radiosity, form factors cast through Embree), and the solution is displayed either directly
// (interpolated over vertices) or by a final gather: next-event estimation and one BSDF sample
// at the first hit, whose hit reads the solution for the second bounce onwards. The solution
// is view independent: save_solution / load_solution keep it for other cameras.
#include "mesher.h"
#include "solution_io.h"
#include "solver.h"

#include "radiant/bsdf.h"
#include "radiant/error.h"
#include "radiant/integrator.h"
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"
#include "radiant/scene.h"

#include <functional>
#include <memory>

namespace radiant {

using namespace radiosity;

class RadiosityIntegrator final : public SamplingIntegrator {
public:
    explicit RadiosityIntegrator(const Properties &props) {
        m_max_depth = read_max_depth(props);
        // As in `path`: camera rays pass through emitting shapes (radiosity refuses the
        // environment emitters it would also hide).
        m_hide_emitters = props.get_bool("hide_emitters", false);
        m_solver = props.get_string("solver", "hierarchical");
        if (m_solver != "hierarchical" && m_solver != "progressive" && m_solver != "stochastic")
            throw props.error("solver",
                              "solver must be 'hierarchical', 'progressive' or 'stochastic'");
        std::string display = props.get_string("display", "gather");
        if (display != "gather" && display != "direct")
            throw props.error("display", "display must be 'gather' or 'direct'");
        m_gather = display == "gather";
        m_max_edge = props.get_float("max_edge", 0.05f);
        if (!(m_max_edge > 0 && m_max_edge <= 10))
            throw props.error("max_edge", "max_edge must be in (0, 10] (relative to the scene)");
        int64_t ff = props.get_int("ff_samples", 16);
        if (ff < 1 || ff > 65536)
            throw props.error("ff_samples", "ff_samples must be in [1, 65536]");
        m_opts.ff.samples = uint32_t(ff);
        m_opts.residual = props.get_float("residual", 1e-3f);
        m_opts.epsilon_bf = props.get_float("epsilon_bf", 1e-4f);
        m_opts.epsilon_f = props.get_float("epsilon_f", 0.5f);
        if (!(m_opts.residual > 0)) throw props.error("residual", "residual must be positive");
        if (!(m_opts.epsilon_bf > 0))
            throw props.error("epsilon_bf", "epsilon_bf must be positive");
        if (!(m_opts.epsilon_f > 0)) throw props.error("epsilon_f", "epsilon_f must be positive");
        m_opts.ambient = props.get_bool("ambient", true);
        int64_t rays = props.get_int("rays_per_patch", 256);
        if (rays < 1) throw props.error("rays_per_patch", "rays_per_patch must be positive");
        m_opts.rays_per_patch = uint32_t(rays);
        m_save = props.get_string("save_solution", "");
        m_load = props.get_string("load_solution", "");
        if (!m_save.empty() && !m_load.empty())
            throw props.error("save_solution", "give either save_solution or load_solution");
        // Depth counts path segments as in `path`: the solution keeps radiosity after at most
        // max_depth - 1 reflections when seen directly, max_depth - 2 behind a gather.
        if (m_max_depth != UnboundedDepth) {
            uint32_t used = m_gather ? 2 : 1;
            m_opts.bounces = m_max_depth > used ? m_max_depth - used : 0;
        }
    }

    Transport transport() const override { return Transport::DiffuseOnly; }
    /// The solver stops by its own clock and interrupt, which would differ between ranks, and
    /// may write its solution to a file: rank 0 solves and renders alone.
    bool distributed() const override { return false; }

    void preprocess(const Scene &scene, const RenderOptions &opts) override {
        for (const auto &em : scene.emitters()) {
            bool on_shape = false;
            for (const auto &s : scene.shapes()) on_shape = on_shape || s->emitter() == em.get();
            if (!on_shape)
                throw Error(fmt::format("radiosity handles only area lights (emitters nested in a "
                                        "shape); emitter '{}' is not one",
                                        em->plugin_name()));
        }
        m_mesh = std::make_unique<PatchMesh>(scene, m_max_edge);
        // The form factors' random numbers follow the sampler's seed, as photon maps do: renders
        // with different seeds are independent, which is how their error can be measured.
        m_opts.seed = scene.sensor().sampler().seed();
        uint64_t hash = solution_hash(*m_mesh, m_opts.bounces);
        if (!m_load.empty()) {
            load_solution(m_load, *m_mesh, hash);
            info("radiosity: loaded the solution from '{}' ({} elements), not solving", m_load,
                 m_mesh->elements().size());
        } else {
            m_opts.stop = stop_rule(opts);
            SolveStats st = m_solver == "progressive"  ? solve_progressive(scene, *m_mesh, m_opts)
                            : m_solver == "stochastic" ? solve_stochastic(scene, *m_mesh, m_opts)
                                                       : solve_hierarchical(scene, *m_mesh, m_opts);
            m_opts.stop = nullptr;
            m_iterations = st.iterations;
            if (st.stopped && !opts.resume)
                warn("radiosity: the {} stopped the solve after {} {}; rendering the solution "
                     "so far",
                     opts.cancel && opts.cancel->load() ? "interrupt" : "time budget",
                     st.iterations, m_solver == "progressive" ? "shots" : "iterations");
            // With a bounce limit the iterative solvers stop at the limit, and their residual
            // is the power of the last bounce kept, not a convergence measure (progressive
            // refinement still shoots until its unshot power within the limit is small).
            info("radiosity ({}): {} patches, {} elements, {} links, {} form factors, {} {}, "
                 "{} {:.2e} of the emitted power, {:.2f} s, {:.3f} MiB",
                 m_solver, st.patches, st.elements, st.links, st.form_factors, st.iterations,
                 m_solver == "progressive" ? "shots" : "iterations",
                 m_opts.limited() && m_solver != "progressive" ? "bounce-limited, last bounce"
                                                               : "residual",
                 st.residual, st.seconds, st.bytes / 1048576.0);
            if (!m_save.empty()) save_solution(m_save, *m_mesh, hash);
        }
        m_mesh->interpolate_vertices();
    }

    /// The solver's iterations: a resumed render solves to the same point.
    std::vector<double> preprocess_state() const override { return {double(m_iterations)}; }

    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        if (m_max_depth == 0 || !m_mesh) return {};
        SurfaceInteraction si = scene.ray_intersect(ray, camera_visibility(m_hide_emitters, true));
        if (!si.is_valid()) return {};
        Color L;
        if (const Emitter *em = si.emitter()) L += em->eval(si);
        if (m_max_depth == 1) return L;
        if (!m_gather) return L + solution(si, ray.d, false);
        const BSDF *bsdf = si.bsdf();
        if (bsdf->flags() & Smooth) {
            auto [ds, em_weight] = scene.sample_emitter_direction(si, sampler.next_2d(), true);
            if (!em_weight.is_black()) L += bsdf->eval({}, si, si.to_local(ds.d)) * em_weight;
        }
        if (m_max_depth == 2) return L;
        float u1 = sampler.next_1d();
        auto [bs, w] = bsdf->sample({}, si, u1, sampler.next_2d());
        if (w.is_black() || bs.pdf <= 0) return L;
        Ray next = si.spawn_ray(si.to_world(bs.wo));
        SurfaceInteraction y = scene.ray_intersect(next);
        // Next-event estimation found the direct light, except behind delta lobes.
        if (y.is_valid()) L += w * solution(y, next.d, bs.sampled_flags & Delta);
        return L;
    }

    /// Radiance of the solution leaving the hit `si` against direction `d`: reflected
    /// radiosity over pi, with the emission when `emitted`.
    Color solution(const SurfaceInteraction &si, Vector3f d, bool emitted) const {
        float b1, b2;
        uint32_t e = m_mesh->locate(si, b1, b2);
        if (e == NoChild) return {};
        const Element &el = m_mesh->elements()[e];
        // The element's normal gives the lit side, the hit's normal whether `d` arrives on it:
        // on an analytic shape the tessellation's facet is tilted against the true surface,
        // and judged by the facet alone grazing rays read zero (-0.005% in a sphere furnace).
        if (dot(si.n, el.n) * dot(si.n, d) >= 0) return {};
        Color B = m_mesh->reflected(e, b1, b2);
        if (emitted) B += el.emit;
        return B * InvPi;
    }

private:
    /// When the solver stops early: at the saved iteration count when resuming, else after
    /// the iteration during which the time budget ran out or an interrupt came.
    std::function<bool(uint32_t)> stop_rule(const RenderOptions &opts) const {
        if (opts.resume) {
            const std::vector<double> &saved = opts.resume->extra;
            if (saved.size() != 1) fail("the saved state is not a radiosity render's");
            const auto cap = uint32_t(saved[0]);
            return [cap](uint32_t it) { return it >= cap; };
        }
        const double budget = time_budget(opts);
        // Used only while `preprocess` runs, so `opts` outlives it.
        return [&opts, budget, start = opts.now()](uint32_t) {
            return (opts.cancel && opts.cancel->load()) ||
                   (budget > 0 && opts.now() - start > budget);
        };
    }

    uint32_t m_max_depth, m_iterations = 0;
    std::string m_solver, m_save, m_load;
    bool m_gather, m_hide_emitters;
    float m_max_edge;
    SolveOptions m_opts;
    std::unique_ptr<PatchMesh> m_mesh;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RadiosityIntegrator,
                      "Radiosity: progressive or hierarchical, with direct or final-gather display")
