// Affine/projective 4x4 transforms kept with their inverse, in double precision so that
// composing many scene transforms and scaling scenes by 1e-3 or 1e4 stays accurate.
#pragma once

#include "radiant/math.h"

#include <array>

namespace radiant {

struct Matrix4 {
    std::array<std::array<double, 4>, 4> m{};
    static Matrix4 identity();
    Matrix4 operator*(const Matrix4 &o) const;
    /// General inverse; throws when the matrix is singular.
    Matrix4 inverse() const;
    Matrix4 transpose() const;
    bool operator==(const Matrix4 &) const = default;
};

class Transform {
public:
    Transform() : m_m(Matrix4::identity()), m_inv(Matrix4::identity()) {}
    explicit Transform(const Matrix4 &m) : m_m(m), m_inv(m.inverse()) {}
    Transform(const Matrix4 &m, const Matrix4 &inv) : m_m(m), m_inv(inv) {}

    static Transform translate(Vector3f t);
    static Transform scale(Vector3f s);
    /// Counter-clockwise rotation by `angle_deg` degrees about `axis` (Mitsuba's convention).
    /// With `normalize` false the axis is used as given, as Mitsuba 3 does: an axis that is
    /// not unit length then gives a matrix that also scales and shears.
    static Transform rotate(Vector3f axis, float angle_deg, bool normalize = true);
    /// Camera-to-world frame looking from `origin` at `target`: +Z forward, +Y up, +X left.
    static Transform look_at(Point3f origin, Point3f target, Vector3f up);

    Transform operator*(const Transform &o) const { return {m_m * o.m_m, o.m_inv * m_inv}; }
    Transform inverse() const { return {m_inv, m_m}; }
    const Matrix4 &matrix() const { return m_m; }

    Point3f apply_point(const Point3f &p) const;
    Vector3f apply_vector(const Vector3f &v) const;
    /// Normals transform with the inverse transpose.
    Normal3f apply_normal(const Normal3f &n) const;
    /// Column `i` of the matrix: the image of axis `i` (0 to 2), or the translation (3).
    Vector3f column(int i) const {
        return {float(m_m.m[0][i]), float(m_m.m[1][i]), float(m_m.m[2][i])};
    }

private:
    Matrix4 m_m, m_inv;
};

} // namespace radiant
