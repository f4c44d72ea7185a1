#include "c3d/ar_runtime/pose_information.h"

#include "camera_projector.h"

namespace c3d::ar {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

PoseInformation pose_information(const WeightedCorners& c, const CameraModel& camera,
                                 const Eigen::Isometry3d& camera_from_object) {
  const CameraProjector projector(camera);
  const Eigen::Matrix3d R = camera_from_object.linear();
  const Eigen::Vector3d t = camera_from_object.translation();
  PoseInformation out;
  for (std::size_t i = 0; i < c.object.size(); ++i) {
    const Eigen::Vector3d RX = R * Eigen::Vector3d(c.object[i].x, c.object[i].y, c.object[i].z);
    Eigen::Matrix<double, 2, 3> Jp;
    const Eigen::Vector2d r = projector.project(RX + t, &Jp) - Eigen::Vector2d(c.image[i].x, c.image[i].y);
    // P = exp(dtheta) R X + t + dp: dP/ddp = I, dP/ddtheta = -[R X]x.
    Eigen::Matrix<double, 2, 6> J;
    J.leftCols<3>() = Jp;
    J.rightCols<3>() = -Jp * skew(RX);
    Eigen::Matrix2d W;
    W << c.information[i](0, 0), c.information[i](0, 1), c.information[i](1, 0), c.information[i](1, 1);
    out.information.noalias() += J.transpose() * W * J;
    out.chi2 += r.dot(W * r);
  }
  out.dof = 2 * static_cast<int>(c.object.size()) - 6;
  return out;
}

Matrix6d world_covariance_of_object(const Matrix6d& camera_covariance, const Eigen::Isometry3d& world_from_camera) {
  Matrix6d G = Matrix6d::Zero();
  G.topLeftCorner<3, 3>() = world_from_camera.linear();
  G.bottomRightCorner<3, 3>() = world_from_camera.linear();
  return G * camera_covariance * G.transpose();
}

Matrix6d world_covariance_of_object(const Matrix6d& camera_covariance, const Eigen::Isometry3d& world_from_camera,
                                    const Matrix6d& camera_pose_covariance, const Eigen::Isometry3d& camera_from_object) {
  const Eigen::Vector3d lever = world_from_camera.linear() * camera_from_object.translation();
  Matrix6d G = Matrix6d::Identity();
  G.topRightCorner<3, 3>() = -skew(lever);
  return world_covariance_of_object(camera_covariance, world_from_camera) + G * camera_pose_covariance * G.transpose();
}

Matrix6d covariance_of_inverse(const Matrix6d& camera_covariance, const Eigen::Isometry3d& camera_from_object) {
  // c = -R'^T t' with R' = exp(dtheta) R, t' = t + dp: to first order
  // dc = -R^T (dp + [t]x dtheta), and R'^T = exp(-R^T dtheta) R^T.
  const Eigen::Matrix3d Rt = camera_from_object.linear().transpose();
  Matrix6d G = Matrix6d::Zero();
  G.topLeftCorner<3, 3>() = -Rt;
  G.topRightCorner<3, 3>() = -Rt * skew(camera_from_object.translation());
  G.bottomRightCorner<3, 3>() = -Rt;
  return G * camera_covariance * G.transpose();
}

}  // namespace c3d::ar
