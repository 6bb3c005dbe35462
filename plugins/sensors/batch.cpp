// Batch of sensors (Mitsuba 3 `batch`): several sensors rendered side by side into the batch's
// own film, which must be as many slices wide as there are sensors; each nested sensor's
// projection is re-derived for its slice, and its own film and sampler are ignored (as in
// Mitsuba). A camera ray's film position picks the slice. A light tracer connects each vertex
// to one sensor drawn uniformly, where Mitsuba draws among the sensors that see the point; both
// are unbiased. The sensor's weight needs no factor: the 1 / n of the draw cancels against the
// film being n slices wide (a pixel is width x height / paths times its splats).
#include "radiant/plugin.h"
#include "radiant/sensor.h"

#include <algorithm>

namespace radiant {

class BatchSensor final : public Sensor {
public:
    explicit BatchSensor(const Properties &props) : Sensor(props) {
        for (auto &obj : props.take_objects(PluginKind::Sensor))
            m_sensors.push_back(std::static_pointer_cast<Sensor>(obj));
        if (m_sensors.empty()) throw props.error("", "batch needs at least one nested <sensor>");
        const int n = int(m_sensors.size()), w = m_film->width();
        if (w % n != 0)
            throw props.error("", fmt::format("the film's width {} must be a multiple of "
                                              "the number of sensors ({})",
                                              w, n));
        props.ignore({"srf"});
        for (auto &s : m_sensors) s->set_film_aspect(w / n, m_film->height());
    }

    void set_scene(const Scene &scene) override {
        for (auto &s : m_sensors) s->set_scene(scene);
    }

    SensorRaySample sample_ray(Point2f pos, Point2f aperture) const override {
        const float n = float(m_sensors.size());
        const size_t k = std::min(size_t(pos.x * n), m_sensors.size() - 1);
        return m_sensors[k]->sample_ray({pos.x * n - float(k), pos.y}, aperture);
    }

    WeightedSensorDirectionSample sample_direction(const SurfaceInteraction &ref,
                                                   Point2f u) const override {
        const float n = float(m_sensors.size());
        const size_t k = std::min(size_t(u.x * n), m_sensors.size() - 1);
        const float rest = std::min(u.x * n - float(k), 0x1.fffffep-1f);
        WeightedSensorDirectionSample s = m_sensors[k]->sample_direction(ref, {rest, u.y});
        s.ds.film_pos.x = (s.ds.film_pos.x + float(k)) / n;
        return s;
    }

private:
    std::vector<std::shared_ptr<Sensor>> m_sensors;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::BatchSensor, "Several sensors side by side in one film")
