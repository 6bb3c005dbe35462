// A mesh's per-vertex or per-face data as a texture (Mitsuba 3 `mesh_attribute`), e.g. the
// vertex colours of a PLY file: `name` is "vertex_..." or "face_...", `scale` multiplies it.
// The shape that was hit is asked at each evaluation, so one texture serves several meshes;
// a mesh without the attribute is an error when it is first shaded (Mitsuba 3.6 also fails at
// render time, not when loading).
#include "radiant/plugin.h"
#include "radiant/shape.h"
#include "radiant/texture.h"

namespace radiant {

class MeshAttributeTexture final : public Texture {
public:
    explicit MeshAttributeTexture(const Properties &props) {
        m_name = props.get_string("name");
        if (!m_name.starts_with("vertex_") && !m_name.starts_with("face_"))
            throw props.error("name", "the attribute name must start with \"vertex_\" or "
                                      "\"face_\" (e.g. vertex_color)");
        m_scale = props.get_float("scale", 1.f);
    }

    Color eval(const SurfaceInteraction &si) const override {
        return shape(si).eval_attribute(m_name, si) * m_scale;
    }

    /// A one-channel attribute's value; the luminance of a three-channel one.
    float eval_1(const SurfaceInteraction &si) const override {
        int channels = 0;
        Color c = shape(si).eval_attribute(m_name, si, &channels);
        return (channels == 1 ? c.r : c.luminance()) * m_scale;
    }

    /// Unknown without a shape: the scale stands in (it only steers sampling and light
    /// selection weights, never the image).
    Color mean() const override { return Color(m_scale); }

private:
    const Shape &shape(const SurfaceInteraction &si) const {
        if (!si.shape) fail("mesh_attribute '{}' evaluated away from any shape", m_name);
        return *si.shape;
    }

    std::string m_name;
    float m_scale = 1;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::MeshAttributeTexture, "Per-vertex or per-face attribute of a mesh")
