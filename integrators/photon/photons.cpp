#include "photons.h"
#include "radiant/cluster.h"

#include "radiant/emitter.h"
#include "radiant/shape.h"

#include <algorithm>
#include <cmath>

namespace radiant::photon {

namespace {

/// Octahedral mapping of a unit vector to [-1, 1]^2 (Meyer et al. 2010).
Point2f octahedral(Vector3f d) {
    float l1 = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    float x = d.x / l1, y = d.y / l1;
    if (d.z < 0) {
        float ox = (1 - std::abs(y)) * std::copysign(1.f, x);
        float oy = (1 - std::abs(x)) * std::copysign(1.f, y);
        x = ox, y = oy;
    }
    return {x, y};
}

Vector3f from_octahedral(float x, float y) {
    Vector3f d(x, y, 1 - std::abs(x) - std::abs(y));
    if (d.z < 0) {
        float ox = (1 - std::abs(y)) * std::copysign(1.f, x);
        float oy = (1 - std::abs(x)) * std::copysign(1.f, y);
        d.x = ox, d.y = oy;
    }
    return normalize(d);
}

uint32_t quantize(float v, uint32_t levels) {
    float q = std::round((v * 0.5f + 0.5f) * float(levels));
    return uint32_t(std::clamp(q, 0.f, float(levels)));
}

float dequantize(uint32_t q, uint32_t levels) {
    return float(q) / float(levels) * 2 - 1;
}

/// Streams of photon random numbers sit at pixel rows no film has.
constexpr uint32_t PhotonRow = 0xffff0000u;

} // namespace

uint32_t encode_direction(Vector3f d) {
    Point2f o = octahedral(d);
    return quantize(o.x, 65535) | quantize(o.y, 65535) << 16;
}

Vector3f decode_direction(uint32_t bits) {
    return from_octahedral(dequantize(bits & 0xffff, 65535), dequantize(bits >> 16, 65535));
}

uint16_t encode_normal(Vector3f n) {
    Point2f o = octahedral(n);
    return uint16_t(quantize(o.x, 255) | quantize(o.y, 255) << 8);
}

Vector3f PhotonRecord::surface_normal() const {
    return from_octahedral(dequantize(normal & 0xff, 255), dequantize(normal >> 8, 255));
}

EmitterTable::EmitterTable(const Scene &scene) {
    std::vector<float> power;
    for (const auto &e : scene.emitters()) {
        m_emitters.push_back(e.get());
        float p = e->power();
        power.push_back(std::isfinite(p) && p > 0 ? p : 0.f);
    }
    m_distr = DiscreteDistribution(power);
}

std::pair<const Emitter *, float> EmitterTable::sample(float &u) const {
    uint32_t i = m_distr.sample(u);
    return {m_emitters[i], m_distr.pmf(i)};
}

bool has_delta_surfaces(const Scene &scene) {
    for (const auto &shape : scene.shapes())
        if (const BSDF *b = shape->bsdf(); b && (b->flags() & Delta)) return true;
    return false;
}

Color photon_bsdf(const BSDF &bsdf, const SurfaceInteraction &si, Vector3f n,
                  const PhotonRecord &ph) {
    // Rodrigues' rotation about k = a x b by the angle between the unit normals a and b
    // (the callers keep a . b >= 0.5): v cos + k x v + k (k . v) / (1 + cos).
    const Vector3f a = ph.surface_normal(), k = cross(a, n), w = ph.direction();
    const float c = dot(a, n);
    const Vector3f wp = normalize(w * c + cross(k, w) + k * (dot(k, w) / (1 + c)));
    float cos_geo = absdot(wp, si.n);
    if (!(cos_geo > 1e-4f)) return {};
    return bsdf.eval({}, si, si.to_local(wp)) / cos_geo;
}

void trace_photon(const Scene &scene, const EmitterTable &emitters, const TraceOptions &opts,
                  Sampler &sampler, uint64_t index, std::vector<PhotonRecord> &out) {
    // Photon indices beyond 2^32 continue in the sample-index dimension.
    sampler.start(uint32_t(index), PhotonRow + opts.stream,
                  opts.pass + uint32_t(index >> 32) * 0x10000u);
    float u = sampler.next_1d();
    auto [emitter, pick] = emitters.sample(u);
    Point2f u1 = sampler.next_2d();
    auto [ray, weight] = emitter->sample_ray(u1, sampler.next_2d());
    if (weight.is_black() || !(pick > 0)) return;
    Color power = weight / pick;
    const BSDFContext ctx{TransportMode::Importance};
    bool specular_chain = true;
    for (uint32_t depth = 1;; ++depth) {
        SurfaceInteraction si = scene.ray_intersect(ray);
        if (!si.is_valid()) return;
        const BSDF *bsdf = si.bsdf();
        Vector3f wi = -ray.d;
        // A photon that reaches a material with a BSSRDF is stored as it arrives, before the
        // boundary decides on it: the camera pass estimates the light leaving an exit point
        // x from the photons incident at x (see photonmapper.cpp), as at a diffuse surface.
        if ((bsdf->flags() & Smooth) || bsdf->bssrdf()) {
            bool caustic = specular_chain && depth > 1;
            if (!opts.caustic_only || caustic) {
                PhotonRecord r;
                r.p = si.p, r.power = power, r.dir = encode_direction(wi);
                r.normal = encode_normal(normal_towards(si, wi));
                r.depth = uint8_t(std::min<uint32_t>(depth, 255));
                r.flags = caustic ? 1 : 0;
                out.push_back(r);
            }
            // A caustic path goes on only through a delta lobe (a plastic's coat).
            if (opts.caustic_only && !(bsdf->flags() & Delta)) return;
        }
        if (depth >= opts.max_depth) return;

        float u1 = sampler.next_1d();
        auto [bs, w] = bsdf->sample(ctx, si, u1, sampler.next_2d());
        if (w.is_black() || !(bs.pdf > 0)) return;
        bool delta = bs.sampled_flags & Delta;
        Vector3f wo = si.to_world(bs.wo);
        if (enters_subsurface(*bsdf, bs.sampled_flags)) {
            // Into the material: it leaves at an exit point (weight Sp / pdf) in a direction
            // the exit term samples; a diffuse event, which ends a caustic path.
            if (opts.caustic_only) return;
            BSSRDFSample exit = subsurface_exit(scene, *bsdf, si, bs.sampled_flags, sampler);
            if (exit.weight.is_black()) return;
            si = exit.si;
            u1 = sampler.next_1d();
            auto [es, ew] = bsdf->bssrdf()->exit_bsdf().sample(ctx, si, u1, sampler.next_2d());
            if (ew.is_black() || !(es.pdf > 0)) return;
            // Flux leaves per geometric projection, the exit term's cosine is the shading one.
            wo = si.to_world(es.wo);
            w *= exit.weight * ew * (absdot(wo, si.n) / std::abs(es.wo.z));
            delta = false;
        } else {
            if (opts.caustic_only && !delta) return;
            // Shading normals make the adjoint BSDF differ from the radiance one by
            // |wi.ng wo.ns| / |wi.ns wo.ng| (Veach 1997, 5.3); the BSDFs leave it to light
            // tracing.
            float num = absdot(wi, si.n) * std::abs(bs.wo.z),
                  den = absdot(wo, si.n) * std::abs(si.wi.z);
            if (!(den > 0)) return;
            w *= num / den;
        }
        specular_chain = specular_chain && delta;
        if (depth >= opts.rr_depth) {
            // Survive with the probability the BSDF keeps: photons keep roughly equal power.
            float q = std::min(w.max_value(), 0.95f);
            if (sampler.next_1d() >= q) return;
            w = w / q;
        }
        power *= w;
        ray = si.spawn_ray(wo);
    }
}

namespace {

void put_varint(Bytes &out, uint64_t v) {
    for (; v >= 0x80; v >>= 7) out.push_back(std::byte(uint8_t(v) | 0x80));
    out.push_back(std::byte(uint8_t(v)));
}
uint64_t get_varint(const Bytes &in, size_t &at) {
    uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
        const auto b = uint8_t(in.at(at++));
        v |= uint64_t(b & 0x7f) << shift;
        if (!(b & 0x80)) return v;
    }
}

} // namespace

uint64_t digest(const std::vector<PhotonRecord> &records) {
    uint64_t h = 14695981039346656037ull;
    const auto *bytes = reinterpret_cast<const unsigned char *>(records.data());
    for (size_t i = 0; i < records.size() * sizeof(PhotonRecord); ++i)
        h = (h ^ bytes[i]) * 1099511628211ull;
    return h;
}

void pack_ends(Bytes &out, const uint64_t *ends, size_t n) {
    Bytes code;
    uint64_t before = 0, gap = 0;
    for (size_t j = 0; j < n; before = ends[j], ++j) {
        if (ends[j] == before) {
            ++gap;
            continue;
        }
        put_varint(code, gap), put_varint(code, ends[j] - before);
        gap = 0;
    }
    pack(out, code);
}
void unpack_ends(const Bytes &in, size_t &at, uint64_t *ends, size_t n) {
    const Bytes code = unpack<std::byte>(in, at);
    size_t j = 0, k = 0;
    uint64_t total = 0;
    while (k < code.size()) {
        const uint64_t gap = get_varint(code, k), stored = get_varint(code, k);
        for (uint64_t g = 0; g < gap && j < n; ++g) ends[j++] = total;
        if (j < n) ends[j++] = total += stored;
    }
    while (j < n) ends[j++] = total;
}

PhotonBatch trace_photons(const Scene &scene, const EmitterTable &emitters,
                          const TraceOptions &opts, uint64_t first, uint64_t count) {
    PhotonBatch batch;
    batch.offsets.assign(count + 1, 0);
    if (emitters.empty() || count == 0) return batch;
    // Fixed chunks, concatenated in order: the result depends on neither the threads nor the
    // ranks, which take the chunks as work items; every rank gets rank 0's concatenation.
    constexpr uint64_t Chunk = 4096;
    const uint64_t chunks = (count + Chunk - 1) / Chunk;
    std::vector<std::vector<PhotonRecord>> parts(chunks);
    const Sampler &proto = scene.sensor().sampler();
    auto trace_chunk = [&](uint64_t c, std::vector<PhotonRecord> &part, uint64_t *counts) {
        auto sampler = proto.clone();
        uint64_t lo = c * Chunk, hi = std::min(count, lo + Chunk);
        for (uint64_t j = lo; j < hi; ++j) {
            trace_photon(scene, emitters, opts, *sampler, first + j, part);
            counts[j - lo] = part.size();
        }
    };
    WorkItems items;
    items.count = chunks;
    items.run = [&](size_t c, const Bytes *, Bytes *out) {
        if (!out) return trace_chunk(c, parts[c], &batch.offsets[c * Chunk + 1]);
        std::vector<PhotonRecord> part;
        std::vector<uint64_t> counts(std::min(count, (c + 1) * Chunk) - c * Chunk);
        trace_chunk(c, part, counts.data());
        pack(*out, part);
        pack_ends(*out, counts.data(), counts.size());
    };
    items.result = [&](size_t c, int, const Bytes &out) {
        size_t at = 0;
        parts[c] = unpack<PhotonRecord>(out, at);
        unpack_ends(out, at, &batch.offsets[c * Chunk + 1],
                    std::min(count, (c + 1) * Chunk) - c * Chunk);
    };
    Cluster &ranks = cluster();
    ranks.run(items);
    if (ranks.is_root()) {
        // offsets hold each chunk's local counts so far; make them global.
        uint64_t base = 0;
        for (uint64_t c = 0; c < chunks; ++c) {
            uint64_t lo = c * Chunk, hi = std::min(count, lo + Chunk);
            for (uint64_t j = lo; j < hi; ++j) batch.offsets[j + 1] += base;
            base += parts[c].size();
        }
        batch.records.reserve(base);
        for (auto &part : parts)
            batch.records.insert(batch.records.end(), part.begin(), part.end());
    }
    if (ranks.size() > 1) {
        Bytes all;
        if (ranks.is_root()) pack(all, batch.records), pack_ends(all, &batch.offsets[1], count);
        ranks.broadcast(all);
        if (!ranks.is_root()) {
            size_t at = 0;
            batch.records = unpack<PhotonRecord>(all, at);
            unpack_ends(all, at, &batch.offsets[1], count);
        }
    }
    return batch;
}

BSSRDFSample subsurface_exit(const Scene &scene, const BSDF &bsdf, const SurfaceInteraction &si,
                             uint32_t sampled_flags, Sampler &sampler) {
    if (!enters_subsurface(bsdf, sampled_flags)) return {};
    float u1 = sampler.next_1d();
    BSSRDFSample exit = bsdf.bssrdf()->sample(scene, si, u1, sampler.next_2d());
    exit.si.wi = Vector3f(0, 0, 1);
#ifdef RADIANT_TEST_SP_SCALE
    // Built only into the `_lowsp` test variants: a deliberate error for
    // tests/test_subsurface_photon.cpp.
    exit.weight = exit.weight * RADIANT_TEST_SP_SCALE;
#endif
    return exit;
}

Step continue_boundary(const Scene &scene, const BSDF &bsdf, SurfaceInteraction &si,
                       Sampler &sampler, uint32_t depth, uint32_t rr_depth, CameraPath &path) {
    float u1 = sampler.next_1d();
    auto [bs, w] = bsdf.sample({}, si, u1, sampler.next_2d());
    if (w.is_black()) return Step::End;
    if (enters_subsurface(bsdf, bs.sampled_flags)) {
        BSSRDFSample exit = subsurface_exit(scene, bsdf, si, bs.sampled_flags, sampler);
        if (exit.weight.is_black()) return Step::End;
        path.beta *= w * exit.weight;
        si = exit.si;
        return Step::Subsurface;
    }
    if (!(bs.sampled_flags & Delta)) return Step::End;
    path.beta *= w;
    path.eta *= bs.eta;
    path.camera_ray = path.camera_ray && (bs.sampled_flags & Null);
    path.ray = si.spawn_ray(si.to_world(bs.wo));
    if (depth >= rr_depth) {
        float q = std::min(path.beta.max_value() * path.eta * path.eta, 0.95f);
        if (sampler.next_1d() >= q) return Step::End;
        path.beta = path.beta / q;
    }
    return Step::Delta;
}

} // namespace radiant::photon
