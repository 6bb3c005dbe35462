// A deliberate error built only into the test plugins ply_tangent90, sphere_tangent90,
// cylinder_tangent90 and disk_tangent90 (RADIANT_TEST_ROTATE_TANGENT): the tangent frame turned by
// 90 degrees about the normal, which the reference tests of scenes that depend on the frame must
// reject.
#pragma once

#include "radiant/interaction.h"

namespace radiant {

/// Turns `si`'s frame by 90 degrees about its normal (dp/du -> dp/dv, dp/dv -> -dp/du) and
/// expresses the direction back along `ray` in it.
inline void rotate_tangent_90(SurfaceInteraction &si, const Ray &ray) {
    const Vector3f dp_du = si.dp_du;
    si.dp_du = si.dp_dv, si.dp_dv = -dp_du;
    si.sh_frame = Frame(si.sh_frame.t, -si.sh_frame.s, si.sh_frame.n);
    si.wi = si.to_local(-ray.d);
}

} // namespace radiant
