#include "radiant/transform.h"
#include "radiant/error.h"

#include <cmath>

namespace radiant {

Matrix4 Matrix4::identity() {
    Matrix4 r;
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1;
    return r;
}

Matrix4 Matrix4::operator*(const Matrix4 &o) const {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) r.m[i][j] += m[i][k] * o.m[k][j];
    return r;
}

Matrix4 Matrix4::transpose() const {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
    return r;
}

Matrix4 Matrix4::inverse() const {
    // Gauss-Jordan elimination with partial pivoting.
    Matrix4 a = *this, inv = identity();
    for (int c = 0; c < 4; ++c) {
        int piv = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::abs(a.m[r][c]) > std::abs(a.m[piv][c])) piv = r;
        if (a.m[piv][c] == 0 || !std::isfinite(a.m[piv][c]))
            throw Error("transform is singular and cannot be inverted");
        std::swap(a.m[c], a.m[piv]);
        std::swap(inv.m[c], inv.m[piv]);
        double s = 1.0 / a.m[c][c];
        for (int j = 0; j < 4; ++j) a.m[c][j] *= s, inv.m[c][j] *= s;
        for (int r = 0; r < 4; ++r) {
            if (r == c) continue;
            double f = a.m[r][c];
            for (int j = 0; j < 4; ++j) a.m[r][j] -= f * a.m[c][j], inv.m[r][j] -= f * inv.m[c][j];
        }
    }
    return inv;
}

Transform Transform::translate(Vector3f t) {
    Matrix4 m = Matrix4::identity(), inv = Matrix4::identity();
    for (int i = 0; i < 3; ++i) m.m[i][3] = t[i], inv.m[i][3] = -double(t[i]);
    return {m, inv};
}

Transform Transform::scale(Vector3f s) {
    Matrix4 m = Matrix4::identity();
    for (int i = 0; i < 3; ++i) m.m[i][i] = s[i];
    return Transform(m);
}

Transform Transform::rotate(Vector3f axis, float angle_deg, bool normalize) {
    double len =
        std::sqrt(double(axis.x) * axis.x + double(axis.y) * axis.y + double(axis.z) * axis.z);
    if (len == 0) throw Error("rotation axis has zero length");
    if (!normalize) len = 1;
    double x = axis.x / len, y = axis.y / len, z = axis.z / len;
    double th = angle_deg * (M_PI / 180.0), s = std::sin(th), c = std::cos(th), t = 1 - c;
    Matrix4 m = Matrix4::identity();
    m.m[0][0] = x * x * t + c, m.m[0][1] = x * y * t - z * s, m.m[0][2] = x * z * t + y * s;
    m.m[1][0] = x * y * t + z * s, m.m[1][1] = y * y * t + c, m.m[1][2] = y * z * t - x * s;
    m.m[2][0] = x * z * t - y * s, m.m[2][1] = y * z * t + x * s, m.m[2][2] = z * z * t + c;
    if (std::abs(x * x + y * y + z * z - 1) > 1e-6) return Transform(m);
    return {m, m.transpose()};
}

Transform Transform::look_at(Point3f origin, Point3f target, Vector3f up) {
    Vector3f dir = target - origin;
    if (squared_norm(dir) == 0) throw Error("lookat: origin and target coincide");
    dir = normalize(dir);
    Vector3f left = cross(normalize(up), dir);
    if (squared_norm(left) == 0) throw Error("lookat: up is parallel to the viewing direction");
    left = normalize(left);
    Vector3f new_up = cross(dir, left);
    Matrix4 m = Matrix4::identity();
    for (int i = 0; i < 3; ++i)
        m.m[i][0] = left[i], m.m[i][1] = new_up[i], m.m[i][2] = dir[i], m.m[i][3] = origin[i];
    return Transform(m);
}

Point3f Transform::apply_point(const Point3f &p) const {
    double r[4];
    for (int i = 0; i < 4; ++i)
        r[i] = m_m.m[i][0] * p.x + m_m.m[i][1] * p.y + m_m.m[i][2] * p.z + m_m.m[i][3];
    if (r[3] != 1.0) return {float(r[0] / r[3]), float(r[1] / r[3]), float(r[2] / r[3])};
    return {float(r[0]), float(r[1]), float(r[2])};
}

Vector3f Transform::apply_vector(const Vector3f &v) const {
    double r[3];
    for (int i = 0; i < 3; ++i) r[i] = m_m.m[i][0] * v.x + m_m.m[i][1] * v.y + m_m.m[i][2] * v.z;
    return {float(r[0]), float(r[1]), float(r[2])};
}

Normal3f Transform::apply_normal(const Normal3f &n) const {
    double r[3];
    for (int i = 0; i < 3; ++i)
        r[i] = m_inv.m[0][i] * n.x + m_inv.m[1][i] * n.y + m_inv.m[2][i] * n.z;
    return {float(r[0]), float(r[1]), float(r[2])};
}

} // namespace radiant
