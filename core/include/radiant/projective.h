// Field of view of projective cameras (`perspective`, `thinlens`) and of the `projector`
// emitter, read as Mitsuba 3 reads it: fov along fov_axis, or a 35 mm equivalent focal_length
// measured along the diagonal.
#pragma once

#include "radiant/properties.h"
#include "radiant/transform.h"

#include <cmath>
#include <string>
#include <string_view>

namespace radiant {

/// Half-extents of the image on the plane z = 1 of camera space, for a w x h film.
struct FovTangents {
    float x = 0, y = 0;
};

/// A field of view as a scene gives it: the tangent of half the angle and the axis it is
/// measured along, which makes the tangents of any film's aspect.
struct FieldOfView {
    float tan_half = 0;
    /// "x", "y", "diagonal", "smaller" or "larger".
    std::string axis = "x";
    /// The half-extents for a w x h film.
    FovTangents tangents(float w, float h) const {
        std::string_view along = axis;
        if (along == "smaller")
            along = w <= h ? "x" : "y";
        else if (along == "larger")
            along = w >= h ? "x" : "y";
        FovTangents r;
        if (along == "x") {
            r.x = tan_half, r.y = tan_half * h / w;
        } else if (along == "y") {
            r.y = tan_half, r.x = tan_half * w / h;
        } else {
            float d = std::sqrt(w * w + h * h);
            r.x = tan_half * w / d, r.y = tan_half * h / d;
        }
        return r;
    }
};

inline FieldOfView read_field_of_view(const Properties &props) {
    FieldOfView fov;
    fov.axis = props.get_string("fov_axis", "x");
    float degrees_fov;
    if (props.has("fov")) {
        if (props.has("focal_length"))
            throw props.error("focal_length", "give either fov or focal_length, not both");
        degrees_fov = props.get_float("fov");
    } else {
        // 35 mm film equivalent, measured along the diagonal as Mitsuba does.
        std::string fl = props.get_string("focal_length", "50mm");
        float f = std::strtof(fl.c_str(), nullptr);
        if (!(f > 0)) throw props.error("focal_length", "focal_length must be like '50mm'");
        degrees_fov = degrees(2 * std::atan(std::sqrt(36.f * 36.f + 24.f * 24.f) / (2 * f)));
        fov.axis = "diagonal";
    }
    if (!(degrees_fov > 0 && degrees_fov < 180))
        throw props.error("fov", "fov must be in (0, 180) degrees");
    if (fov.axis != "x" && fov.axis != "y" && fov.axis != "diagonal" && fov.axis != "smaller" &&
        fov.axis != "larger")
        throw props.error("fov_axis", fmt::format("fov_axis '{}' is not one of x, y, diagonal, "
                                                  "smaller, larger",
                                                  fov.axis));
    fov.tan_half = std::tan(radians(degrees_fov) / 2);
    return fov;
}

inline FovTangents read_fov(const Properties &props, float w, float h) {
    return read_field_of_view(props).tangents(w, h);
}

/// Refuses a to_world that scales or shears (a reflection is fine), as Mitsuba's perspective
/// and thinlens cameras do: their ray and importance formulas assume a rigid camera frame.
inline void require_rigid(const Properties &props, const Transform &to_world) {
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j)
            if (std::abs(dot(to_world.column(i), to_world.column(j)) - (i == j)) > 1e-3f)
                throw props.error("to_world", "the camera's to_world must not scale or shear "
                                              "(as in Mitsuba)");
}

/// Importance weight of a projective camera for a scene point at distance `dist` from the
/// lens point, seen at `cos_theta` from the optical axis: 1 / (image area on the plane z = 1
/// * cos^3 * dist^2), which makes the light tracer's pixel sums match camera rays of weight 1.
inline float projective_importance(FovTangents tan, float cos_theta, float dist) {
    return 1 / (4 * tan.x * tan.y * cos_theta * cos_theta * cos_theta * dist * dist);
}

} // namespace radiant
