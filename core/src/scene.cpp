#include "radiant/scene.h"
#include "radiant/mesh.h"

#include <embree3/rtcore.h>

#include <cstring>
#include <unordered_map>

namespace radiant {

struct Scene::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<const Shape *> by_geom_id;
    std::unordered_map<const Emitter *, float> emitter_pmf;
    ~Embree() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

void user_bounds(const RTCBoundsFunctionArguments *args) {
    auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    BoundingBox b = shape->bbox();
    *args->bounds_o = {b.lo.x, b.lo.y, b.lo.z, 0, b.hi.x, b.hi.y, b.hi.z, 0};
}

void user_intersect(const RTCIntersectFunctionNArguments *args) {
    if (!args->valid[0]) return;
    auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    RTCRayHit *rh = reinterpret_cast<RTCRayHit *>(args->rayhit);
    Ray ray({rh->ray.org_x, rh->ray.org_y, rh->ray.org_z},
            {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z}, rh->ray.tnear, rh->ray.tfar);
    float t = shape->intersect(ray, args->primID);
    if (!(t < rh->ray.tfar)) return;
    rh->ray.tfar = t;
    rh->hit.u = rh->hit.v = 0;
    rh->hit.Ng_x = rh->hit.Ng_y = rh->hit.Ng_z = 0;
    rh->hit.primID = args->primID;
    rh->hit.geomID = args->geomID;
    rh->hit.instID[0] = args->context->instID[0];
}

void user_occluded(const RTCOccludedFunctionNArguments *args) {
    if (!args->valid[0]) return;
    auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    RTCRay *r = reinterpret_cast<RTCRay *>(args->ray);
    Ray ray({r->org_x, r->org_y, r->org_z}, {r->dir_x, r->dir_y, r->dir_z}, r->tnear, r->tfar);
    if (shape->intersect(ray, args->primID) < r->tfar) r->tfar = -Inf;
}

} // namespace

Scene::Scene(SceneObjects objects) : m_obj(std::move(objects)), m_embree(new Embree) {
    Embree &e = *m_embree;
    e.device = rtcNewDevice(nullptr);
    if (!e.device) throw Error("cannot create the Embree device");
    e.scene = rtcNewScene(e.device);
    rtcSetSceneFlags(e.scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(e.scene, RTC_BUILD_QUALITY_HIGH);

    for (const auto &shape : m_obj.shapes) {
        RTCGeometry geom;
        if (const Mesh *mesh = shape->as_mesh()) {
            if (mesh->triangle_count() == 0) {
                e.by_geom_id.push_back(shape.get());
                continue;
            }
            geom = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
            // Copies: Embree reads vertices with 16-byte loads past the last element.
            auto *v = static_cast<float *>(
                rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        sizeof(Point3f), mesh->positions().size()));
            std::memcpy(v, mesh->positions().data(), mesh->positions().size() * sizeof(Point3f));
            auto *i = static_cast<uint32_t *>(
                rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        3 * sizeof(uint32_t), mesh->triangle_count()));
            std::memcpy(i, mesh->indices().data(), mesh->indices().size() * sizeof(uint32_t));
        } else {
            geom = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_USER);
            rtcSetGeometryUserPrimitiveCount(geom, shape->primitive_count());
            rtcSetGeometryUserData(geom, const_cast<Shape *>(shape.get()));
            rtcSetGeometryBoundsFunction(geom, user_bounds, nullptr);
            rtcSetGeometryIntersectFunction(geom, user_intersect);
            rtcSetGeometryOccludedFunction(geom, user_occluded);
        }
        rtcCommitGeometry(geom);
        unsigned id = rtcAttachGeometry(e.scene, geom);
        rtcReleaseGeometry(geom);
        if (e.by_geom_id.size() <= id) e.by_geom_id.resize(id + 1);
        e.by_geom_id[id] = shape.get();
        BoundingBox b = shape->bbox();
        if (b.valid()) m_bbox.expand(b.lo), m_bbox.expand(b.hi);
    }
    rtcCommitScene(e.scene);
    if (rtcGetDeviceError(e.device) != RTC_ERROR_NONE)
        throw Error("Embree failed to build the scene");

    if (m_bbox.valid())
        m_sphere = {m_bbox.center(), std::max(norm(m_bbox.hi - m_bbox.lo) * 0.5f, 1e-3f)};

    for (const auto &shape : m_obj.shapes)
        if (Emitter *em = shape->emitter()) {
            em->set_shape(shape.get());
            m_obj.emitters.push_back(std::shared_ptr<Emitter>(shape, em));
        }
    // Emitters are picked half by power and half uniformly (defensive sampling): power alone
    // starves lights that are weak overall but dominate somewhere (a spot light, or anything
    // next to an environment whose power grows with the scene's size), which shows as fireflies.
    std::vector<float> power;
    double total = 0;
    for (const auto &em : m_obj.emitters) {
        em->set_scene(*this);
        if (em->flags() & EmitterInfinite) m_environment.push_back(em.get());
        float p = em->power();
        power.push_back(std::isfinite(p) && p > 0 ? p : 0.f);
        total += power.back();
    }
    for (float &p : power)
        p = float(0.5 / double(power.size()) +
                  (total > 0 ? 0.5 * p / total : 0.5 / double(power.size())));
    m_emitter_distr = DiscreteDistribution(power);
    for (size_t i = 0; i < m_obj.emitters.size(); ++i)
        e.emitter_pmf[m_obj.emitters[i].get()] = m_emitter_distr.pmf(uint32_t(i));
}

Scene::~Scene() = default;

SurfaceInteraction Scene::ray_intersect(const Ray &ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray = {ray.o.x, ray.o.y, ray.o.z,  ray.tmin, ray.d.x, ray.d.y,
              ray.d.z, 0,       ray.tmax, ~0u,      0,       0};
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_embree->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
    const Shape *shape = m_embree->by_geom_id[rh.hit.geomID];
    return shape->compute_surface_interaction(ray, rh.ray.tfar, rh.hit.primID,
                                              {rh.hit.u, rh.hit.v});
}

bool Scene::ray_test(const Ray &ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r{ray.o.x, ray.o.y, ray.o.z,  ray.tmin, ray.d.x, ray.d.y,
             ray.d.z, 0,       ray.tmax, ~0u,      0,       0};
    rtcOccluded1(m_embree->scene, &ctx, &r);
    return r.tfar < 0;
}

std::pair<const Emitter *, float> Scene::sample_emitter(float &u) const {
    if (m_emitter_distr.empty()) return {nullptr, 0.f};
    uint32_t i = m_emitter_distr.sample(u);
    return {m_obj.emitters[i].get(), m_emitter_distr.pmf(i)};
}

float Scene::pdf_emitter(const Emitter *e) const {
    auto it = m_embree->emitter_pmf.find(e);
    return it == m_embree->emitter_pmf.end() ? 0.f : it->second;
}

std::pair<DirectionSample, Color> Scene::sample_emitter_direction(const SurfaceInteraction &ref,
                                                                  Point2f u,
                                                                  bool test_visibility) const {
    auto [em, pmf] = sample_emitter(u.x);
    if (!em) return {{}, {}};
    auto [ds, weight] = em->sample_direction(ref, u);
    if (ds.pdf == 0 || weight.is_black()) return {ds, {}};
    ds.pdf *= pmf;
    weight = weight / pmf;
    if (test_visibility) {
        Ray shadow = ds.dist < Inf ? ref.spawn_ray_to(ds.p) : ref.spawn_ray(ds.d);
        if (ray_test(shadow)) return {ds, {}};
    }
    return {ds, weight};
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

float Scene::pdf_environment(Vector3f d) const {
    float pdf = 0;
    for (const Emitter *e : m_environment) pdf += e->pdf_environment(d) * pdf_emitter(e);
    return pdf;
}

} // namespace radiant
