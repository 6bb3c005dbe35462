// Solid-angle sampling of triangles and the ray-cast form factor estimators.
#include "formfactor.h"

#include "radiant/scene.h"

#include <cmath>
#include <vector>

namespace radiant::radiosity {

Rng::Rng(uint64_t seq, uint64_t seed) : m_state(0), m_inc((seq << 1u) | 1u) {
    next_u32();
    m_state += seed;
    next_u32();
}

uint32_t Rng::next_u32() {
    uint64_t old = m_state;
    m_state = old * 6364136223846793005ULL + m_inc;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
}

float solid_angle(Point3f x, const Point3f p[3]) {
    Vector3f a = normalize(p[0] - x), b = normalize(p[1] - x), c = normalize(p[2] - x);
    float num = std::abs(dot(a, cross(b, c)));
    float den = 1 + dot(a, b) + dot(b, c) + dot(c, a);
    return 2 * std::atan2(num, den);
}

namespace {

/// Double-precision vectors for the spherical construction: in float, the angle sum minus pi
/// of a small spherical triangle loses most of its digits (acos near 1), which biased the
/// form factors of thin patches by several percent.
struct V3 {
    double x, y, z;
    V3 operator+(V3 o) const { return {x + o.x, y + o.y, z + o.z}; }
    V3 operator-(V3 o) const { return {x - o.x, y - o.y, z - o.z}; }
    V3 operator-() const { return {-x, -y, -z}; }
    V3 operator*(double s) const { return {x * s, y * s, z * s}; }
};
double dot(V3 a, V3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 normalize(V3 v) {
    return v * (1 / std::sqrt(dot(v, v)));
}
V3 to_v3(Vector3f v) {
    return normalize(V3{v.x, v.y, v.z});
}

/// A direction uniform in the spherical triangle of unit vectors (a, b, c), of solid angle
/// `area` (Arvo 1995, in pbrt-v4's formulation); false when the triangle is too small for it.
bool sample_spherical_triangle(V3 a, V3 b, V3 c, double u0, double u1, Vector3f &w, double &area) {
    V3 nab = cross(a, b), nbc = cross(b, c), nca = cross(c, a);
    if (dot(nab, nab) < 1e-24 || dot(nbc, nbc) < 1e-24 || dot(nca, nca) < 1e-24) return false;
    nab = normalize(nab), nbc = normalize(nbc), nca = normalize(nca);
    auto angle = [](V3 u, V3 v) { return std::acos(std::clamp(dot(u, v), -1.0, 1.0)); };
    double alpha = angle(nab, -nca), beta = angle(nbc, -nab), gamma = angle(nca, -nbc);
    area = alpha + beta + gamma - M_PI;
    if (!(area > 1e-6)) return false;
    double phi = M_PI + u0 * area - alpha;
    double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
    double cos_alpha = std::cos(alpha), sin_alpha = std::sin(alpha);
    double k1 = cos_phi + cos_alpha, k2 = sin_phi - sin_alpha * dot(a, b);
    double cos_bp = (k2 + (k2 * cos_phi - k1 * sin_phi) * cos_alpha) /
                    ((k2 * sin_phi + k1 * cos_phi) * sin_alpha);
    cos_bp = std::clamp(cos_bp, -1.0, 1.0);
    V3 ca = c - a * dot(c, a);
    if (!(dot(ca, ca) > 0)) return false;
    V3 cp = a * cos_bp + normalize(ca) * std::sqrt(std::max(0.0, 1 - cos_bp * cos_bp));
    double cos_theta = 1 - u1 * (1 - dot(cp, b));
    V3 cpb = cp - b * dot(cp, b);
    if (!(dot(cpb, cpb) > 0)) return false;
    V3 d = b * cos_theta + normalize(cpb) * std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
    w = normalize(Vector3f(float(d.x), float(d.y), float(d.z)));
    return std::isfinite(w.x + w.y + w.z);
}

/// One ray's contribution to the point-to-triangle form factor, with stratified (u0, u1).
double contribution(const Scene *scene, Point3f x, Normal3f n, const Point3f p[3], Normal3f np,
                    float u0, float u1, const FormFactorOptions &o, bool &blocked) {
    blocked = false;
    Vector3f a = p[0] - x, b = p[1] - x, c = p[2] - x;
    float scale = std::max({norm(a), norm(b), norm(c)});
    Vector3f w;
    double weight, area;
    if (sample_spherical_triangle(to_v3(a), to_v3(b), to_v3(c), u0, u1, w, area)) {
        weight = area / Pi;
    } else {
        // Too small a solid angle for the spherical construction: area sampling is accurate.
        float su = std::sqrt(u0);
        Point3f y = p[0] * (1 - su) + p[1] * (su * (1 - u1)) + p[2] * (su * u1);
        Vector3f d = y - x;
        float r2 = squared_norm(d);
        if (!(r2 > 0)) return 0;
        w = d / std::sqrt(r2);
        weight = 0.5 * norm(cross(p[1] - p[0], p[2] - p[0])) * absdot(w, np) / (Pi * r2);
    }
    float cos_x = dot(w, n), cos_far = -dot(w, np);
    if (cos_x <= 0 || cos_far <= 0) return 0;
    if (o.drop_receiver_cosine) weight /= cos_far;
    if (o.visibility) {
        float t = dot(p[0] - x, np) / dot(w, np);
        float eps = 1e-4f * scale;
        if (t > 2 * eps && scene->ray_test(Ray(x, w, eps, t - eps))) {
            blocked = true;
            return 0;
        }
    }
    return weight * cos_x;
}

Normal3f normal_of(const Point3f p[3]) {
    return normalize(cross(p[1] - p[0], p[2] - p[0]));
}

FormFactorEstimate finish(double sum, double sum2, uint32_t n, uint32_t blocked) {
    FormFactorEstimate e;
    e.partial = blocked > 0 && sum > 0;
    e.value = sum / n;
    e.ray_stddev = n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0;
    return e;
}

} // namespace

bool may_see(const Point3f a[3], Normal3f na, const Point3f b[3], Normal3f nb) {
    auto in_front = [](const Point3f q[3], Point3f o, Normal3f n) {
        float eps = 1e-6f * std::max(norm(q[0] - o), norm(q[1] - o));
        for (int k = 0; k < 3; ++k)
            if (dot(q[k] - o, n) > eps) return true;
        return false;
    };
    return in_front(b, a[0], na) && in_front(a, b[0], nb);
}

FormFactorEstimate point_form_factor(const Scene *scene, Point3f x, Normal3f n, const Point3f p[3],
                                     Rng &rng, const FormFactorOptions &o) {
    Normal3f np = normal_of(p);
    if (dot(x - p[0], np) <= 0) return {};
    // Jittered strata over the square that maps to the spherical triangle.
    uint32_t m = std::max(1u, uint32_t(std::sqrt(float(o.samples))));
    double sum = 0, sum2 = 0;
    uint32_t blocked = 0;
    for (uint32_t i = 0; i < o.samples; ++i) {
        uint32_t s = i % (m * m);
        bool b;
        double c = contribution(scene, x, n, p, np, ((s % m) + rng.next()) / m,
                                ((s / m) + rng.next()) / m, o, b);
        sum += c, sum2 += c * c, blocked += b;
    }
    return finish(sum, sum2, o.samples, blocked);
}

FormFactorEstimate form_factor(const Scene *scene, const Point3f a[3], Normal3f na,
                               const Point3f b[3], Rng &rng, const FormFactorOptions &o) {
    Normal3f nb = normal_of(b);
    uint32_t m = std::max(1u, uint32_t(std::sqrt(float(o.samples))));
    double sum = 0, sum2 = 0;
    // Points and directions are both stratified; a random pairing of their strata (a fresh
    // permutation per estimate) keeps the pairs jointly uniform, so the estimate is unbiased.
    std::vector<uint32_t> perm(m * m);
    for (uint32_t k = 0; k < m * m; ++k) {
        uint32_t j = rng.next_u32() % (k + 1);
        perm[k] = perm[j], perm[j] = k;
    }
    uint32_t blocked = 0;
    for (uint32_t i = 0; i < o.samples; ++i) {
        uint32_t s = i % (m * m), t = perm[s];
        float su = std::sqrt(((s % m) + rng.next()) / m), v = ((s / m) + rng.next()) / m;
        Point3f x = a[0] * (1 - su) + a[1] * (su * (1 - v)) + a[2] * (su * v);
        double c = 0;
        bool bl = false;
        if (dot(x - b[0], nb) > 0)
            c = contribution(scene, x, na, b, nb, ((t % m) + rng.next()) / m,
                             ((t / m) + rng.next()) / m, o, bl);
        sum += c, sum2 += c * c, blocked += bl;
    }
    return finish(sum, sum2, o.samples, blocked);
}

} // namespace radiant::radiosity
