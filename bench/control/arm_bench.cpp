// Inverse kinematics solve time for the default kitchen robot (base -> tcp) and the KUKA iiwa
// (base -> link 7), against a floor measured in the same run: one evaluation of the pose and the
// Jacobian of the same chain, the work of a single solver iteration without the linear algebra.
// The ratio is therefore "iterations' worth of kinematics" per solve. Targets are 100 poses from
// forward kinematics of random in-limit configurations (fixed seed), solved from the joints'
// mid-range in turn. Reported: medians over repetitions.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench/common/ratio_reporter.h"
#include "common/random.h"
#include "control/arm/inverse_kinematics.h"

namespace kitchensim::control {
namespace {

struct Problem {
  KinematicModel model;
  int tip;
  std::vector<Eigen::Isometry3d> targets;
  std::vector<Eigen::VectorXd> configurations;

  Problem(const std::string& urdf, const std::string& tip_name)
      : model(KinematicModel::FromUrdfFile(urdf)), tip(model.LinkIndex(tip_name)) {
    RandomStream random(61);
    const KinematicChain chain = model.Chain(0, tip);
    for (int k = 0; k < 100; ++k) {
      Eigen::VectorXd q = model.MidRangePositions();
      for (int i : chain.position_indices) {
        q[i] = random.Uniform(model.lower_limits()[i], model.upper_limits()[i]);
      }
      configurations.push_back(q);
      targets.push_back(model.FramePose(q, tip));
    }
  }
};

const Problem& DefaultRobot() {
  static const Problem problem(
      std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/kitchen_robot.urdf", "tcp");
  return problem;
}
const Problem& Iiwa() {
  static const Problem problem(
      std::string(KITCHENSIM_SHARED_DIR) + "/data/robots/kuka_iiwa/model.urdf", "lbr_iiwa_link_7");
  return problem;
}

void SolveAll(benchmark::State& state, const Problem& problem) {
  const InverseKinematics ik(problem.model, 0, problem.tip);
  const Eigen::VectorXd seed = problem.model.MidRangePositions();
  std::size_t k = 0;
  int failures = 0;
  for (auto _ : state) {
    IkResult result = ik.Solve(problem.targets[k], seed);
    failures += result.converged ? 0 : 1;
    benchmark::DoNotOptimize(result);
    k = (k + 1) % problem.targets.size();
  }
  if (failures > 0) state.SkipWithError("a reachable pose was not reached");
}

void Floor(benchmark::State& state, const Problem& problem) {
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = problem.configurations[k];
    Eigen::Isometry3d X = problem.model.RelativePose(q, 0, problem.tip);
    Jacobian J = problem.model.RelativeJacobian(q, 0, problem.tip);
    benchmark::DoNotOptimize(X);
    benchmark::DoNotOptimize(J);
    k = (k + 1) % problem.configurations.size();
  }
}

void BM_IkDefaultRobot(benchmark::State& state) { SolveAll(state, DefaultRobot()); }
void BM_FloorDefaultRobot(benchmark::State& state) { Floor(state, DefaultRobot()); }
void BM_IkIiwa(benchmark::State& state) { SolveAll(state, Iiwa()); }
void BM_FloorIiwa(benchmark::State& state) { Floor(state, Iiwa()); }
BENCHMARK(BM_IkDefaultRobot)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FloorDefaultRobot)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IkIiwa)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FloorIiwa)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kitchensim::control

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv,
      [](const kitchensim::bench::MedianReporter& reporter) {
        for (const char* robot : {"DefaultRobot", "Iiwa"}) {
          const double ik = reporter.Median(std::string("BM_Ik") + robot);
          const double floor = reporter.Median(std::string("BM_Floor") + robot);
          if (ik > 0 && floor > 0) {
            std::printf("%s: IK solve median %.1f us = %.1fx the pose+Jacobian floor (%.2f us)\n",
                        robot, ik, ik / floor, floor);
          }
        }
      },
      9);
}
