// Paper 001 pipeline: field path -> half-angle IK at nodes -> joint spline.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "motionlab/pipeline.hpp"

using namespace motionlab;

namespace {
PotentialField paper_field() {
  MatX obs(3, 2);
  obs << 30, 10, 30, 50, 50, 10;
  return PotentialField(Vec2(100, 100), obs, 1.0, 20.0, 2e4, 15.0);
}
PlanarArm paper_arm() { return PlanarArm((VecX(2) << 60, 60).finished(), Vec2(100, 0), 0.0); }
}  // namespace

TEST(Pipeline, PaperScenarioFollowsPathThroughEveryNode) {
  ArmTrajectoryOptions o;
  o.n_nodes = 12;
  o.v_max = 0.8;
  const auto arm = paper_arm();
  const auto tr = plan_arm_trajectory(arm, paper_field(), Vec2(0, 0), o);
  ASSERT_EQ(tr.status, PipelineStatus::ok);
  ASSERT_EQ(tr.nodes.rows(), 12);
  // first and last node are the path's ends
  EXPECT_EQ(tr.node_index(0), 0);
  EXPECT_EQ(tr.node_index(11), tr.path.path.rows() - 1);
  // the spline passes through the IK nodes, and FK of those is the Cartesian node
  for (int i = 0; i < 12; ++i) {
    const VecX q = tr.spline.evaluate(tr.t_nodes(i), 0);
    EXPECT_NEAR(q(0), tr.q_nodes(i, 0), 1e-9);
    EXPECT_NEAR(q(1), tr.q_nodes(i, 1), 1e-9);
    const Vec2 p = arm.end_effector(q);
    EXPECT_NEAR((p - tr.nodes.row(i).transpose()).norm(), 0.0, 1e-8);
    EXPECT_LE(tr.q_nodes(i, 1), 1e-12);  // elbow up: q2 <= 0 on every node
  }
  // timing: the fastest joint meets v_max exactly, none exceeds it
  EXPECT_NEAR(tr.spline.max_velocity().maxCoeff(), 0.8, 1e-9);
  // continuity of the node angles (no 2 pi jumps between neighbours)
  for (int i = 1; i < 12; ++i) EXPECT_LT((tr.q_nodes.row(i) - tr.q_nodes.row(i - 1)).norm(), M_PI);
}

TEST(Pipeline, ElbowDownBranch) {
  ArmTrajectoryOptions o;
  o.elbow = ElbowBranch::down;
  const auto tr = plan_arm_trajectory(paper_arm(), paper_field(), Vec2(0, 0), o);
  ASSERT_EQ(tr.status, PipelineStatus::ok);
  for (int i = 0; i < tr.q_nodes.rows(); ++i) EXPECT_GE(tr.q_nodes(i, 1), -1e-12);
}

TEST(Pipeline, UnreachableNodeIsReported) {
  // a short arm cannot reach the far end of the path
  PlanarArm arm((VecX(2) << 30, 30).finished(), Vec2(100, 0), 0.0);
  const auto tr = plan_arm_trajectory(arm, paper_field(), Vec2(0, 0));
  EXPECT_EQ(tr.status, PipelineStatus::unreachable);
  EXPECT_EQ(tr.unreachable_node, 0);  // (0, 0) is 100 away from the base, reach 60
}

TEST(Pipeline, StuckPlannerIsPathFailedNotOk) {
  MatX obs(1, 2);
  obs << 50, 50;  // on the start-goal line: forces cancel
  PotentialField f(Vec2(100, 100), obs);
  const auto tr = plan_arm_trajectory(paper_arm(), f, Vec2(0, 0));
  EXPECT_EQ(tr.status, PipelineStatus::path_failed);
  EXPECT_NE(tr.path.status, PlanStatus::reached);
}

TEST(Pipeline, InvalidInput) {
  PlanarArm three((VecX(3) << 1, 1, 1).finished());
  EXPECT_THROW(plan_arm_trajectory(three, paper_field(), Vec2(0, 0)), std::invalid_argument);
  ArmTrajectoryOptions o;
  o.n_nodes = 1;
  EXPECT_THROW(plan_arm_trajectory(paper_arm(), paper_field(), Vec2(0, 0), o), std::invalid_argument);
  o = ArmTrajectoryOptions();
  o.v_max = 0.0;
  EXPECT_THROW(plan_arm_trajectory(paper_arm(), paper_field(), Vec2(0, 0), o), std::invalid_argument);
  // start on a point obstacle
  EXPECT_THROW(plan_arm_trajectory(paper_arm(), paper_field(), Vec2(30, 10)), std::invalid_argument);
}

TEST(Pipeline, OptionTableIncludesThePlannersOptions) {
  const auto& t = arm_trajectory_option_table();
  // every planner option is accepted under its own name, after the pipeline's own
  const auto& g = gradient_option_table();
  std::vector<std::string> want = {"n_nodes", "elbow", "v_max"};
  for (const auto& n : g.names()) want.push_back(n);
  EXPECT_EQ(t.names(), want);
  // a name/value pair lands in the nested struct, range-checked by the planner's spec
  ArmTrajectoryOptions o;
  t.set(o, "max_iterations", OptionValue{std::int64_t{77}});
  t.set(o, "elbow", OptionValue{std::string("down")});
  EXPECT_EQ(o.plan.max_iter, 77);
  EXPECT_EQ(o.elbow, ElbowBranch::down);
  EXPECT_EQ(t.spec("max_iterations").default_text, std::to_string(GradientOptions().max_iter));
  o.plan.n_walk = 0;  // set in C++ directly: validate() checks the nested ranges too
  try {
    validate(o);
    ADD_FAILURE() << "n_walk = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("n_walk: ", 0), 0u) << e.what();
  }
}
