#pragma once

namespace kitchensim::sim {

/// Physics settings a scenario can change.
struct PhysicsConfig {
  double rate_hz = 240.0;  ///< fixed step rate; one Bullet step of 1/rate_hz per Step()
  /// Sequential-impulse iterations per step. 50, not Bullet's 10: a friction grasp of a 0.25 kg
  /// cup crept out of the fingers at 0.55 mm/s with 20 iterations and at most 0.3 mm/s with 50.
  int solver_iterations = 50;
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
