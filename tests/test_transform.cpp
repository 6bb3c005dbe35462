// radiant::Transform against Mitsuba 3's conventions, with matrices worked out by hand.
#include "radiant/error.h"
#include "radiant/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

using namespace radiant;

namespace {

/// Row-major, as Mitsuba's <matrix value="..."/> is written.
Matrix4 rows(std::initializer_list<double> v) {
    Matrix4 r;
    auto it = v.begin();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = *it++;
    return r;
}

testing::AssertionResult near(Vector3f a, Vector3f b, float tol = 1e-5f) {
    if (norm(a - b) <= tol) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") != ("
                                       << b.x << ", " << b.y << ", " << b.z << ")";
}

testing::AssertionResult near(const Matrix4 &a, const Matrix4 &b, double tol = 1e-6) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (std::abs(a.m[i][j] - b.m[i][j]) > tol)
                return testing::AssertionFailure()
                       << "entry (" << i << ", " << j << "): " << a.m[i][j] << " != " << b.m[i][j];
    return testing::AssertionSuccess();
}

// Mitsuba's <transform> applies its children in order, each one left-multiplying.
Transform compose(std::initializer_list<Transform> ops) {
    Transform t;
    for (const Transform &op : ops) t = op * t;
    return t;
}

} // namespace

TEST(Transform, Translate) {
    Transform t = Transform::translate({1, 2, 3});
    EXPECT_TRUE(near(t.matrix(), rows({1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1})));
    EXPECT_TRUE(near(t.apply_point({1, 1, 1}), {2, 3, 4}));
    EXPECT_TRUE(near(t.inverse().apply_point({2, 3, 4}), {1, 1, 1}));
    // Directions and normals do not move.
    EXPECT_TRUE(near(t.apply_vector({1, 1, 1}), {1, 1, 1}));
    EXPECT_TRUE(near(t.apply_normal({0, 0, 1}), {0, 0, 1}));
}

TEST(Transform, Scale) {
    Transform t = Transform::scale({2, 3, 4});
    EXPECT_TRUE(near(t.matrix(), rows({2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1})));
    EXPECT_TRUE(near(t.apply_point({1, 1, 1}), {2, 3, 4}));
    EXPECT_TRUE(near(t.apply_vector({1, -1, 1}), {2, -3, 4}));
    EXPECT_TRUE(near(t.inverse().apply_point({2, 3, 4}), {1, 1, 1}));
}

TEST(Transform, RotateIsCounterClockwiseInDegrees) {
    Transform rz = Transform::rotate({0, 0, 1}, 90);
    EXPECT_TRUE(near(rz.matrix(), rows({0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})));
    EXPECT_TRUE(near(rz.apply_vector({1, 0, 0}), {0, 1, 0}));
    EXPECT_TRUE(near(Transform::rotate({1, 0, 0}, 90).apply_vector({0, 1, 0}), {0, 0, 1}));
    EXPECT_TRUE(near(Transform::rotate({0, 1, 0}, 90).apply_vector({0, 0, 1}), {1, 0, 0}));
    EXPECT_TRUE(near(Transform::rotate({0, 0, 1}, -90).apply_vector({1, 0, 0}), {0, -1, 0}));
    // The axis need not be normalized; 120 degrees about the diagonal cycles the axes.
    EXPECT_TRUE(near(Transform::rotate({0, 0, 5}, 90).apply_vector({1, 0, 0}), {0, 1, 0}));
    Transform diag = Transform::rotate({1, 1, 1}, 120);
    EXPECT_TRUE(near(diag.apply_vector({1, 0, 0}), {0, 1, 0}));
    EXPECT_TRUE(near(diag.apply_vector({0, 1, 0}), {0, 0, 1}));
    // Mitsuba 3's XML uses the axis as written; its matrix for (1, 1, 0) and 40 degrees, from
    // mitsuba.ScalarTransform4f().rotate([1, 1, 0], 40), is not a rotation.
    Transform raw = Transform::rotate({1, 1, 0}, 40, false);
    EXPECT_TRUE(near(raw.matrix(), rows({1, 0.233956, 0.642788, 0, 0.233956, 1, -0.642788, 0,
                                         -0.642788, 0.642788, 0.766044, 0, 0, 0, 0, 1})));
    EXPECT_TRUE(near(raw.inverse().matrix(), raw.matrix().inverse()));
    // A rotation's inverse is its transpose.
    Transform r = Transform::rotate({1, 2, 3}, 37);
    EXPECT_TRUE(near(r.inverse().matrix(), r.matrix().transpose()));
    EXPECT_TRUE(near(r.inverse().matrix(), r.matrix().inverse()));
}

TEST(Transform, CompositionAppliesLaterOperationsLast) {
    // <translate x="1"/><scale value="2"/>: p -> 2 (p + x).
    Transform ts = compose({Transform::translate({1, 0, 0}), Transform::scale(Vector3f(2))});
    EXPECT_TRUE(near(ts.matrix(), rows({2, 0, 0, 2, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1})));
    EXPECT_TRUE(near(ts.apply_point({0, 0, 0}), {2, 0, 0}));
    // <scale value="2"/><translate x="1"/>: p -> 2 p + x.
    Transform st = compose({Transform::scale(Vector3f(2)), Transform::translate({1, 0, 0})});
    EXPECT_TRUE(near(st.apply_point({0, 0, 0}), {1, 0, 0}));
    // <rotate z="1" angle="90"/><translate x="1"/>
    Transform rt = compose({Transform::rotate({0, 0, 1}, 90), Transform::translate({1, 0, 0})});
    EXPECT_TRUE(near(rt.apply_point({1, 0, 0}), {1, 1, 0}));

    Transform a = Transform::rotate({0, 1, 1}, 25), b = Transform::translate({3, -1, 2});
    Point3f p(0.5f, -2, 4);
    EXPECT_TRUE(near((a * b).apply_point(p), a.apply_point(b.apply_point(p))));
    EXPECT_TRUE(near((a * b).inverse().matrix(), (a * b).matrix().inverse()));
}

TEST(Transform, InverseRoundTrip) {
    Transform t = compose({Transform::scale({2, 0.5f, 3}), Transform::rotate({1, 2, 3}, 37),
                           Transform::translate({1, -2, 3})});
    EXPECT_TRUE(near(t.matrix() * t.inverse().matrix(), Matrix4::identity(), 1e-12));
    EXPECT_TRUE(near(t.inverse().matrix() * t.matrix(), Matrix4::identity(), 1e-12));
    // The inverse kept by the factories agrees with a general inverse of the matrix.
    EXPECT_TRUE(near(Transform(t.matrix()).inverse().matrix(), t.inverse().matrix(), 1e-12));
    for (Point3f p : {Point3f(0, 0, 0), Point3f(1, 2, 3), Point3f(-5, 0.25f, 100)}) {
        EXPECT_TRUE(near(t.inverse().apply_point(t.apply_point(p)), p, 1e-4f));
        EXPECT_TRUE(near(t.inverse().apply_vector(t.apply_vector(p)), p, 1e-4f));
    }
    EXPECT_EQ(t.inverse().inverse().matrix(), t.matrix());
}

TEST(Transform, NormalsUseInverseTranspose) {
    EXPECT_TRUE(near(Transform::scale({2, 1, 1}).apply_normal({1, 1, 0}), {0.5f, 1, 0}));

    // The plane x + y = 0 under a non-uniform scale then a rotation: normals must stay
    // perpendicular to tangents, which transforming them as vectors would not do.
    Transform t = compose({Transform::scale({3, 1, 1}), Transform::rotate({0, 0, 1}, 30),
                           Transform::translate({1, 2, 3})});
    Normal3f n = normalize(Vector3f(1, 1, 0));
    Vector3f t1(1, -1, 0), t2(0, 0, 1);
    Normal3f tn = t.apply_normal(n);
    EXPECT_NEAR(dot(tn, t.apply_vector(t1)), 0, 1e-5);
    EXPECT_NEAR(dot(tn, t.apply_vector(t2)), 0, 1e-5);
    EXPECT_GT(std::abs(dot(t.apply_vector(n), t.apply_vector(t1))), 0.5f);
}

TEST(Transform, LookAtFollowsMitsuba) {
    EXPECT_TRUE(
        near(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}).matrix(), Matrix4::identity()));
    EXPECT_TRUE(near(Transform::look_at({1, 2, 3}, {1, 2, 4}, {0, 1, 0}).matrix(),
                     Transform::translate({1, 2, 3}).matrix()));
    // Looking down -Z with +Y up puts the camera's +X (its left) on world -X.
    EXPECT_TRUE(near(Transform::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}).matrix(),
                     rows({-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1})));

    // Columns: left = normalize(cross(up, dir)), new_up = cross(dir, left), dir, origin. An up
    // that is not perpendicular to dir is made so.
    Point3f origin(1, 2, 3), target(4, 6, 3);
    Vector3f up(0, 0.3f, 1);
    Transform t = Transform::look_at(origin, target, up);
    Vector3f dir = normalize(target - origin), left = normalize(cross(up, dir));
    EXPECT_TRUE(near(t.column(0), left));
    EXPECT_TRUE(near(t.column(1), cross(dir, left)));
    EXPECT_TRUE(near(t.column(2), dir));
    EXPECT_TRUE(near(t.column(3), origin));
    EXPECT_GT(dot(t.column(1), up), 0);
    EXPECT_TRUE(near(t.inverse().apply_point(target), {0, 0, norm(target - origin)}));

    EXPECT_THROW(Transform::look_at(origin, origin, up), Error);
    EXPECT_THROW(Transform::look_at({0, 0, 0}, {0, 2, 0}, {0, 1, 0}), Error);
}

TEST(Transform, SingularMatrixThrows) {
    Matrix4 flat = rows({1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    EXPECT_THROW(flat.inverse(), Error);
    EXPECT_THROW(Transform{flat}, Error);
    // Rank 3 without a zero row: the second row is twice the first.
    Matrix4 dependent = rows({1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    EXPECT_THROW(dependent.inverse(), Error);
}
