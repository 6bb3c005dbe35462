#include "radiant/scene.h"
#include "radiant/mesh.h"

#include <embree3/rtcore.h>

#include <atomic>
#include <unordered_map>

namespace radiant {

namespace {

// Embree ray masks: a ray hits a geometry when the two masks share a bit. Emitting shapes lack
// the bit that SkipEmitters rays carry alone.
constexpr unsigned AllRays = ~0u, SkipEmittersRay = 1u, EmitterGeometry = ~SkipEmittersRay;

void user_bounds(const RTCBoundsFunctionArguments *args) {
    auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    BoundingBox b = shape->primitive_bbox(args->primID);
    *args->bounds_o = {b.lo.x, b.lo.y, b.lo.z, 0, b.hi.x, b.hi.y, b.hi.z, 0};
}

/// The ray mask of rays that see what `visibility` admits.
unsigned ray_mask(RayVisibility visibility) {
    return visibility == RayVisibility::All ? AllRays : SkipEmittersRay;
}

/// Lane `i` of a packet of `n` Embree rays.
Ray lane_ray(RTCRayN *r, unsigned n, unsigned i) {
    return Ray({RTCRayN_org_x(r, n, i), RTCRayN_org_y(r, n, i), RTCRayN_org_z(r, n, i)},
               {RTCRayN_dir_x(r, n, i), RTCRayN_dir_y(r, n, i), RTCRayN_dir_z(r, n, i)},
               RTCRayN_tnear(r, n, i), RTCRayN_tfar(r, n, i));
}

static_assert(Scene::PacketSize == 8, "a packet is an RTCRay8");

/// Fills Embree's packet with `n` <= 8 rays of ray mask `mask`, marking the other lanes
/// invalid (they repeat the first ray, so that every lane holds finite numbers).
void fill_packet(RTCRay8 &r, int *valid, const Ray *rays, int n, unsigned mask) {
    for (int k = 0; k < Scene::PacketSize; ++k) {
        const Ray &ray = rays[k < n ? k : 0];
        valid[k] = k < n ? -1 : 0;
        r.org_x[k] = ray.o.x, r.org_y[k] = ray.o.y, r.org_z[k] = ray.o.z;
        r.dir_x[k] = ray.d.x, r.dir_y[k] = ray.d.y, r.dir_z[k] = ray.d.z;
        r.tnear[k] = ray.tmin, r.tfar[k] = ray.tmax, r.time[k] = 0;
        r.mask[k] = mask, r.id[k] = 0, r.flags[k] = 0;
    }
}

// Embree calls these with one ray (rtcIntersect1) or a packet of N (rtcIntersect8), whose
// lanes `valid` marks.
void user_intersect(const RTCIntersectFunctionNArguments *args) {
    auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    const unsigned n = args->N;
    RTCRayN *r = RTCRayHitN_RayN(args->rayhit, n);
    RTCHitN *h = RTCRayHitN_HitN(args->rayhit, n);
    for (unsigned i = 0; i < n; ++i) {
        if (!args->valid[i]) continue;
        float &tfar = RTCRayN_tfar(r, n, i);
        float t = shape->intersect(lane_ray(r, n, i), args->primID);
        if (!(t < tfar)) continue;
        tfar = t;
        RTCHitN_u(h, n, i) = RTCHitN_v(h, n, i) = 0;
        RTCHitN_Ng_x(h, n, i) = RTCHitN_Ng_y(h, n, i) = RTCHitN_Ng_z(h, n, i) = 0;
        RTCHitN_primID(h, n, i) = args->primID;
        RTCHitN_geomID(h, n, i) = args->geomID;
        RTCHitN_instID(h, n, i, 0) = args->context->instID[0];
    }
}

void user_occluded(const RTCOccludedFunctionNArguments *args) {
    auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    const unsigned n = args->N;
    RTCRayN *r = args->ray;
    for (unsigned i = 0; i < n; ++i) {
        if (!args->valid[i]) continue;
        float &tfar = RTCRayN_tfar(r, n, i);
        if (shape->intersect(lane_ray(r, n, i), args->primID) < tfar) tfar = -Inf;
    }
}

} // namespace

/// An Embree BVH of shapes (the scene, or one shapegroup) and, for each Embree geometry id, the
/// shape it came from.
struct GeometrySet {
    RTCScene scene = nullptr;
    std::vector<const Shape *> by_geom_id;
};

struct Scene::Embree {
    /// The surface interaction of Embree's hit (`geom` invalid: a miss), in an instance when
    /// `inst` is valid.
    SurfaceInteraction complete(const Ray &ray, float t, unsigned geom, unsigned prim, Point2f uv,
                                unsigned inst) const;
    /// The geometry set a hit's geometry id refers to: the top level's, or the group of
    /// instance `inst` when it is valid.
    const GeometrySet &set_of(unsigned inst) const {
        return inst == RTC_INVALID_GEOMETRY_ID ? top
                                               : groups.at(top.by_geom_id[inst]->instanced_group());
    }

    RTCDevice device = nullptr;
    GeometrySet top;
    /// One BVH per shapegroup, shared by its instances.
    std::unordered_map<const Shape *, GeometrySet> groups;
    std::unordered_map<const Emitter *, float> emitter_pmf;
    /// Bytes Embree holds now (its memory monitor), for the instancing memory check.
    std::atomic<int64_t> bytes{0};
    ~Embree() {
        if (top.scene) rtcReleaseScene(top.scene);
        for (auto &[shape, g] : groups) rtcReleaseScene(g.scene);
        if (device) rtcReleaseDevice(device);
    }
    void attach(GeometrySet &set, const Shape &shape);
    const GeometrySet &group(const Shape &group);
};

namespace {

bool count_bytes(void *ptr, ssize_t bytes, bool) {
    static_cast<std::atomic<int64_t> *>(ptr)->fetch_add(bytes);
    return true;
}

/// A hit on a shape in a group's space, moved to world space by an instance's transform. The
/// position error follows pbrt-v4's bound for transformed points.
SurfaceInteraction instance_to_world(SurfaceInteraction si, const Transform &to_world,
                                     Vector3f world_dir) {
    const Matrix4 &m = to_world.matrix();
    Vector3f err;
    for (int r = 0; r < 3; ++r) {
        double e = 0, mag = std::abs(m.m[r][3]);
        for (int c = 0; c < 3; ++c) {
            e += std::abs(m.m[r][c]) * si.p_error[c];
            mag += std::abs(m.m[r][c] * si.p[c]);
        }
        err[r] = float((1 + gamma_bound(3)) * e + gamma_bound(3) * mag);
    }
    si.p = to_world.apply_point(si.p);
    si.p_error = err;
    si.n = normalize(to_world.apply_normal(si.n));
    si.dp_du = to_world.apply_vector(si.dp_du);
    si.dp_dv = to_world.apply_vector(si.dp_dv);
    si.sh_frame = Frame::from_tangent(normalize(to_world.apply_normal(si.sh_frame.n)), si.dp_du);
    si.wi = si.to_local(-world_dir);
    return si;
}

RTCScene new_scene(RTCDevice device) {
    RTCScene scene = rtcNewScene(device);
    // Mitsuba 3's default (it has robust intersections only on request): robust traversal cost
    // 8-11% of a render's time on the mesh scenes, and every hard case (grazing, huge and tiny
    // scales, total internal reflection) and reference scene passes without it.
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    return scene;
}

} // namespace

void Scene::Embree::attach(GeometrySet &set, const Shape &shape) {
    RTCGeometry geom;
    if (const Mesh *mesh = shape.as_mesh()) {
        if (mesh->triangle_count() == 0) {
            set.by_geom_id.push_back(&shape);
            return;
        }
        geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Shared, not copied: the mesh keeps its buffers for the scene's life, and its vertex
        // array has capacity for one more vertex, which Embree's 16-byte loads need.
        rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   mesh->positions().data(), 0, sizeof(Point3f),
                                   mesh->positions().size());
        rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   mesh->indices().data(), 0, 3 * sizeof(uint32_t),
                                   mesh->triangle_count());
    } else if (const Shape *g = shape.instanced_group()) {
        geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(geom, group(*g).scene);
        const Matrix4 &m = shape.instance_to_world().matrix();
        float xfm[12];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) xfm[3 * c + r] = float(m.m[r][c]);
        rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    } else {
        geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geom, shape.primitive_count());
        rtcSetGeometryUserData(geom, const_cast<Shape *>(&shape));
        rtcSetGeometryBoundsFunction(geom, user_bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, user_intersect);
        rtcSetGeometryOccludedFunction(geom, user_occluded);
    }
    if (shape.emitter()) rtcSetGeometryMask(geom, EmitterGeometry);
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(set.scene, geom);
    rtcReleaseGeometry(geom);
    if (set.by_geom_id.size() <= id) set.by_geom_id.resize(id + 1);
    set.by_geom_id[id] = &shape;
}

const GeometrySet &Scene::Embree::group(const Shape &group) {
    auto it = groups.find(&group);
    if (it != groups.end()) return it->second;
    GeometrySet set;
    set.scene = new_scene(device);
    for (const auto &shape : *group.group_shapes()) attach(set, *shape);
    rtcCommitScene(set.scene);
    return groups.emplace(&group, std::move(set)).first->second;
}

Scene::Scene(SceneObjects objects) : m_obj(std::move(objects)), m_embree(new Embree) {
    Embree &e = *m_embree;
    e.device = rtcNewDevice(nullptr);
    if (!e.device) throw Error("cannot create the Embree device");
    if (!rtcGetDeviceProperty(e.device, RTC_DEVICE_PROPERTY_RAY_MASK_SUPPORTED))
        throw Error("this Embree was built without ray masks (EMBREE_RAY_MASK), which "
                    "hide_emitters needs");
    rtcSetDeviceMemoryMonitorFunction(e.device, count_bytes, &e.bytes);
    e.top.scene = new_scene(e.device);

    for (const auto &shape : m_obj.shapes) {
        // A group only shows through its instances.
        if (shape->group_shapes()) continue;
        e.attach(e.top, *shape);
        BoundingBox b = shape->bbox();
        if (b.valid()) m_bbox.expand(b.lo), m_bbox.expand(b.hi);
    }
    rtcCommitScene(e.top.scene);
    if (rtcGetDeviceError(e.device) != RTC_ERROR_NONE)
        throw Error("Embree failed to build the scene");

    if (m_bbox.valid())
        m_sphere = {m_bbox.center(), std::max(norm(m_bbox.hi - m_bbox.lo) * 0.5f, 1e-3f)};

    for (const auto &shape : m_obj.shapes)
        if (shape->sensor()) shape->sensor()->set_shape(shape.get());
    m_obj.sensor->set_scene(*this);
    for (const auto &shape : m_obj.shapes)
        if (Emitter *em = shape->emitter()) {
            em->set_shape(shape.get());
            m_obj.emitters.push_back(std::shared_ptr<Emitter>(shape, em));
        }
    // Emitters are picked in proportion to their sampling weights (uniformly by default), as
    // Mitsuba 3 does. Half by power and half uniformly, as radiant did before, gave a higher
    // relMSE at equal samples on the multi-emitter reference scenes (up to 1.7x, never lower
    // beyond noise): an environment's power grows with the scene's size and starved the lights
    // that matter.
    std::vector<float> weights;
    double total = 0;
    for (const auto &em : m_obj.emitters) {
        em->set_scene(*this);
        if ((em->flags() & EmitterInfinite) && !em->is_delta()) m_environment.push_back(em.get());
        m_hittable_emitters = m_hittable_emitters || !em->is_delta();
        weights.push_back(em->sampling_weight());
        total += weights.back();
    }
    if (!weights.empty() && !(total > 0))
        throw Error("every emitter has sampling_weight 0, so none can be sampled");
    m_emitter_distr = DiscreteDistribution(weights);
    for (size_t i = 0; i < m_obj.emitters.size(); ++i)
        e.emitter_pmf[m_obj.emitters[i].get()] = m_emitter_distr.pmf(uint32_t(i));
    for (const Emitter *env : m_environment) m_environment_pmf.push_back(pdf_emitter(env));
}

Scene::~Scene() = default;

int64_t Scene::accel_bytes() const {
    return m_embree->bytes.load();
}

SurfaceInteraction Scene::Embree::complete(const Ray &ray, float t, unsigned geom, unsigned prim,
                                           Point2f uv, unsigned inst) const {
    if (geom == RTC_INVALID_GEOMETRY_ID) return {};
    if (inst == RTC_INVALID_GEOMETRY_ID)
        return top.by_geom_id[geom]->compute_surface_interaction(ray, t, prim, uv);
    // An instance: the group's shape completes the hit in group space (Embree's t is the same
    // along the untransformed, unnormalized local ray), then it moves to world space.
    const GeometrySet &group = set_of(inst);
    const Transform &to_world = top.by_geom_id[inst]->instance_to_world();
    Transform to_local = to_world.inverse();
    Ray local(to_local.apply_point(ray.o), to_local.apply_vector(ray.d), ray.tmin, ray.tmax);
    SurfaceInteraction si = group.by_geom_id[geom]->compute_surface_interaction(local, t, prim, uv);
    return instance_to_world(si, to_world, ray.d);
}

SurfaceInteraction Scene::ray_intersect(const Ray &ray, RayVisibility visibility) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    const unsigned mask = ray_mask(visibility);
    rh.ray = {ray.o.x, ray.o.y, ray.o.z,  ray.tmin, ray.d.x, ray.d.y,
              ray.d.z, 0,       ray.tmax, mask,     0,       0};
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_embree->top.scene, &ctx, &rh);
    return m_embree->complete(ray, rh.ray.tfar, rh.hit.geomID, rh.hit.primID, {rh.hit.u, rh.hit.v},
                              rh.hit.instID[0]);
}

void Scene::ray_intersect_packet(const Ray *rays, int n, SurfaceInteraction *out,
                                 RayVisibility visibility, HitDetail detail, bool coherent) const {
    if (n <= 0) return;
    if (n == 1 && detail == HitDetail::Full) {
        out[0] = ray_intersect(rays[0], visibility);
        return;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(32) RTCRayHit8 rh;
    alignas(32) int valid[PacketSize];
    fill_packet(rh.ray, valid, rays, n, ray_mask(visibility));
    for (int k = 0; k < PacketSize; ++k)
        rh.hit.geomID[k] = rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect8(valid, m_embree->top.scene, &ctx, &rh);
    for (int k = 0; k < n; ++k) {
        const unsigned geom = rh.hit.geomID[k], inst = rh.hit.instID[0][k];
        const Point2f uv(rh.hit.u[k], rh.hit.v[k]);
        if (detail == HitDetail::Full) {
            out[k] = m_embree->complete(rays[k], rh.ray.tfar[k], geom, rh.hit.primID[k], uv, inst);
            continue;
        }
        out[k] = SurfaceInteraction();
        if (geom == RTC_INVALID_GEOMETRY_ID) continue;
        out[k].t = rh.ray.tfar[k], out[k].shape = m_embree->set_of(inst).by_geom_id[geom];
        out[k].prim_index = rh.hit.primID[k];
        // Barycentrics of mesh triangles only, as `Mesh::compute_surface_interaction` keeps them.
        if (out[k].shape->as_mesh()) out[k].prim_uv = uv;
    }
}

bool Scene::ray_test(const Ray &ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r{ray.o.x, ray.o.y, ray.o.z,  ray.tmin, ray.d.x, ray.d.y,
             ray.d.z, 0,       ray.tmax, ~0u,      0,       0};
    rtcOccluded1(m_embree->top.scene, &ctx, &r);
    return r.tfar < 0;
}

void Scene::ray_test_packet(const Ray *rays, int n, bool *blocked) const {
    // One ray as one ray: `Li` of a single sample traces exactly what it did before packets.
    if (n <= 1) {
        if (n == 1) blocked[0] = ray_test(rays[0]);
        return;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(32) RTCRay8 r;
    alignas(32) int valid[PacketSize];
    fill_packet(r, valid, rays, n, AllRays);
    rtcOccluded8(valid, m_embree->top.scene, &ctx, &r);
    for (int k = 0; k < n; ++k) blocked[k] = r.tfar[k] < 0;
}

EmitterChoice Scene::sample_emitter(float u) const {
    if (m_emitter_distr.empty()) return {nullptr, 0.f, u};
    uint32_t i = m_emitter_distr.sample(u);
    return {m_obj.emitters[i].get(), m_emitter_distr.pmf(i), u};
}

float Scene::pdf_emitter(const Emitter *e) const {
    auto it = m_embree->emitter_pmf.find(e);
    return it == m_embree->emitter_pmf.end() ? 0.f : it->second;
}

WeightedDirectionSample Scene::sample_emitter_direction(const SurfaceInteraction &ref, Point2f u,
                                                        bool test_visibility) const {
    EmitterChoice pick = sample_emitter(u.x);
    if (!pick.emitter) return {};
    auto [ds, weight] = pick.emitter->sample_direction(ref, {pick.u, u.y});
    if (ds.pdf == 0 || weight.is_black()) return {ds, {}};
    ds.pdf *= pick.pmf;
    weight = weight / pick.pmf;
    if (test_visibility && !unoccluded(ref, ds)) return {ds, {}};
    return {ds, weight};
}

bool Scene::unoccluded(const SurfaceInteraction &ref, const DirectionSample &ds) const {
    return !ray_test(shadow_ray(ref, ds));
}

Ray Scene::shadow_ray(const SurfaceInteraction &ref, const DirectionSample &ds) {
    return ds.dist < Inf ? ref.spawn_ray_to(ds.p) : ref.spawn_ray(ds.d);
}

float Scene::pdf_emitter_direction(const SurfaceInteraction &ref, const DirectionSample &ds,
                                   const Emitter *e) const {
    return e->pdf_direction(ref, ds) * pdf_emitter(e);
}

Color Scene::eval_environment(const Ray &ray) const {
    Color L;
    for (const Emitter *e : m_environment) L += e->eval_environment(ray);
    return L;
}

float Scene::pdf_environment(const Vector3f &d) const {
    float pdf = 0;
    for (size_t i = 0; i < m_environment.size(); ++i)
        pdf += m_environment[i]->pdf_environment(d) * m_environment_pmf[i];
    return pdf;
}

} // namespace radiant
