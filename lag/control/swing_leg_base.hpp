// The pelvis a flying leg's IK works from after a push along the heading (forwards or back).
//
// The leg IK places a foot relative to the pelvis it is given. From the plan's pelvis, the
// flying foot goes where the plan puts it relative to the body, wherever the body really is.
// After a forward push the body is ahead of its plan and tipped forward, and that brings the
// flying foot down early: on the 10 N·s forward push it touched the ground 0.19 s before its
// time, short of the landing the stepping had moved, bounced and landed again 0.3 s later
// with 1200 N. From the pelvis where the estimator puts it, the foot is placed in
// the world: it keeps its height above the ground and reaches the moved landing on time.
// Pushed backwards, the body tips back, and from the plan's pelvis the foot came down toe up
// and landed on its heel (10 N·s: 0 mm of ZMP margin at the landing); placed so, it lands flat.
//
// Only the sagittal part of the estimate's departure from the plan is taken: its shift along
// the heading and its pitch about the sideways axis, together (the body's rigid motion about
// the stance foot; alone, the pitch left the 10 N·s push at 1.14 x nominal hip pitch torque,
// the horizontal shift at 5.0 mm of ZMP margin). Sideways, a foot that comes down early as
// the body tips towards it is what catches the body: with the whole pose, the 5 N·s push to
// the right on the 5° ramp met 1.33 x nominal ankle roll (0.97 x with the sagittal part).
#pragma once

#include <Eigen/Geometry>

namespace lag {

// The plan's pelvis X_W_plan moved `share` (0 … 1) of the way towards the sagittal part of
// the estimated pelvis X_W_estimate, for a walk heading `heading` [rad] (about world z).
Eigen::Isometry3d sagittalSwingBase(const Eigen::Isometry3d& X_W_plan,
                                    const Eigen::Isometry3d& X_W_estimate, double heading,
                                    double share);

// The lateral part as well, for a flying foot that a push drives outwards, towards its own
// side, in the step the push comes: X_W_base (sagittalSwingBase's) moved `share` of the way by
// the estimate's roll about the heading and its sideways offset from the plan's pelvis. Pushed
// that way, the body rolls over the flying foot and the plan's pelvis brings the foot down
// early and short of the landing the stepping moved out (10 N·s from the left on
// push_lateral's walk: 0.18 s early, 2.3 cm inside); placed in the world, it lands there.
Eigen::Isometry3d lateralSwingBase(const Eigen::Isometry3d& X_W_base,
                                   const Eigen::Isometry3d& X_W_plan,
                                   const Eigen::Isometry3d& X_W_estimate, double heading,
                                   double share);

}  // namespace lag
