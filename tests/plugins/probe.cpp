// A texture plugin built into two folders with different descriptions, to test search order.
#include "radiant/plugin.h"
#include "radiant/texture.h"

namespace {
class Probe final : public radiant::Texture {
public:
    explicit Probe(const radiant::Properties &) {}
    radiant::Color eval(const radiant::SurfaceInteraction &) const override { return {}; }
    radiant::Color mean() const override { return {}; }
};
} // namespace

RADIANT_EXPORT_PLUGIN(Probe, PROBE_DESCRIPTION)
