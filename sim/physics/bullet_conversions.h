#pragma once

// The one place where Bullet and Eigen types meet. Include only from sim/ .cpp files.

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace kitchensim::sim {

inline btVector3 ToBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btMatrix3x3 ToBullet(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}

inline Eigen::Matrix3d ToEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = m[r][c];
  }
  return R;
}

inline btTransform ToBullet(const Eigen::Isometry3d& X) {
  return btTransform(ToBullet(Eigen::Matrix3d(X.linear())),
                     ToBullet(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ToEigen(t.getBasis());
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

inline btQuaternion ToBullet(const Eigen::Quaterniond& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

}  // namespace kitchensim::sim
