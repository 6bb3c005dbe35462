// Normalized Blinn-Phong: a Lambertian lobe plus
//   f_s = specular_reflectance * K(n) * cos^n(theta_h),
// theta_h the angle of the half vector h = normalize(wi + wo) from the normal. Parameters as
// Mitsuba 0.6's `phong` (Mitsuba has no Blinn-Phong plugin). K is the exact normalization of
// F. Giesen, "The Blinn-Phong normalization zoo" (2009):
//   K(n) = (n + 2)(n + 4) / (8 pi (2^(-n/2) + n)),
// which makes a white lobe reflect everything at normal incidence (the common approximation
// is (n + 8) / (8 pi)); n = 0 is Lambertian. Away from normal incidence the lobe loses energy
// (about cos^2(theta_i) for large n); it is reciprocal since h is symmetric. Sampling draws h
// with density (n + 1) / (2 pi) cos^n(theta_h) and reflects wi about it (Jacobian 1 / (4 wo.h)).
#include "common/phong_base.h"
#include "radiant/plugin.h"

#include <cmath>

namespace radiant {

class BlinnPhong final : public PhongBase {
public:
    explicit BlinnPhong(const Properties &props) : PhongBase(props) {}

private:
    static float normalization(float n) {
        return (n + 2) * (n + 4) / (8 * Pi * (std::exp2(-0.5f * n) + n));
    }

    float lobe_f(Vector3f wi, Vector3f wo, float n) const override {
        Vector3f h = normalize(wi + wo);
        return normalization(n) * std::pow(std::min(h.z, 1.f), n);
    }

    float lobe_pdf(Vector3f wi, Vector3f wo, float n) const override {
        Vector3f h = normalize(wi + wo);
        float cos_h = std::min(h.z, 1.f), dwo = dot(wo, h);
        if (!(dwo > 0)) return 0;
        return (n + 1) * (0.5f * InvPi) * std::pow(cos_h, n) / (4 * dwo);
    }

    Vector3f lobe_sample(Vector3f wi, Point2f u, float n) const override {
        float c = std::pow(u.y, 1 / (n + 1)), s = safe_sqrt(1 - c * c), phi = 2 * Pi * u.x;
        Vector3f h(s * std::cos(phi), s * std::sin(phi), c);
        float d = dot(wi, h);
        // A half vector facing away from wi reflects it into a direction whose own half vector
        // is -h, outside the density above: the draw fails.
        if (d <= 0) return {0, 0, -1};
        return h * (2 * d) - wi;
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::BlinnPhong, "Normalized Blinn-Phong (Giesen's exact normalization)")
