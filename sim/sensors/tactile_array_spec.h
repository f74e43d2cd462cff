#pragma once

namespace kitchensim::sim {

/// A finger pad's tactile array: a grid of taxels (pressure cells) under an elastomer skin, the
/// kind of sensor that reports where on the pad an object presses (for example 3.4 mm taxels,
/// as Weiss Robotics' DSA 9205 arrays have). The grid lies in the pad frame's x-y plane, centred
/// on its origin; the pad's normal is its z axis.
struct TactileArraySpec {
  int columns = 5;          ///< taxels along the pad frame's x axis
  int rows = 8;             ///< ... along its y axis
  double pitch_m = 0.0034;  ///< taxel spacing [m]
  /// 1-sigma radius over which the elastomer spreads a point load onto the taxels under it [m]
  double spread_m = 0.001;
  double noise_N = 0.01;     ///< 1-sigma noise of one taxel's force [N]
  double min_force_N = 0.5;  ///< the array reports a centre of pressure from this total on [N]
  /// 1-sigma error of the centre of pressure as a grasp's contact line [m]: the interpolation
  /// between taxels and their noise (0.13 mm RMS for a line anywhere within 4 mm of the pad's
  /// middle, TactileArrayTest) and where the contact falls on a real grasp (up to 0.32 mm for a
  /// cup held 4 mm off its axis, GraspTest.ThePadsFeelWhereTheCupSitsInTheHand)
  double accuracy_m = 0.0003;
};

}  // namespace kitchensim::sim
