#include "agent/motion/keyframe_player.h"

#include "robots/model/robot_model.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <fstream>

namespace agent {
using adultsim::test::ScratchDir;

namespace {

class KeyframePlayerTest : public ::testing::Test {
 protected:
  KeyframePlayerTest() : layout(JointLayout::nimbro_op2x()) {}
  int index(JointId id) const { return layout.index(id); }
  JointLayout layout;
};

Motion two_keyframes(const std::string& interpolation) {
  Motion m;
  m.name = "test";
  m.interpolation = interpolation;
  Keyframe a;
  a.duration_s = 1.0;
  a.stiffness = 0.5;
  a.joints = {{"l_knee_pitch", 1.0}, {"r_knee_pitch", 0.5}};
  a.joint_stiffness = {{"r_knee_pitch", 0.9}};
  Keyframe b;
  b.duration_s = 0.5;
  b.stiffness = 0.2;
  b.joints = {{"l_knee_pitch", 0.0}};
  m.keyframes = {a, b};
  return m;
}

TEST_F(KeyframePlayerTest, InterpolatesBetweenKeyframes) {
  KeyframePlayer player(layout);
  std::vector<double> start(layout.size(), 0.0);
  start[index(JointId::head_pitch)] = 0.3;
  player.start(two_keyframes("linear"), start);
  robots::JointRequest r;
  const int lk = index(JointId::l_knee_pitch), rk = index(JointId::r_knee_pitch), head = index(JointId::head_pitch);
  player.sample(0, &r);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 0.0);
  EXPECT_DOUBLE_EQ(r.position_rad[head], 0.3);
  player.sample(250'000, &r);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 0.25);
  EXPECT_DOUBLE_EQ(r.position_rad[rk], 0.125);
  EXPECT_DOUBLE_EQ(r.stiffness[lk], 0.5);
  EXPECT_DOUBLE_EQ(r.stiffness[rk], 0.9);
  player.sample(1'000'000, &r);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 1.0);
  player.sample(1'250'000, &r);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 0.5);
  EXPECT_DOUBLE_EQ(r.position_rad[rk], 0.5);  // holds: not in the second keyframe
  EXPECT_DOUBLE_EQ(r.stiffness[lk], 0.2);
  EXPECT_DOUBLE_EQ(r.position_rad[head], 0.3);  // never named: holds the start
  player.sample(9'000'000, &r);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 0.0);
}

TEST_F(KeyframePlayerTest, SmoothstepStartsAndEndsEachKeyframeAtRest) {
  KeyframePlayer player(layout);
  player.start(two_keyframes("smoothstep"), std::vector<double>(layout.size(), 0.0));
  robots::JointRequest a, b;
  const int lk = index(JointId::l_knee_pitch);
  player.sample(500'000, &a);
  EXPECT_DOUBLE_EQ(a.position_rad[lk], 0.5);
  player.sample(250'000, &a);
  EXPECT_DOUBLE_EQ(a.position_rad[lk], 0.15625);  // 3 s^2 - 2 s^3 at s = 1/4
  // velocity near each keyframe time vanishes, and there is no jump across it
  player.sample(999'000, &a);
  player.sample(1'001'000, &b);
  EXPECT_LT(std::abs(b.position_rad[lk] - a.position_rad[lk]), 1e-4);
}

TEST_F(KeyframePlayerTest, UpdateAdvancesInIntegerTimeAndFinishes) {
  KeyframePlayer player(layout);
  EXPECT_FALSE(player.active());
  player.start(two_keyframes("linear"), std::vector<double>(layout.size(), 0.0));
  robots::JointRequest r;
  for (int i = 0; i < 149; ++i) player.update(10'000, {}, &r);
  EXPECT_FALSE(player.finished());
  player.update(10'000, {}, &r);
  EXPECT_TRUE(player.finished());
  EXPECT_EQ(player.elapsed_us(), 1'500'000);
  EXPECT_DOUBLE_EQ(r.position_rad[index(JointId::l_knee_pitch)], 0.0);
}

KeyframeSense pitched(double pitch_rad) {
  KeyframeSense sense;
  sense.valid = true;
  sense.pitch_rad = pitch_rad;
  return sense;
}

TEST_F(KeyframePlayerTest, AWaitHoldsThePoseUntilTheSensedPitchIsInRange) {
  Motion m = two_keyframes("linear");
  m.keyframes[0].wait.pitch_min_rad = -0.2;
  m.keyframes[0].wait.pitch_max_rad = 0.2;
  m.keyframes[0].wait.timeout_s = 2.0;
  KeyframePlayer player(layout);
  player.start(m, std::vector<double>(layout.size(), 0.0));
  robots::JointRequest r;
  const int lk = index(JointId::l_knee_pitch);
  for (int i = 0; i < 150; ++i) player.update(10'000, pitched(1.5), &r);  // the move, then 0.5 s of waiting
  EXPECT_FALSE(player.finished());
  EXPECT_EQ(player.keyframe_index(), 0u);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 1.0);  // holds the first keyframe's pose
  player.update(10'000, pitched(0.1), &r);    // met: the second move starts on the next tick
  EXPECT_EQ(player.keyframe_index(), 1u);
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 1.0);
  for (int i = 0; i < 50; ++i) player.update(10'000, pitched(0.1), &r);
  EXPECT_TRUE(player.finished());
  EXPECT_FALSE(player.aborted());
  EXPECT_DOUBLE_EQ(r.position_rad[lk], 0.0);
  EXPECT_EQ(player.elapsed_us(), 2'010'000);
  // an unknown attitude never meets a wait
  KeyframeSense unknown = pitched(0.0);
  unknown.valid = false;
  EXPECT_FALSE(m.keyframes[0].wait.met(unknown));
}

TEST_F(KeyframePlayerTest, AWaitThatTimesOutContinuesOrAborts) {
  Motion m = two_keyframes("linear");
  m.keyframes[0].wait.pitch_min_rad = 1.0;
  m.keyframes[0].wait.timeout_s = 0.3;
  KeyframePlayer player(layout);
  player.start(m, std::vector<double>(layout.size(), 0.0));
  robots::JointRequest r;
  for (int i = 0; i < 130; ++i) player.update(10'000, pitched(0.0), &r);
  EXPECT_EQ(player.keyframe_index(), 1u);  // went on after 0.3 s
  m.keyframes[0].wait.on_timeout = "abort";
  player.start(m, std::vector<double>(layout.size(), 0.0));
  for (int i = 0; i < 129; ++i) player.update(10'000, pitched(0.0), &r);
  EXPECT_FALSE(player.finished());
  player.update(10'000, pitched(0.0), &r);
  EXPECT_TRUE(player.finished());
  EXPECT_TRUE(player.aborted());
  EXPECT_DOUBLE_EQ(r.position_rad[index(JointId::l_knee_pitch)], 1.0);  // holds where it gave up
}

TEST_F(KeyframePlayerTest, SenseTakesThePitchOverTheFullCircle) {
  AttitudeEstimate a;
  a.valid = true;
  for (double pitch : {0.0, 0.7, 1.5707963, 2.2, -1.5707963, -2.5}) {
    a.q_WorldTrunk = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY());
    EXPECT_NEAR(keyframe_sense(a).pitch_rad, pitch, 1e-9);
  }
}

TEST_F(KeyframePlayerTest, ShippedMotionsLoadAndStayWithinTheJointLimits) {
  const auto model = robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir());
  for (const char* name : {"getup_front", "getup_back", "fall_protect"}) {
    const Motion motion = load_motion(default_motions_dir() / (std::string(name) + ".yaml"), layout);
    EXPECT_EQ(motion.name, name);
    for (const Keyframe& k : motion.keyframes) {
      for (const auto& [joint, value] : k.joints) {
        const robots::Joint& j = model.joints()[model.joint_index(joint)];
        EXPECT_GE(value, j.lower_rad) << name << " " << joint;
        EXPECT_LE(value, j.upper_rad) << name << " " << joint;
      }
    }
  }
  // both get-ups end in the standing pose
  for (const char* name : {"getup_front", "getup_back"}) {
    KeyframePlayer player(layout);
    player.start(load_motion(default_motions_dir() / (std::string(name) + ".yaml"), layout),
                 std::vector<double>(layout.size(), 0.0));
    robots::JointRequest r;
    player.sample(60'000'000, &r);
    const JointLayout from_model = JointLayout::from_model(model);
    for (int i = 0; i < kJointIdCount; ++i) {
      const auto id = static_cast<JointId>(i);
      EXPECT_NEAR(r.position_rad[layout.index(id)], model.standing_pose_rad()[from_model.index(id)], 1e-12)
          << name << " " << joint_name(id);
    }
  }
}

TEST_F(KeyframePlayerTest, BadMotionFilesAreErrorsNamingTheKey) {
  const ScratchDir dir;
  const auto file = dir / "bad.yaml";
  {
    std::ofstream out(file);
    out << "name: bad\nkeyframes:\n  - duration_s: 0.5\n    joints: {l_ankle_pitch: 0.1}\n";
  }
  try {
    load_motion(file, layout);
    ADD_FAILURE() << "expected an error";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes[0].joints.l_ankle_pitch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  {
    std::ofstream out(file);
    out << "name: bad\nkeyframes:\n  - duration_s: 0.5\n    stiffness: 2.0\n";
  }
  EXPECT_THROW(load_motion(file, layout), config::Error);
  {
    std::ofstream out(file);
    out << "name: bad\nkeyframes:\n  - duration_s: 0.5\n    wait: {pitch_min_rad: 1.0, pitch_max_rad: 0.5, timeout_s: 1.0}\n";
  }
  EXPECT_THROW(load_motion(file, layout), config::Error);
  {
    std::ofstream out(file);
    out << "name: bad\nkeyframes:\n  - duration_s: 0.5\n    wait: {timeout_s: 1.0, on_timeout: retry}\n";
  }
  EXPECT_THROW(load_motion(file, layout), config::Error);
  // motions built in code are checked when they start
  KeyframePlayer player(layout);
  Motion unknown = two_keyframes("linear");
  unknown.keyframes[0].joints["l_ankle_pitch"] = 0.1;
  EXPECT_THROW(player.start(unknown, std::vector<double>(layout.size(), 0.0)), config::Error);
  EXPECT_THROW(player.start(Motion{}, std::vector<double>(layout.size(), 0.0)), config::Error);
}

}  // namespace
}  // namespace agent
