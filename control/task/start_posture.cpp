#include "control/task/start_posture.h"

#include "common/random.h"
#include "control/arm/inverse_kinematics.h"

namespace kitchensim::control {

Eigen::VectorXd StartPosture(const TaskModel& model, const Eigen::Isometry3d& X_WB,
                             const Eigen::Vector3d& p_WE, std::uint64_t seed) {
  const KinematicModel& kinematics = model.kinematics();
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  X_WE.linear() = TopDownGraspRotation();
  X_WE.translation() = p_WE;
  IkOptions ik_options;
  ik_options.seed = seed;
  const InverseKinematics ik(kinematics, 0, model.robot().tcp_link, ik_options);
  const int low_link = model.robot().posture_link;
  RandomStream seeds(DeriveSeed(seed, "start_posture"));
  Eigen::VectorXd q_start = kinematics.MidRangePositions();
  double lowest_z = 1e300;
  for (int attempt = 0; attempt < model.robot_names().start_ik_seeds; ++attempt) {
    Eigen::VectorXd q_seed = kinematics.MidRangePositions();
    if (attempt > 0) {
      for (int i = 0; i < q_seed.size(); ++i) {
        const double lo = kinematics.lower_limits()[i], hi = kinematics.upper_limits()[i];
        q_seed[i] = seeds.Uniform(0.75 * lo + 0.25 * hi, 0.25 * lo + 0.75 * hi);
      }
    }
    const IkResult r = ik.Solve(X_WB.inverse() * X_WE, q_seed);
    if (!r.converged) continue;
    bool margin = true;
    for (int i : ik.chain().position_indices) {
      margin = margin && r.q[i] > kinematics.lower_limits()[i] + 0.5 &&
               r.q[i] < kinematics.upper_limits()[i] - 0.5;
    }
    if (!margin) continue;
    const double z = kinematics.FramePose(r.q, low_link).translation().z();
    if (z < lowest_z) {
      lowest_z = z;
      q_start = r.q;
    }
  }
  return q_start;
}

}  // namespace kitchensim::control
