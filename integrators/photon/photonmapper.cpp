// Photon mapping (Jensen 1996, "Realistic Image Synthesis Using Photon Mapping" 2001;
// parameters after Mitsuba 0.6's `photonmapper`). A preprocess stores photons in a global map
// (every smooth hit) and a caustic map (paths L S+ D only). Rendering follows delta lobes
// from the camera; at the first smooth surface x it adds direct light by emitter sampling,
// caustics from the caustic map, and the rest by final gathering: BSDF-sampled rays from x
// whose first smooth hit y looks the global map up. The three parts split the paths arriving
// at x by their last smooth vertex before x (none and no bounce / none after delta bounces /
// y), so nothing is counted twice. Radiance estimates use the lookup_size nearest photons
// within a maximum radius and an Epanechnikov kernel.
//
// Materials with a BSSRDF (radiant/bssrdf.h): photons are stored where they arrive at the
// boundary from outside, and those it transmits go on from an exit point that the BSSRDF
// samples (photons.cpp). A camera path (or final-gather ray) that samples the boundary's
// transmission at x_o moves to a point x_i sampled the same way, its weight taking the
// boundary's transmission (1 - F at x_o, in expectation) and Sp(x_o, x_i) / pdf. What it
// still needs is the integral over wi of Sw(wi) L_in(x_i, wi) cos: reflected radiance at x_i
// with exit_bsdf() as the BSDF, estimated from the photons incident at x_i (and direct light
// by emitter sampling, caustics and final gathering, as at any smooth surface). So the stored
// photons count the light arriving at the surface, never what the BSSRDF did with it, and
// S = (1 - F) Sp Sw is applied once, split between the camera weight and the estimate.
#include "kernels.h"
#include "photon_map.h"
#include "photons.h"

#include "radiant/integrator.h"
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"

#include <chrono>

namespace radiant {

using namespace photon;

class PhotonMapper final : public SamplingIntegrator {
public:
    explicit PhotonMapper(const Properties &props) {
        int64_t global = props.get_int("global_photons", 250000);
        int64_t caustic = props.get_int("caustic_photons", 250000);
        m_global_radius = props.get_float("global_lookup_radius", 0.05f);
        m_caustic_radius = props.get_float("caustic_lookup_radius", 0.0125f);
        int64_t lookup = props.get_int("lookup_size", 120);
        int64_t direct = props.get_int("direct_samples", 16);
        int64_t glossy = props.get_int("glossy_samples", 32);
        int64_t gather = props.get_int("gather_samples", 32);
        m_hide_emitters = props.get_bool("hide_emitters", false);
        if (global < 0) throw props.error("global_photons", "global_photons must be >= 0");
        if (caustic < 0) throw props.error("caustic_photons", "caustic_photons must be >= 0");
        for (auto [name, r] : {std::pair{"global_lookup_radius", m_global_radius},
                               std::pair{"caustic_lookup_radius", m_caustic_radius}})
            if (!(r > 0) || !std::isfinite(r)) throw props.error(name, "the radius must be > 0");
        if (lookup < 1) throw props.error("lookup_size", "lookup_size must be at least 1");
        if (direct < 0) throw props.error("direct_samples", "direct_samples must be >= 0");
        if (glossy < 0) throw props.error("glossy_samples", "glossy_samples must be >= 0");
        if (gather < 0) throw props.error("gather_samples", "gather_samples must be >= 0");
        m_global_photons = uint64_t(global), m_caustic_photons = uint64_t(caustic);
        m_lookup_size = uint32_t(lookup), m_direct_samples = uint32_t(direct);
        m_glossy_samples = uint32_t(glossy), m_gather_samples = uint32_t(gather);
        m_max_depth = read_max_depth(props);
        m_rr_depth = read_rr_depth(props);
    }

    bool supports_subsurface() const override { return true; }

    void preprocess(const Scene &scene, const RenderOptions &) override {
        EmitterTable emitters(scene);
        // Lookup radii are relative to the scene's size, as in Mitsuba 0.6.
        float size = scene.bounding_sphere().radius;
        m_global_r2 = sqr(m_global_radius * size), m_caustic_r2 = sqr(m_caustic_radius * size);
        TraceOptions opts;
        opts.max_depth = m_max_depth == UnboundedDepth ? UnboundedDepth : m_max_depth - 1;
        opts.rr_depth = m_rr_depth;
        opts.stream = 0;
        m_global =
            m_max_depth >= 2 ? fill(scene, emitters, opts, m_global_photons, "global") : nullptr;
        opts.caustic_only = true, opts.stream = 1;
        // Without delta surfaces no photon can be stored in it: do not shoot for it.
        m_caustic = m_max_depth >= 3 && has_delta_surfaces(scene)
                        ? fill(scene, emitters, opts, m_caustic_photons, "caustic")
                        : nullptr;
    }

    Color Li(const Scene &scene, Sampler &sampler, const Ray &primary) const override {
        CameraPath path;
        path.ray = primary;
        Color L;
        for (uint32_t depth = 1; depth <= m_max_depth; ++depth) {
            SurfaceInteraction si =
                scene.ray_intersect(path.ray, camera_visibility(m_hide_emitters, depth == 1));
            if (!si.is_valid()) {
                if (!(m_hide_emitters && path.camera_ray))
                    L += path.beta * scene.eval_environment(path.ray);
                break;
            }
            if (const Emitter *em = si.emitter()) L += path.beta * em->eval(si);
            if (depth + 1 > m_max_depth) break;
            const BSDF *bsdf = si.bsdf();
            if (bsdf->flags() & Smooth)
                L += path.beta * smooth_radiance(scene, sampler, si, *bsdf, depth);
            if (!(bsdf->flags() & Delta)) break;
            // Delta lobes by recursion: one sampled lobe (its Fresnel share picks it); a
            // smooth sample ends the path, its lobes being estimated above. Through a BSSRDF's
            // boundary, the light leaving the exit point.
            Step step = continue_boundary(scene, *bsdf, si, sampler, depth, m_rr_depth, path);
            if (step == Step::Subsurface)
                L += path.beta *
                     smooth_radiance(scene, sampler, si, bsdf->bssrdf()->exit_bsdf(), depth);
            if (step != Step::Delta) break;
        }
        return L;
    }

private:
    static float sqr(float v) { return v * v; }

    /// Shoots photons until `target` are stored (all of the last photon's records kept, so
    /// the emitted count is exact). Gives up, keeping what it has, once a million photons
    /// have been shot and fewer than one in 256 was stored (pbrt: 1024): a scene whose
    /// light mostly escapes, or whose delta surfaces photons rarely reach, must not stall.
    std::unique_ptr<PhotonMap> fill(const Scene &scene, const EmitterTable &emitters,
                                    const TraceOptions &opts, uint64_t target,
                                    const char *name) const {
        auto start = std::chrono::steady_clock::now();
        std::vector<PhotonRecord> records;
        uint64_t emitted = 0, batch = std::clamp<uint64_t>(target, 4096, 1 << 20);
        auto hopeless = [&] { return emitted >= (1u << 20) && records.size() * 256 < emitted; };
        while (target > 0 && records.size() < target && !hopeless() && !emitters.empty()) {
            PhotonBatch b = trace_photons(scene, emitters, opts, emitted, batch);
            uint64_t need = target - records.size(), j = 0;
            while (j < batch && b.offsets[j + 1] < need) ++j;
            uint64_t used = j < batch ? j + 1 : batch;
            records.insert(records.end(), b.records.begin(),
                           b.records.begin() + int64_t(b.offsets[used]));
            emitted += used;
            // The next batch sized from the storage rate so far, growing at most 4x a step so
            // that a hopeless map is noticed early.
            double rate = double(records.size()) / double(emitted);
            double want =
                rate > 0 ? double(target - std::min<uint64_t>(target, records.size())) / rate * 1.1
                         : double(batch) * 4;
            batch = uint64_t(std::clamp(want, 4096.0, 4.0 * double(emitted)));
        }
        if (target > 0 && records.size() < target)
            warn("photonmapper: the {} map got only {} of {} photons from {} emitted", name,
                 records.size(), target, emitted);
        const uint64_t hash = digest(records);
        auto map = std::make_unique<PhotonMap>(std::move(records), emitted);
        double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        info("photonmapper: {} map: {} photons stored from {} emitted in {:.2f} s; {} bytes "
             "per photon ({:.1f} MB), index {:.1f} MB; digest {:016x}",
             name, map->size(), map->emitted(), secs, sizeof(PhotonRecord),
             map->record_bytes() / 1e6, map->index_bytes() / 1e6, hash);
        return map;
    }

    /// Light that the smooth lobes of `bsdf` send from `si`, reached after `depth` segments
    /// from the camera.
    Color smooth_radiance(const Scene &scene, Sampler &sampler, const SurfaceInteraction &si,
                          const BSDF &bsdf, uint32_t depth) const {
        const BSDFContext ctx;
        Color L;
        // Direct light (paths of depth + 1 segments, within max_depth by the caller).
        uint32_t nd = depth == 1 ? m_direct_samples : 1;
        Color direct;
        for (uint32_t s = 0; s < nd; ++s) {
            auto [ds, w] = scene.sample_emitter_direction(si, sampler.next_2d(), true);
            if (!w.is_black()) direct += w * bsdf.eval(ctx, si, si.to_local(ds.d));
        }
        if (nd > 0) L += direct / float(nd);
        if (m_caustic)
            L += estimate(*m_caustic, si, bsdf, m_caustic_r2, m_max_depth - depth, false);
        if (!m_global) return L;

        uint32_t gathers = depth > 1                ? 0
                           : bsdf.flags() & Diffuse ? m_gather_samples
                                                    : m_glossy_samples;
        if (gathers == 0)
            return L + estimate(*m_global, si, bsdf, m_global_r2, m_max_depth - depth, true);
        Color indirect;
        for (uint32_t g = 0; g < gathers; ++g) {
            float u1 = sampler.next_1d();
            auto [bs, w] = bsdf.sample(ctx, si, u1, sampler.next_2d());
            if (w.is_black() || (bs.sampled_flags & Delta)) continue;
            indirect += w * gather(scene, sampler, si.spawn_ray(si.to_world(bs.wo)), depth + 1);
        }
        return L + indirect / float(gathers);
    }

    /// Radiance towards a final-gather ray from the global map at its first smooth hit
    /// (through delta lobes); `depth` counts the segments up to that hit.
    Color gather(const Scene &scene, Sampler &sampler, Ray ray, uint32_t depth) const {
        Color L, beta(1.f);
        for (; depth < m_max_depth; ++depth) {
            SurfaceInteraction si = scene.ray_intersect(ray);
            if (!si.is_valid()) break;
            const BSDF *bsdf = si.bsdf();
            if (bsdf->flags() & Smooth)
                L += beta * estimate(*m_global, si, *bsdf, m_global_r2, m_max_depth - depth, false);
            if (!(bsdf->flags() & Delta)) break;
            float u1 = sampler.next_1d();
            auto [bs, w] = bsdf->sample({}, si, u1, sampler.next_2d());
            if (w.is_black() || !(bs.sampled_flags & Delta)) break;
            beta *= w;
            if (enters_subsurface(*bsdf, bs.sampled_flags)) {
                BSSRDFSample exit = subsurface_exit(scene, *bsdf, si, bs.sampled_flags, sampler);
                if (!exit.weight.is_black())
                    L += beta * exit.weight *
                         estimate(*m_global, exit.si, bsdf->bssrdf()->exit_bsdf(), m_global_r2,
                                  m_max_depth - depth, false);
                break;
            }
            ray = si.spawn_ray(si.to_world(bs.wo));
            if (depth >= m_rr_depth) {
                float q = std::min(beta.max_value(), 0.95f);
                if (sampler.next_1d() >= q) break;
                beta = beta / q;
            }
        }
        return L;
    }

    /// Radiance that `bsdf` reflects at `si` from the photons of `map` with at most
    /// `max_photon_depth` segments (only those that bounced off a smooth surface before when
    /// `indirect_only`).
    Color estimate(const PhotonMap &map, const SurfaceInteraction &si, const BSDF &bsdf,
                   float r2_max, uint32_t max_photon_depth, bool indirect_only) const {
        thread_local std::vector<PhotonMap::Neighbour> found;
        found.resize(m_lookup_size);
        size_t k = map.nearest(si.p, m_lookup_size, r2_max, found.data());
        if (k == 0) return {};
        // Jensen's radius: the k-th nearest photon's distance when the lookup filled up.
        float r2 = k == m_lookup_size ? found[k - 1].d2 : r2_max;
        if (!std::isnormal(r2) || !std::isnormal(Pi * r2)) return {};
        Vector3f n = normal_towards(si, si.to_world(si.wi));
        Color sum;
        for (size_t j = 0; j < k; ++j) {
            const PhotonRecord &ph = map[found[j].index];
            if (ph.depth > max_photon_depth || dot(ph.surface_normal(), n) < 0.5f) continue;
            if (indirect_only && (ph.depth < 2 || ph.caustic())) continue;
            float kw = epanechnikov_kernel(found[j].d2, r2);
            if (kw > 0) sum += photon_bsdf(bsdf, si, n, ph) * ph.power * kw;
        }
        return sum / float(map.emitted());
    }

    uint64_t m_global_photons, m_caustic_photons;
    float m_global_radius, m_caustic_radius, m_global_r2 = 0, m_caustic_r2 = 0;
    uint32_t m_lookup_size, m_direct_samples, m_glossy_samples, m_gather_samples;
    uint32_t m_max_depth, m_rr_depth;
    bool m_hide_emitters;
    std::unique_ptr<PhotonMap> m_global, m_caustic;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PhotonMapper, "Photon mapping with final gathering (Jensen)")
