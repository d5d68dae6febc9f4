#pragma once
// Umbrella header for the orientation maths library. Conventions: fusion/quaternion.hpp (top).
// Each header also compiles on its own; include only what you use in firmware code.

#include "fusion/angles.hpp"     // degrees <-> radians, wrap_pi, lerp_angle
#include "fusion/axis_angle.hpp" // axis-angle, rotation vector, exp, log, power, angular_distance
#include "fusion/bezier.hpp"     // de Casteljau Bezier in R3 and on S3, poses
#include "fusion/euler.hpp"      // 12 sequences, intrinsic/extrinsic, gimbal-lock flag
#include "fusion/interpolation.hpp" // lerp, nlerp, slerp
#include "fusion/matrix3.hpp"       // Mat3, to_matrix, from_matrix (Shepperd)
#include "fusion/quaternion.hpp"    // Quaternion (Hamilton, scalar first), rotate
#include "fusion/squad.hpp"         // squad, KeyframeSpline
#include "fusion/vector3.hpp"       // Vec3
