// Arbitrary output values (Mitsuba 3 `aov`): per-pixel geometry of the first hit written as
// extra film channels, named as Mitsuba names them: `name.T` for depth, `name.X/Y/Z` for
// positions, normals and tangents, `name.U/V` for uv, `name.R/G/B` for albedo. With a nested
// integrator its radiance is R,G,B and also `id.R/G/B/A` (A: the fraction of samples that hit
// something); without one R,G,B are 0.
#include "radiant/bsdf.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"

#include <sstream>

namespace radiant {

class AOVIntegrator final : public SamplingIntegrator {
public:
    enum class AovType { Depth, Position, GeoNormal, ShNormal, UV, DpDu, DpDv, Albedo };

    explicit AOVIntegrator(const Properties &props) {
        std::string list = props.get_string("aovs");
        std::stringstream ss(list);
        for (std::string item; std::getline(ss, item, ',');) {
            item.erase(0, item.find_first_not_of(" \t"));
            item.erase(item.find_last_not_of(" \t") + 1);
            size_t colon = item.find(':');
            if (colon == std::string::npos || colon == 0)
                throw props.error("aovs", fmt::format("'{}' is not name:type", item));
            std::string name = item.substr(0, colon), type = item.substr(colon + 1);
            static const std::map<std::string, std::pair<AovType, const char *>> types = {
                {"depth", {AovType::Depth, "T"}},
                {"position", {AovType::Position, "XYZ"}},
                {"geo_normal", {AovType::GeoNormal, "XYZ"}},
                {"sh_normal", {AovType::ShNormal, "XYZ"}},
                {"uv", {AovType::UV, "UV"}},
                {"dp_du", {AovType::DpDu, "XYZ"}},
                {"dp_dv", {AovType::DpDv, "XYZ"}},
                {"albedo", {AovType::Albedo, "RGB"}}};
            auto it = types.find(type);
            if (it == types.end())
                throw props.error("aovs",
                                  fmt::format("AOV type '{}' is not one of depth, position, "
                                              "geo_normal, sh_normal, uv, dp_du, dp_dv, "
                                              "albedo (radiant lacks Mitsuba's duv_dx, "
                                              "duv_dy, prim_index, shape_index)",
                                              type));
            m_kinds.push_back(it->second.first);
            for (const char *c = it->second.second; *c; ++c)
                m_names.push_back(name + "." + std::string(1, *c));
        }
        if (m_kinds.empty()) throw props.error("aovs", "no AOVs given");
        for (auto &obj : props.take_objects(PluginKind::Integrator)) {
            if (m_nested) throw props.error("", "aov takes at most one nested <integrator>");
            m_nested = std::dynamic_pointer_cast<SamplingIntegrator>(obj);
            if (!m_nested)
                throw props.error("", fmt::format("integrator '{}' does not render per sample",
                                                  obj->plugin_name()));
            // Mitsuba names an unnamed nested object _arg_0.
            std::string id = obj->id().empty() ? "_arg_0" : obj->id();
            m_names.insert(m_names.begin(), {id + ".R", id + ".G", id + ".B", id + ".A"});
        }
    }

    Transport transport() const override {
        return m_nested ? m_nested->transport() : Transport::Full;
    }
    /// Without a nested integrator no light is transported, so a BSSRDF changes nothing.
    bool supports_subsurface() const override {
        return !m_nested || m_nested->supports_subsurface();
    }
    void preprocess(const Scene &scene, const RenderOptions &opts) override {
        if (m_nested) m_nested->preprocess(scene, opts);
    }
    std::vector<double> preprocess_state() const override {
        return m_nested ? m_nested->preprocess_state() : std::vector<double>{};
    }
    std::vector<std::string> aov_names() const override { return m_names; }

    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        return m_nested ? m_nested->Li(scene, sampler, ray) : Color();
    }

    Color sample(const Scene &scene, Sampler &sampler, const Ray &ray, float *aovs) const override {
        SurfaceInteraction si = scene.ray_intersect(ray);
        Color L;
        if (m_nested) {
            L = m_nested->Li(scene, sampler, ray);
            aovs[0] = L.r, aovs[1] = L.g, aovs[2] = L.b, aovs[3] = si.is_valid() ? 1.f : 0.f;
            aovs += 4;
        }
        for (AovType k : m_kinds) {
            if (!si.is_valid()) {
                int n = k == AovType::Depth ? 1 : k == AovType::UV ? 2 : 3;
                for (int i = 0; i < n; ++i) *aovs++ = 0;
                continue;
            }
            switch (k) {
            case AovType::Depth:
                // From where the sensor starts the ray (its near plane), as `depth` and Mitsuba.
                *aovs++ = si.t - ray.tmin;
                break;
            case AovType::Position:
                aovs = put(aovs, si.p);
                break;
            case AovType::GeoNormal:
                aovs = put(aovs, si.n);
                break;
            case AovType::ShNormal:
                aovs = put(aovs, si.sh_frame.n);
                break;
            case AovType::DpDu:
                aovs = put(aovs, si.dp_du);
                break;
            case AovType::DpDv:
                aovs = put(aovs, si.dp_dv);
                break;
            case AovType::UV:
                *aovs++ = si.uv.x, *aovs++ = si.uv.y;
                break;
            case AovType::Albedo: {
                // Mitsuba's generic diffuse reflectance: pi times eval towards the normal
                // (exactly the reflectance of `diffuse`).
                Color a = si.bsdf()->eval({}, si, {0, 0, 1}) * Pi;
                *aovs++ = a.r, *aovs++ = a.g, *aovs++ = a.b;
                break;
            }
            }
        }
        return L;
    }

private:
    static float *put(float *dst, Vector3f v) {
        dst[0] = v.x, dst[1] = v.y, dst[2] = v.z;
        return dst + 3;
    }

    std::vector<AovType> m_kinds;
    std::vector<std::string> m_names;
    std::shared_ptr<SamplingIntegrator> m_nested;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::AOVIntegrator, "Arbitrary output values: depth, normals, uv, ...")
