// The task executive on hand-made observations: no simulator, as on a real robot's data.

#include "control/task/task_executive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "common/input_error.h"
#include "control/task/vocabulary.h"

namespace kitchensim::control {
namespace {

const std::filesystem::path kAssets = std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets";

// The shipped case study on the default robot, with the local policy.
struct Shipped {
  std::shared_ptr<const TaskDefinition> definition =
      TaskDefinition::Load(kAssets / "tasks/case_study.yaml", StandardVocabulary());
  std::shared_ptr<const KinematicModel> kinematics = std::make_shared<const KinematicModel>(
      KinematicModel::FromUrdfFile(kAssets / "robots/kitchen_robot.urdf"));
  TaskModel model{definition, kinematics, TaskSpec{}};
  const TaskPolicy& local = *definition->FindPolicy("local");
  int head = definition->resources().IndexOf("head_stereo_camera");
  int palm = definition->resources().IndexOf("palm_camera");

  TaskObservation Observation() const {
    TaskObservation o;
    o.q = kinematics->MidRangePositions();
    o.sightings.resize(definition->resources().size());
    return o;
  }
  TaskExecutive Executive() const { return TaskExecutive(model, local, 1); }
  /// The tcp's position at the observation's joint positions [m, world: the base at the origin].
  Eigen::Vector3d Tcp(const TaskObservation& o) const {
    return kinematics->FramePose(o.q, model.robot().tcp_link).translation();
  }
};

// A camera's sighting of the object at p_WO with the given range position and noise.
ObjectSighting Seen(const Eigen::Vector3d& p_WO, double range_normalized, double noise_m) {
  ObjectSighting s;
  s.link_up = true;
  s.seen = true;
  s.p_WO = p_WO;
  s.estimate.detected = true;
  s.estimate.features.fresh = true;
  s.estimate.features.illumination = 0.6;
  s.estimate.features.noise_m = noise_m;
  s.estimate.features.range_normalized = range_normalized;
  return s;
}

// The can on the counter in front of the robot [m, world].
const Eigen::Vector3d kCan(0.7, 0.0, 0.96);

// The start of an approach: the head stereo camera sees the can well, the gripper is open.
TaskObservation HeadSeesTheCan(const Shipped& s) {
  TaskObservation o = s.Observation();
  o.sightings[s.head] = Seen(kCan, 0.4, 0.001);
  o.gripper_width_m = 0.08;
  return o;
}

TEST(TaskExecutiveTest, TheShippedTaskHasItsPoliciesAndFixedSensorBaselines) {
  const Shipped s;
  EXPECT_EQ(s.definition->policy_names(),
            (std::vector<std::string>{"global", "local", "random", "head-only", "hand-only"}));
  EXPECT_EQ(s.definition->FindPolicy("head-only")->ignored_resources, std::vector<int>{s.palm});
  EXPECT_FALSE(s.definition->FindPolicy("greedy"));
}

// The approach of sec. 5.2 on the decision unit's numbers: localised by stereo, the approach
// starts on the head camera (a = 0.8 beats a palm camera that sees nothing), and switches to
// the palm camera once that one sees the object well (E*a = 1 > 0.8).
TEST(TaskExecutiveTest, TheApproachSwitchesToThePalmCameraWhenItsUtilityIsHigher) {
  const Shipped s;
  TaskExecutive executive = s.Executive();
  TaskObservation o = HeadSeesTheCan(s);
  const double dt = 0.01;
  std::vector<std::string> fired;
  for (int tick = 0; tick < 60; ++tick) {
    o.time_s = tick * dt;
    if (tick == 40) o.sightings[s.palm] = Seen(kCan, 0.5, 0.001);
    const TaskCommand cmd = executive.Tick(o, dt);
    ASSERT_EQ(cmd.q.size(), o.q.size());
    ASSERT_TRUE(cmd.q.allFinite());
    for (const auto& f : executive.fired()) fired.push_back(f.name);
  }
  ASSERT_GE(fired.size(), 2u);
  EXPECT_EQ(fired[0], "located_head");
  EXPECT_EQ(fired[1], "head_to_hand");
  EXPECT_EQ(executive.process_skill(0), "approach_palm_camera");
}

TEST(TaskExecutiveTest, ProfilingTheControllersTimesOneStretchPerTickAndChangesNoCommand) {
  const Shipped s;
  TaskExecutive plain = s.Executive(), profiled = s.Executive();
  double motion_s = 0.0;
  // a clock that advances 1 s at every reading
  double now_s = 0.0;
  profiled.ProfileMotion([&now_s] { return now_s += 1.0; }, &motion_s);
  TaskObservation o = HeadSeesTheCan(s);
  const double dt = 0.01;
  for (int tick = 0; tick < 60; ++tick) {
    o.time_s = tick * dt;
    if (tick == 40) o.sightings[s.palm] = Seen(kCan, 0.5, 0.001);
    const TaskCommand a = plain.Tick(o, dt), b = profiled.Tick(o, dt);
    ASSERT_TRUE(a.q == b.q && a.v == b.v) << "tick " << tick;
    EXPECT_EQ(a.gripper_width_m, b.gripper_width_m) << "tick " << tick;
  }
  // two readings a tick, around the controllers: one second each
  EXPECT_EQ(motion_s, 60.0);
}

// Eq. (6)'s memory factor on the same run: localisation reached its goal (located_head completes
// it) and stays at its maximum 1; the head-camera approach was left before its goal by the switch
// and drops by its abort step 0.1; the palm camera's approach has not ended yet.
TEST(TaskExecutiveTest, ASwitchLowersTheMemoryFactorOfTheSkillItLeaves) {
  const Shipped s;
  TaskExecutive executive = s.Executive();
  TaskObservation o = HeadSeesTheCan(s);
  for (int tick = 0; tick < 60; ++tick) {
    o.time_s = tick * 0.01;
    if (tick == 40) o.sightings[s.palm] = Seen(kCan, 0.5, 0.001);
    executive.Tick(o, 0.01);
  }
  const SkillLibrary& library = s.model.library();
  const std::vector<double> m = executive.memory_factors();
  ASSERT_EQ(executive.process_skill(0), "approach_palm_camera");
  EXPECT_DOUBLE_EQ(m[library.IndexOf("localise_stereo")], 1.0);
  EXPECT_DOUBLE_EQ(m[library.IndexOf("approach_head_stereo")], 0.9);
  EXPECT_DOUBLE_EQ(m[library.IndexOf("approach_palm_camera")], 1.0);
}

// The approach ends within its tolerance of the grasp pose (1 cm); the grasp closes the fingers
// at the grasp pose itself, so that what the approach left does not stay in the hand as an
// offset along the pads. The arm follows its command exactly (q = the command's q); the
// resolved-rate gain of 4/s leaves e^-1.2 = 30 % of the entry's error after 0.3 s, where holding
// the tcp where the approach ended would keep all of it.
TEST(TaskExecutiveTest, TheGraspClosesAtTheTargetsGraspPose) {
  const Shipped s;
  TaskExecutive executive = s.Executive();
  TaskObservation o = HeadSeesTheCan(s);
  const Eigen::Vector3d p_WG = s.model.GraspPose(kCan).translation();
  auto tcp_error_m = [&] { return (s.Tcp(o) - p_WG).norm(); };
  double at_entry_m = -1.0;
  int grasp_ticks = 0;
  for (int tick = 0; tick < 2000 && grasp_ticks < 30; ++tick) {
    o.time_s = tick * 0.01;
    o.q = executive.Tick(o, 0.01).q;
    if (executive.process_skill(0) != "grasp_tactile") continue;
    if (grasp_ticks++ == 0) at_entry_m = tcp_error_m();
  }
  ASSERT_EQ(grasp_ticks, 30) << "the approach did not reach the object";
  EXPECT_GT(at_entry_m, 0.002);
  EXPECT_LT(tcp_error_m(), 0.4 * at_entry_m);
}

// The pads feel the can 5 mm along them from where the grasp believed it (a head camera's
// calibration error): the transport carries the tcp 5 mm the other way, so that the can, not
// the tcp, comes over B (and the put-down lowers it there: the same HeldObjectEstimate::TcpFor).
// The gripper and pads are emulated: the fingers stop on the can when told to close and the
// pads report their centre of pressure (0.3 mm) where the can sits in the hand.
TEST(TaskExecutiveTest, TheCanIsCarriedOverBWhereThePadsFeelItInTheHand) {
  const Eigen::Vector3d along_W = TopDownGraspRotation().col(0);
  std::vector<Eigen::Vector3d> carried_tcp;
  double vision_var = 0.0;  // the target estimate's variance when the fingers closed [m^2]
  for (const double offset_m : {0.0, 0.005}) {
    const Shipped s;
    TaskExecutive executive = s.Executive();
    TaskObservation o = HeadSeesTheCan(s);
    double carrying_s = 0.0;
    for (int tick = 0; tick < 2000 && carrying_s < 4.0; ++tick) {
      o.time_s = tick * 0.01;
      const TaskCommand cmd = executive.Tick(o, 0.01);
      o.q = cmd.q;
      const bool closed = cmd.gripper_width_m < 0.05;
      o.gripper_width_m = closed ? s.model.spec().object_width_m : 0.08;
      o.pad_force_N = o.pad_touch_N = closed ? cmd.gripper_force_N : 0.0;
      o.p_W_pressure.reset();
      if (closed) o.p_W_pressure = s.Tcp(o) + offset_m * along_W;
      o.pressure_accuracy_m = 0.0003;
      if (executive.process_skill(0) == "transport") carrying_s += 0.01;
      if (executive.process_skill(0) == "grasp_tactile") {
        vision_var = executive.belief().target.variance_m2();
      }
    }
    ASSERT_GE(carrying_s, 4.0) << "offset " << offset_m << ": the transport did not begin";
    EXPECT_NEAR(s.Tcp(o).z(), s.model.spec().surface_z_m + s.model.spec().carry_height_m, 1e-3);
    carried_tcp.push_back(s.Tcp(o));
  }
  const Eigen::Vector3d shift = carried_tcp[1] - carried_tcp[0];
  // the can's 5 mm, less the head camera's share in the fusion (its estimate, 0.6 mm here,
  // against the pads' 0.3 mm)
  const double pads_share = vision_var / (vision_var + 0.0003 * 0.0003);
  EXPECT_GT(pads_share, 0.5);
  EXPECT_NEAR(shift.dot(-along_W), 0.005 * pads_share, 0.0003);
  EXPECT_NEAR((shift + shift.dot(-along_W) * along_W).head<2>().norm(), 0.0, 0.0005);
}

// The head camera's estimate is 9 mm off across the pads, more than the open fingers' 7 mm of
// clearance: the finger on the can's side comes down on its rim (ranking family seed
// 17846734347189887901 under head-only, where it was pushed 5 mm through its stop at 370 N).
// Emulated: that finger's pad feels 30 N wherever the tcp is low enough and that far off. The
// approach stops descending while it presses, moves the target 3 mm toward that finger per
// landing, and grasps once the finger is clear.
TEST(TaskExecutiveTest, AFingerThatLandsOnTheObjectsRimStopsTheDescentAndMovesTheTarget) {
  const Shipped s;
  TaskExecutive executive = s.Executive();
  const Eigen::Vector3d seen = kCan + Eigen::Vector3d(0.0, 0.009, 0.0);
  TaskObservation o = HeadSeesTheCan(s);
  o.sightings[s.head] = Seen(seen, 0.4, 0.001);
  const double rim_z = s.model.GraspPose(kCan).translation().z() + 0.03;
  int landings = 0;
  bool was_touching = false, grasped = false;
  double z_at_landing = 0.0, lowest_while_touching = 1e9;
  for (int tick = 0; tick < 2000 && !grasped; ++tick) {
    o.time_s = tick * 0.01;
    o.q = executive.Tick(o, 0.01).q;
    const Eigen::Vector3d tcp = s.Tcp(o);
    // the -y finger's inner face 4 cm beside the tcp, the can's side 3.3 cm beside its axis
    const bool touching = tcp.z() < rim_z && tcp.y() - 0.04 > kCan.y() - 0.033;
    o.pad_touch_N = touching ? 30.0 : 0.0;
    o.p_W_touch.reset();
    if (touching) o.p_W_touch = tcp - Eigen::Vector3d(0.0, 0.04, 0.0);
    if (touching && !was_touching) {
      ++landings;
      z_at_landing = tcp.z();
    }
    if (touching) lowest_while_touching = std::min(lowest_while_touching, tcp.z());
    was_touching = touching;
    grasped = executive.process_skill(0) == "grasp_tactile";
  }
  ASSERT_TRUE(grasped) << "the approach did not reach the can";
  EXPECT_GE(landings, 1);
  // the tcp comes to a stop within a tick or two of the landing (its speed, 1 to 5 cm/s here)
  EXPECT_GT(lowest_while_touching, z_at_landing - 0.002);
  // 3 mm per landing, toward the finger: the target within the clearance of the can
  const double target_y = executive.belief().target.p_W().y();
  EXPECT_NEAR(target_y, seen.y() - 0.003 * landings, 1e-9);
  EXPECT_LT(target_y - kCan.y(), 0.007);
}

// An approach that lands the open finger on the object: the knock is the robot's own (ranking
// family seed 13594435550401395188, where it started a 9 s search and the task ran out of time).
// The pad feels it only at the tick after the sound's onset; heard 60 ms later from the hand's
// direction, the sound is taken for the robot's own contact. Without the pad's touch it is a
// sound, and the listener takes it up.
TEST(TaskExecutiveTest, ASoundWhenAnOpenFingerTouchesIsTheRobotsOwn) {
  for (const bool touched : {true, false}) {
    const Shipped s;
    TaskExecutive executive = s.Executive();
    TaskObservation o = HeadSeesTheCan(s);
    std::vector<std::string> fired;
    const double onset_s = 1.003;
    Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();
    for (int tick = 0; tick < 120; ++tick) {
      o.time_s = tick * 0.01;
      o.pad_touch_N = touched && o.time_s > onset_s ? 200.0 : 0.0;
      o.sounds.clear();
      if (tick == 106) {
        HeardSound sound;
        sound.id = 1;
        sound.time_s = onset_s;
        sound.sound_class = "impact";
        sound.confidence = 1.0;
        sound.peak_sharpness = 1.0;
        sound.p_WM = Eigen::Vector3d(0.1, 0.0, 1.5);
        sound.u_W = (p_WE - sound.p_WM).normalized();
        o.sounds.push_back(sound);
      }
      const TaskCommand cmd = executive.Tick(o, 0.01);
      if (o.time_s <= onset_s) {
        p_WE = s.Tcp(o);
      }
      o.q = cmd.q;
      for (const auto& f : executive.fired()) fired.push_back(f.name);
    }
    ASSERT_EQ(executive.process_skill(0).rfind("approach_", 0), 0u) << executive.process_skill(0);
    EXPECT_EQ(std::count(fired.begin(), fired.end(), "sound_heard"), touched ? 0 : 1)
        << "touched " << touched;
  }
}

// A camera that saw the object and has missed it for three frames since, its link up.
ObjectSighting LostSighting(double last_range_normalized, bool expected_in_view) {
  ObjectSighting sighting;
  sighting.link_up = true;
  sighting.seen = true;
  sighting.missed_frames = 3;
  sighting.last_range_normalized = last_range_normalized;
  sighting.expected_in_view = expected_in_view;
  return sighting;
}

// An object lost below the camera's near range is too close to see, not occluded; lost in the
// middle of the range, it is occluded.
TEST(OcclusionEvidenceTest, NeedsTheObjectLostInsideTheWorkingRange) {
  for (const double last_range : {-0.3, 0.5}) {
    EXPECT_EQ(OcclusionEvidence(LostSighting(last_range, true), 2), last_range > 0) << last_range;
  }
}

// A camera that points elsewhere (the head turned to a sound) has not lost the object to an
// occluder: no corrective move for it. One missed frame is not yet evidence (with 2 required).
TEST(OcclusionEvidenceTest, NeedsTheCameraPointingAtTheObjectForEnoughFrames) {
  for (const bool in_view : {false, true}) {
    EXPECT_EQ(OcclusionEvidence(LostSighting(0.5, in_view), 2), in_view) << in_view;
  }
  ObjectSighting once = LostSighting(0.5, true);
  once.missed_frames = 1;
  EXPECT_FALSE(OcclusionEvidence(once, 2));
  EXPECT_TRUE(OcclusionEvidence(once, 1));
}

// The stereo camera up but never seeing the object where the task says it stands: touch is the
// better way to find it (E*a of a camera that sees nothing is 0 against touch's 0.58) once the
// switch's dwell time (0.5 s, the camera's first measurements) has passed, and not before.
TEST(TaskExecutiveTest, AnObjectTheStereoCameraCannotFindIsSearchedByTouch) {
  const Shipped s;
  TaskExecutive executive = s.Executive();
  TaskObservation o = s.Observation();
  o.sightings[s.head].link_up = true;
  o.gripper_width_m = 0.08;
  const double dt = 0.01;
  double switched_s = -1.0;
  for (int tick = 0; tick < 250 && switched_s < 0.0; ++tick) {
    o.time_s = tick * dt;
    executive.Tick(o, dt);
    for (const auto& f : executive.fired()) {
      if (f.name == "stereo_to_touch") switched_s = o.time_s;
    }
  }
  EXPECT_NEAR(switched_s, 0.5, 2.0 * dt);
  EXPECT_EQ(executive.process_skill(0), "localise_touch");
}

// Audio-visual consistency (sec. 5.2) on the sighting of a fallen object: the head has turned to
// an impact heard from F, and the stereo camera, which sees the task's can at A in every other
// frame, sees an object at F in n frames in a row. One or two frames are what an occluder
// sliding over the can makes of it (episode 56 of the ranking sweep: one frame 6 cm off the
// can fired T2 on the task's own can); three frames in one place are a fallen object.
TEST(TaskExecutiveTest, AFallIsConfirmedOnlyByASightingThatHoldsForThreeFrames) {
  const Shipped s;
  const Eigen::Vector3d p_WA(0.72, 0.08, 0.96), p_WF(0.85, 0.35, 0.95), p_WM(0.1, 0.0, 1.4);
  for (const int n : {1, 2, 3}) {
    TaskExecutive executive = s.Executive();
    TaskObservation o = s.Observation();
    o.gripper_width_m = 0.08;
    const double dt = 0.01;
    double search_s = -1.0;
    std::vector<std::string> after_search;
    for (int tick = 0; tick < 1000; ++tick) {
      o.time_s = tick * dt;
      // the stereo pair's newest frame (10 Hz): F in the n frames from 1.2 s into the search
      const int frame = tick / 10;
      const double frame_s = 0.1 * frame;
      const bool at_f = search_s >= 0 && frame_s >= search_s + 1.2 - 1e-9 &&
                        frame_s < search_s + 1.2 + 0.1 * n - 1e-9;
      o.sightings[s.head] = Seen(at_f ? p_WF : p_WA, 0.4, 0.001);
      o.sightings[s.head].last_detection_s = frame_s;
      o.sounds.clear();
      if (tick == 50) {
        HeardSound impact;
        impact.time_s = 0.3;
        impact.sound_class = "impact";
        impact.confidence = 1.0;
        impact.u_W = (p_WF - p_WM).normalized();
        impact.p_WM = p_WM;
        impact.snr_db = 40.0;
        impact.peak_sharpness = 0.8;
        o.sounds.push_back(impact);
      }
      executive.Tick(o, dt);
      for (const auto& f : executive.fired()) {
        if (f.to == "search" && search_s < 0) search_s = o.time_s;
        if (f.from == "search") after_search.push_back(f.name);
      }
      if (!after_search.empty()) break;
    }
    ASSERT_GE(search_s, 0.0) << n << " frames: the impact started no search";
    ASSERT_FALSE(after_search.empty()) << n;
    if (n < 3) {
      EXPECT_EQ(after_search.front(), "T3_nothing_found") << n << " frames";
    } else {
      EXPECT_EQ(after_search.front(), "T2_other_object_fell") << n << " frames";
    }
  }
}

}  // namespace
}  // namespace kitchensim::control
