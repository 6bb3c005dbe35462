// What both photon integrators share: the 32-byte photon record, a power-proportional
// emitter table, and deterministic, parallel photon tracing from the emitters.
#pragma once

#include "radiant/bsdf.h"
#include "radiant/bssrdf.h"
#include "radiant/cluster.h"
#include "radiant/discrete.h"
#include "radiant/sampler.h"
#include "radiant/scene.h"

#include <cstdint>
#include <vector>

namespace radiant::photon {

/// Unit vector in 2 x 16 bits (octahedral mapping): error below 1e-4 rad.
uint32_t encode_direction(Vector3f d);
Vector3f decode_direction(uint32_t bits);

/// A photon stored at a surface with a smooth (non-delta) BSDF lobe or a BSSRDF, as it arrived.
struct PhotonRecord {
    Point3f p;
    /// Flux carried (for one emitted photon; estimates divide by the photons emitted).
    Color power;
    /// Towards where the photon came from, octahedral.
    uint32_t dir;
    /// Geometric normal turned towards the side the photon arrived on, octahedral 2 x 8 bits:
    /// only compared with a threshold, to keep photons off the other side of thin walls.
    uint16_t normal;
    /// Path segments from the light to here (1: direct light).
    uint8_t depth;
    /// Bit 0: every earlier bounce was on a delta lobe and there was at least one (L S+ D).
    uint8_t flags;

    Vector3f direction() const { return decode_direction(dir); }
    Vector3f surface_normal() const;
    bool caustic() const { return flags & 1; }
};
static_assert(sizeof(PhotonRecord) == 32,
              "a photon is 32 bytes, which bounds the photon maps' memory");

uint16_t encode_normal(Vector3f n);

/// Emitters picked in proportion to power(), as photon emission needs (the scene's own table
/// mixes in a uniform share for next-event estimation).
class EmitterTable {
public:
    explicit EmitterTable(const Scene &scene);
    bool empty() const { return m_distr.empty(); }
    /// Picks an emitter for `u` (rescaled for reuse) with its probability.
    std::pair<const Emitter *, float> sample(float &u) const;

private:
    std::vector<const Emitter *> m_emitters;
    DiscreteDistribution m_distr;
};

struct TraceOptions {
    /// Photons are stored at depth <= max_depth (segments from the light).
    uint32_t max_depth = 0xffffffffu;
    /// Russian roulette on the BSDF's albedo from this many segments on.
    uint32_t rr_depth = 5;
    /// Only paths L S+ D: store at the first smooth surface after delta bounces, then stop.
    bool caustic_only = false;
    /// Which random stream (distinct per map, and from the camera's pixel samples).
    uint32_t stream = 0;
    /// Pass index: photon i of pass p draws its numbers from (seed, stream, p, i) only.
    uint32_t pass = 0;
};

/// Photons [first, first + count) traced in parallel; their records in photon order.
struct PhotonBatch {
    std::vector<PhotonRecord> records;
    /// records of photon first + j start at offsets[j]; offsets.size() == count + 1.
    std::vector<uint64_t> offsets;
};

/// Traces the batch; under MPI the ranks take its chunks, and every rank gets the whole batch.
PhotonBatch trace_photons(const Scene &scene, const EmitterTable &emitters,
                          const TraceOptions &opts, uint64_t first, uint64_t count);

/// A 64-bit FNV-1a hash of the records' bytes (a record has no padding): equal maps, from one
/// process or many ranks, print equal digests.
uint64_t digest(const std::vector<PhotonRecord> &records);

/// Appends the cumulative record counts ends[0, n) (ends[j]: the records of photons 0..j)
/// as (photons that stored nothing, records of the next one) pairs of varints: a caustic map
/// stores a photon in a hundred or more, so these bytes, not 8 per photon, travel between ranks.
void pack_ends(Bytes &out, const uint64_t *ends, size_t n);
/// Reads what pack_ends appended at `at` into ends[0, n), and moves `at` past it.
void unpack_ends(const Bytes &in, size_t &at, uint64_t *ends, size_t n);

/// Traces photon `index` with `sampler` and appends its records to `out`.
void trace_photon(const Scene &scene, const EmitterTable &emitters, const TraceOptions &opts,
                  Sampler &sampler, uint64_t index, std::vector<PhotonRecord> &out);

/// Whether any shape has a BSDF with a delta lobe (otherwise a caustic map stays empty).
bool has_delta_surfaces(const Scene &scene);

/// f at `si` for photon `ph`, in the estimate of reflected radiance from photon flux per
/// area: the BSDF's f*|cos_shading| over the geometric cosine (flux per area is the geometric
/// projection). `n` is si's geometric normal on the side the estimate is for. The photon
/// arrived at a nearby point of a curved surface, relative to that point's normal: its
/// direction is turned by the rotation that takes its normal onto `n` before the BSDF sees
/// it. Taken as it is, a grazing photon that lies above its own tangent plane can lie below
/// si's and would count zero (1.6% of the flux of a convex sphere's furnace at sppm's
/// default radii). Zero at grazing.
Color photon_bsdf(const BSDF &bsdf, const SurfaceInteraction &si, Vector3f n,
                  const PhotonRecord &ph);

/// A camera path of the eye pass, which follows delta lobes until a smooth surface.
struct CameraPath {
    Ray ray;
    Color beta = Color(1.f);
    /// Relative index of refraction crossed so far (Russian roulette compresses by eta^2).
    float eta = 1;
    /// Still the camera ray, through null boundaries only (hide_emitters hides what it sees).
    bool camera_ray = true;
};

/// How `continue_boundary` went on.
enum class Step { End, Delta, Subsurface };

/// Samples the lobes of `bsdf` at `si` and continues `path` along the sampled lobe if it is a
/// delta one (Delta), with Russian roulette on beta * eta^2 from `rr_depth` on. A sampled
/// transmission into a BSSRDF moves `si` to an exit point that the BSSRDF samples (si.wi
/// along its normal), path.beta taking the boundary's weight and Sp / pdf (Subsurface): the
/// caller estimates the light leaving there with the BSSRDF's exit_bsdf(). End: a smooth or
/// failed sample (the smooth lobes are estimated by the caller), or roulette.
Step continue_boundary(const Scene &scene, const BSDF &bsdf, SurfaceInteraction &si,
                       Sampler &sampler, uint32_t depth, uint32_t rr_depth, CameraPath &path);

/// Whether a sample of `bsdf` with `sampled_flags` transmitted into a BSSRDF.
inline bool enters_subsurface(const BSDF &bsdf, uint32_t sampled_flags) {
    return bsdf.bssrdf() &&
           (sampled_flags & (DiffuseTransmission | GlossyTransmission | DeltaTransmission));
}

/// The BSSRDF's exit point for light that `bsdf`'s boundary transmitted at `si` (a sample with
/// `sampled_flags`), or a zero weight when there is no BSSRDF, the sample did not transmit, or
/// the probe found no exit.
BSSRDFSample subsurface_exit(const Scene &scene, const BSDF &bsdf, const SurfaceInteraction &si,
                             uint32_t sampled_flags, Sampler &sampler);

/// The geometric normal at `si` turned towards world direction `w`.
inline Vector3f normal_towards(const SurfaceInteraction &si, Vector3f w) {
    return dot(si.n, w) < 0 ? -si.n : si.n;
}

} // namespace radiant::photon
