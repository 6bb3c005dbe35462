#include "common/energy.h"
#include "radiant/logging.h"

namespace radiant {

float energy_conservation_scale(
    const Properties &props,
    std::initializer_list<std::pair<const char *, const Texture *>> textures) {
    if (!props.get_bool("ensure_energy_conservation", true)) return 1;
    Color sum;
    std::string names;
    for (auto [name, tex] : textures) {
        std::optional<Color> m = tex->maximum();
        if (!m) return 1;
        sum += *m;
        names += (names.empty() ? "" : " + ") + std::string(name);
    }
    float largest = sum.max_value();
    if (!(largest > 1)) return 1;
    float scale = 0.99f / largest;
    const SourceLocation &loc = props.location();
    warn("{}{}: {} reaches {} in one channel, which creates energy; scaling by {} as Mitsuba "
         "0.6 does (ensure_energy_conservation=false keeps the values)",
         loc.empty() ? "" : loc.str() + ": ", props.plugin_name(), names, largest, scale);
    return scale;
}

} // namespace radiant
