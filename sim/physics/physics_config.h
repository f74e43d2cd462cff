#pragma once

namespace kitchensim::sim {

/// Physics settings a scenario can change.
struct PhysicsConfig {
  double rate_hz = 240.0;  ///< fixed step rate; one Bullet step of 1/rate_hz per Step()
  /// Sequential-impulse iterations per step. 50, not Bullet's 10: a friction grasp of a 0.25 kg
  /// cup crept out of the fingers at 0.55 mm/s with 20 iterations and at most 0.3 mm/s with 50.
  int solver_iterations = 50;
  /// Iterations of a step in which no dynamic body touches the robot (the arm moving free, props
  /// resting, sliding or falling): what needs 50 is a friction grasp, and a body held or pushed
  /// by the robot is in contact with it. At most solver_iterations. 20, not 10: the joint motors
  /// are solved by the same iterations, and with 10 the arm reached the cup off by enough to
  /// place it 1 to 2 mm further from B (01_pick_and_place 4 mm against 3 with 50, default 6
  /// against 4); with 20 both placed it 2 mm from B.
  int free_solver_iterations = 20;
  /// An impact is reported when a body pair's summed normal impulse in one step exceeds this
  /// [N s] and either the pair was not in contact the step before or its impulse rose by more
  /// than `impact_rise_factor`. The default is ten times the resting impulse of a 0.25 kg cup
  /// at 240 Hz (m g dt = 0.01 N s), so resting and sliding contact stay silent.
  double impact_threshold_Ns = 0.01;
  double impact_rise_factor = 4.0;
  /// ... and the surfaces approached at least this fast [m/s]: a prop settling onto its
  /// support at load, or a resting contact re-forming, makes no sound.
  double impact_min_speed_mps = 0.05;
  /// After an impact, the same pair reports no new one for this long [s]: a single physical
  /// impact often spreads over two or three solver steps.
  double impact_refractory_s = 0.02;
  /// Collision margin of convex shapes [m]; Bullet's default (0.04 m) rounds a mug away.
  double collision_margin_m = 0.002;
  /// Continuous collision detection for dynamic bodies (see PhysicsWorld): off only to show in
  /// a test what it prevents.
  bool ccd = true;
};

}  // namespace kitchensim::sim
