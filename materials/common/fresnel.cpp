#include "fresnel.h"

#include <cmath>

namespace radiant {

DielectricFresnel fresnel_dielectric(float cos_i, float eta) {
    bool outside = cos_i >= 0;
    float eta_it = outside ? eta : 1 / eta, eta_ti = outside ? 1 / eta : eta;
    // Snell's law: sin_t = eta_ti * sin_i.
    float cos_t2 = 1 - eta_ti * eta_ti * (1 - cos_i * cos_i);
    if (cos_t2 <= 0) return {1.f, 0.f, eta_it, eta_ti};
    float ci = std::abs(cos_i), ct = std::sqrt(cos_t2);
    float r;
    if (eta == 1)
        r = 0;
    else if (ci == 0)
        r = 1;
    else {
        float rs = (ci - eta_it * ct) / (ci + eta_it * ct);
        float rp = (eta_it * ci - ct) / (eta_it * ci + ct);
        r = 0.5f * (rs * rs + rp * rp);
    }
    return {r, outside ? -ct : ct, eta_it, eta_ti};
}

Color fresnel_conductor(float cos_i, const Color &eta, const Color &k) {
    // Exact unpolarized reflectance of a complex index (e.g. Born and Wolf), per channel.
    float c = std::min(std::abs(cos_i), 1.f), c2 = c * c, s2 = 1 - c2;
    Color out;
    for (int i = 0; i < 3; ++i) {
        float n = eta[i], kk = k[i];
        float t0 = n * n - kk * kk - s2;
        float a2b2 = std::sqrt(std::max(t0 * t0 + 4 * n * n * kk * kk, 0.f));
        float a = std::sqrt(std::max(0.5f * (a2b2 + t0), 0.f));
        float t1 = a2b2 + c2, t2 = 2 * a * c;
        float rs = t1 + t2 > 0 ? (t1 - t2) / (t1 + t2) : 1.f;
        float t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
        float rp = t3 + t4 > 0 ? rs * (t3 - t4) / (t3 + t4) : 1.f;
        out[i] = std::clamp(0.5f * (rs + rp), 0.f, 1.f);
    }
    return out;
}

float fresnel_diffuse_reflectance(float eta) {
    if (eta < 1) {
        float inv = 1 / eta;
        return 0.0636f * inv + 0.6681f + eta * (0.7099f - 1.4399f * eta);
    }
    // A polynomial in 1 / eta, by Horner's scheme.
    const float c[] = {0.919317f, -3.4793f, 6.75335f, -7.80989f, 4.98554f, -1.36881f};
    float x = 1 / eta, r = 0;
    for (int i = 5; i >= 0; --i) r = r * x + c[i];
    return r;
}

} // namespace radiant
