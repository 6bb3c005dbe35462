// Double-precision vectors for the analytic shapes, which intersect in double so that hits
// stay accurate far from the shape's center and at grazing angles.
#pragma once

#include "radiant/transform.h"

#include <cmath>

namespace radiant {

struct Vector3d {
    double x = 0, y = 0, z = 0;
    constexpr Vector3d() = default;
    constexpr Vector3d(double x, double y, double z) : x(x), y(y), z(z) {}
    constexpr explicit Vector3d(Vector3f v) : x(v.x), y(v.y), z(v.z) {}
    constexpr explicit operator Vector3f() const { return {float(x), float(y), float(z)}; }
    constexpr Vector3d operator+(Vector3d o) const { return {x + o.x, y + o.y, z + o.z}; }
    constexpr Vector3d operator-(Vector3d o) const { return {x - o.x, y - o.y, z - o.z}; }
    constexpr Vector3d operator*(double s) const { return {x * s, y * s, z * s}; }
};

constexpr double dot(Vector3d a, Vector3d b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vector3d cross(Vector3d a, Vector3d b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vector3d v) {
    return std::sqrt(dot(v, v));
}

/// Column `j` of the upper-left 3x3 block: where the matrix sends the j-th axis.
inline Vector3d matrix_column(const Matrix4 &m, int j) {
    return {m.m[0][j], m.m[1][j], m.m[2][j]};
}

inline Vector3d apply_point(const Matrix4 &m, Vector3d p) {
    return matrix_column(m, 0) * p.x + matrix_column(m, 1) * p.y + matrix_column(m, 2) * p.z +
           matrix_column(m, 3);
}
inline Vector3d apply_vector(const Matrix4 &m, Vector3d v) {
    return matrix_column(m, 0) * v.x + matrix_column(m, 1) * v.y + matrix_column(m, 2) * v.z;
}

/// True when the bottom row is (0 0 0 1), i.e. the transform has no projective part.
inline bool is_affine(const Matrix4 &m) {
    return m.m[3][0] == 0 && m.m[3][1] == 0 && m.m[3][2] == 0 && m.m[3][3] == 1;
}

/// A float box that contains the double box [lo, hi] (Embree's bounds must not cut the shape).
inline BoundingBox outward_box(Vector3d lo, Vector3d hi) {
    auto down = [](double v) {
        float f = float(v);
        return double(f) > v ? std::nextafter(f, -Inf) : f;
    };
    auto up = [](double v) {
        float f = float(v);
        return double(f) < v ? std::nextafter(f, Inf) : f;
    };
    BoundingBox b;
    b.lo = {down(lo.x), down(lo.y), down(lo.z)};
    b.hi = {up(hi.x), up(hi.y), up(hi.z)};
    return b;
}

} // namespace radiant
