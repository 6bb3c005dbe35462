#include "radiant/object.h"

#include <array>
#include <utility>

namespace radiant {

static const std::array<std::pair<PluginKind, const char *>, 12> kind_tags = {{
    {PluginKind::Integrator, "integrator"},
    {PluginKind::Sensor, "sensor"},
    {PluginKind::Film, "film"},
    {PluginKind::Filter, "rfilter"},
    {PluginKind::Sampler, "sampler"},
    {PluginKind::Shape, "shape"},
    {PluginKind::BSDF, "bsdf"},
    {PluginKind::Emitter, "emitter"},
    {PluginKind::Texture, "texture"},
    {PluginKind::Medium, "medium"},
    {PluginKind::PhaseFunction, "phase"},
    {PluginKind::Volume, "volume"},
}};

const char *kind_tag(PluginKind kind) {
    for (auto &[k, tag] : kind_tags)
        if (k == kind) return tag;
    return "?";
}

bool kind_from_tag(const std::string &tag, PluginKind &kind) {
    for (auto &[k, t] : kind_tags)
        if (tag == t) return kind = k, true;
    return false;
}

} // namespace radiant
