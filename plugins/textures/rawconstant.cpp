// A constant that is used as given (Mitsuba 3 `rawconstant`): `value` is a float or a 3D
// <vector>, never converted as a colour would be (no sRGB, no spectral upsampling), so it
// can hold data such as the identity normal map (0.5, 0.5, 1) or a negative number. As in
// Mitsuba an <rgb> value is an error.
#include "radiant/plugin.h"
#include "radiant/texture.h"

namespace radiant {

class RawConstant final : public Texture {
public:
    explicit RawConstant(const Properties &props) {
        std::optional<PropertyType> type = props.type_of("value");
        // A point is read as a vector too, as get_vector does (a dict's list of three numbers).
        if (type == PropertyType::Vector || type == PropertyType::Point) {
            Vector3f v = props.get_vector("value");
            m_value = Color(v.x, v.y, v.z);
        } else if (type == PropertyType::Float) {
            m_value = Color(props.get_float("value"));
        } else {
            throw props.error("value", "rawconstant takes a <float> or a 3D <vector> value");
        }
    }

    Color eval(const SurfaceInteraction &) const override { return m_value; }

    /// The value of a float; the luminance of a vector (Mitsuba throws), as radiant reads a
    /// three-channel `mesh_attribute` as a float.
    float eval_1(const SurfaceInteraction &) const override {
        return m_value.r == m_value.g && m_value.g == m_value.b ? m_value.r : m_value.luminance();
    }

    Vector2f eval_1_grad(const SurfaceInteraction &) const override { return {0, 0}; }

    Color mean() const override { return m_value; }
    std::optional<Color> maximum() const override { return m_value; }

private:
    Color m_value;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RawConstant, "Constant texture whose value is used as given")
