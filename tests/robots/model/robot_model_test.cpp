#include "robots/model/robot_model.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using adultsim::test::ScratchDir;

namespace {

const robots::RobotModel& op2x() {
  static const robots::RobotModel model =
      robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir());
  return model;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModel, Op2xHasTheRealRobotsStructure) {
  const auto& m = op2x();
  EXPECT_EQ(m.actuated_joints().size(), 18u);
  EXPECT_EQ(m.joints().size(), 20u);  // plus the two passive ankle pitch joints
  EXPECT_EQ(m.couplings().size(), 2u);
  EXPECT_NEAR(m.total_mass_kg(), 19.0, 0.2);
  EXPECT_EQ(m.links()[0].name, "trunk");
  for (std::size_t i = 1; i < m.links().size(); ++i)
    EXPECT_LT(m.joints()[m.links()[i].parent_joint].parent_link, static_cast<int>(i)) << "parents precede children";
  EXPECT_NO_THROW(m.frame_index("camera"));
  EXPECT_NO_THROW(m.frame_index("l_sole"));
  EXPECT_FALSE(m.joints()[m.joint_index("l_ankle_pitch")].actuated);
}

TEST(RobotModel, StraightRobotIsAbout135mTall) {
  const auto& m = op2x();
  const auto X = robots::forward_kinematics(m, std::vector<double>(m.joints().size(), 0.0));
  const double sole_z = robots::frame_pose(m, X, m.frame_index("l_sole")).translation().z();
  double top_z = -1e9;
  for (std::size_t i = 0; i < m.links().size(); ++i)
    for (const auto& s : m.links()[i].collision) top_z = std::max(top_z, (X[i] * s.X_LinkShape).translation().z() + 0.5 * s.size_m.z());
  EXPECT_NEAR(top_z - sole_z, 1.35, 0.03);
  EXPECT_NEAR(-sole_z, 0.061 + 0.03345 + 2 * 0.29835 + 0.03345 + 0.055 - 0.0005, 1e-9);
}

TEST(RobotModel, CouplingKeepsTheFootParallelToTheTrunk) {
  const auto& m = op2x();
  std::vector<double> qa = m.standing_pose_rad();
  qa[m.actuated_index(m.joint_index("l_hip_pitch"))] = -0.7;
  qa[m.actuated_index(m.joint_index("l_knee_pitch"))] = 1.1;
  const auto q = m.expand(qa);
  EXPECT_NEAR(q[m.joint_index("l_ankle_pitch")], -(-0.7 + 1.1), 1e-12);
  const auto X = robots::forward_kinematics(m, q);
  const Eigen::Matrix3d R = X[m.link_index("l_foot")].linear();
  EXPECT_NEAR((R * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-12) << "sole stays level with the trunk";
}

TEST(RobotModel, StandingPoseHasTheCentreOfMassOverTheFeet) {
  const auto& m = op2x();
  const auto X = robots::forward_kinematics(m, m.expand(m.standing_pose_rad()));
  const Eigen::Vector3d com = robots::center_of_mass(m, X);
  const Eigen::Vector3d sole = robots::frame_pose(m, X, m.frame_index("l_sole")).translation();
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
  EXPECT_LT(std::abs(com.x() - sole.x()), 0.08) << "CoM over the support polygon";
  EXPECT_GT(com.z() - sole.z(), 0.6);
}

class BadDescription : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_ / "bot");
    std::filesystem::copy_file(robots::RobotModel::default_robots_dir() / "nimbro_op2x" / "nimbro_op2x.urdf",
                               dir_ / "bot" / "nimbro_op2x.urdf");
    std::filesystem::copy_file(robots::RobotModel::default_robots_dir() / "nimbro_op2x" / "robot.yaml",
                               dir_ / "bot" / "robot.yaml");
  }
  void append_yaml(const std::string& text) { std::ofstream(dir_ / "bot" / "robot.yaml", std::ios::app) << text; }
  const ScratchDir dir_;
};

TEST_F(BadDescription, UnknownRobotNamesTheKnownTypes) {
  const std::string msg = error_of([] { robots::RobotModel::load("nimbro_op3", robots::RobotModel::default_robots_dir()); });
  EXPECT_NE(msg.find("unknown robot type 'nimbro_op3'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("nimbro_op2x"), std::string::npos) << msg;
}

TEST_F(BadDescription, MalformedUrdfNamesTheFile) {
  std::ofstream(dir_ / "bot" / "nimbro_op2x.urdf") << "<robot name='x'><link name='a'></robot>";
  const std::string msg = error_of([&] { robots::RobotModel::load("bot", dir_); });
  EXPECT_NE(msg.find("nimbro_op2x.urdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed URDF"), std::string::npos) << msg;
}

TEST_F(BadDescription, MissingUrdfNamesTheFile) {
  std::filesystem::remove(dir_ / "bot" / "nimbro_op2x.urdf");
  const std::string msg = error_of([&] { robots::RobotModel::load("bot", dir_); });
  EXPECT_NE(msg.find("cannot open URDF"), std::string::npos) << msg;
}

TEST_F(BadDescription, UnknownYamlKeyNamesFileAndKey) {
  append_yaml("servo_clases: {}\n");
  const std::string msg = error_of([&] { robots::RobotModel::load("bot", dir_); });
  EXPECT_NE(msg.find("robot.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("servo_clases"), std::string::npos) << msg;
}

TEST_F(BadDescription, OutOfRangeServoValueNamesTheKey) {
  append_yaml("imu: {rate_hz: 5.0}\n");
  const std::string msg = error_of([&] { robots::RobotModel::load("bot", dir_); });
  EXPECT_NE(msg.find("imu.rate_hz"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

}  // namespace
