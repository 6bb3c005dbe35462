// Constant volume (Mitsuba 3 `constvolume`): `value` (a number, a colour or a texture read at
// uv (0, 0); default 1) everywhere in the unit cube under `to_world`.
#include "radiant/plugin.h"
#include "radiant/texture.h"
#include "radiant/volume.h"

namespace radiant {

class ConstVolume final : public ConstantVolume {
public:
    explicit ConstVolume(const Properties &props)
        : ConstantVolume(value(props), props.get_transform("to_world", Transform())) {}

private:
    static std::shared_ptr<Texture> value(const Properties &props) {
        std::shared_ptr<Texture> tex = props.get_texture("value", Color(1.f));
        if (!tex->maximum())
            throw props.error("value", "constvolume needs a texture whose maximum is known");
        return tex;
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ConstVolume, "Constant volume")
