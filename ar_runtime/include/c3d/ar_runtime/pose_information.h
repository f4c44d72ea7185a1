#pragma once
// How well a rig's corners pin its pose: the Fisher information of the pose
// under the detector's corner noise model (weighted_pose_refinement.h: the
// covariance of a corner is sigma^2 W^-1, W = L1 n1 n1^T + L2 n2 n2^T), and the
// fit's weighted residual, from which sigma^2 is measured. The motion-model
// filter takes its measurement noise from these, not from a tuned constant.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/weighted_pose_refinement.h"

namespace c3d::ar {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct PoseInformation {
  /// J^T W J for the parameters (dp, dtheta): dp moves the object's origin
  /// (metres, camera frame), dtheta turns the object about its origin (a
  /// rotation vector in the camera frame, left: R <- exp(dtheta) R). Per unit
  /// sigma^2: the pose's covariance is sigma^2 * information^-1.
  Matrix6d information = Matrix6d::Zero();
  /// sum r^T W r over the corners at the pose (pixels^3: W is in pixels) and
  /// its degrees of freedom, 2 * corners - 6: chi2 / dof estimates sigma^2.
  double chi2 = 0;
  int dof = 0;
};

PoseInformation pose_information(const WeightedCorners& corners, const CameraModel& camera,
                                 const Eigen::Isometry3d& camera_from_object);

/// A covariance over (dp, dtheta) of camera_from_object carried to the
/// object's pose in the world, world_from_camera * camera_from_object, the
/// camera's pose taken as exact: both blocks turn by world_from_camera's rotation.
Matrix6d world_covariance_of_object(const Matrix6d& camera_covariance, const Eigen::Isometry3d& world_from_camera);

/// The object's world pose covariance with the camera's own pose uncertainty
/// added: `camera_pose_covariance` over the camera's position and rotation in
/// the world (left perturbations, as covariance_of_inverse gives them), the
/// two errors independent (different tags). A camera turned by dphi moves the
/// object by dphi x (p - c), so the position block gains the lever arm:
/// dp = dc - [p - c]x dphi, dtheta = dphi.
Matrix6d world_covariance_of_object(const Matrix6d& camera_covariance, const Eigen::Isometry3d& world_from_camera,
                                    const Matrix6d& camera_pose_covariance, const Eigen::Isometry3d& camera_from_object);

/// The same covariance carried to the camera's pose in the object's frame,
/// (camera_from_object)^-1: the position of the camera and its rotation,
/// each a left perturbation in the object's frame.
Matrix6d covariance_of_inverse(const Matrix6d& camera_covariance, const Eigen::Isometry3d& camera_from_object);

}  // namespace c3d::ar
