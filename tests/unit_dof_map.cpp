// The dof map (model/dof_map.hpp): the kind of every unknown and the constraint blocks,
// built by Model::finalize.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "model/model.hpp"
#include "structure/joint.hpp"

namespace colibri {
namespace {

// A clamped node 0 and a free node 1 on a revolute joint (5 multipliers), then a hinge
// angle, a dynamic and an algebraic state: kinds in the order of Scalar's flags.
struct Fixture {
  Model model;
  std::array<int, 6> lambda{};
  int free_node = -1;
  explicit Fixture(bool add_joint = true) {
    Node root;
    root.clamped = true;
    model.add_node(root);
    Node tip;
    tip.x0 = Vec3(1.0, 0.0, 0.0);
    free_node = model.add_node(tip);
    for (int i = 0; i < Joint::equations(JointKind::revolute); ++i) {
      Scalar sc;
      sc.label = "hinge.reaction" + std::to_string(i + 1);
      sc.multiplier = true;
      sc.algebraic = true;  // the multiplier flag wins
      lambda[static_cast<size_t>(i)] = model.add_scalar(sc);
    }
    Scalar angle, dynamic, algebraic;
    angle.second_order = true;
    algebraic.algebraic = true;
    model.add_scalar(angle);
    model.add_scalar(dynamic);
    model.add_scalar(algebraic);
    if (add_joint) add_revolute("hinge");
  }
  void add_revolute(const std::string& label) {
    JointProperties p;
    p.kind = JointKind::revolute;
    p.point = Vec3(0.5, 0.0, 0.0);
    model.add_element(std::make_unique<Joint>(label, 0, free_node, Vec3::Zero(),
                                              Mat3::Identity(), Vec3(1.0, 0.0, 0.0),
                                              Mat3::Identity(), p, lambda));
  }
};

TEST(DofMap, KindsFollowNodesAndScalarFlags) {
  Fixture f;
  f.model.finalize();
  const DofMap& dofs = f.model.dof_map();
  ASSERT_EQ(dofs.size(), 6 + 5 + 3);
  EXPECT_EQ(dofs.node_dofs(), 6);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(dofs.kind(d), DofKind::translation);
  for (int d = 3; d < 6; ++d) EXPECT_EQ(dofs.kind(d), DofKind::rotation);
  for (int d = 6; d < 11; ++d) {
    EXPECT_EQ(dofs.kind(d), DofKind::multiplier);
    EXPECT_TRUE(dofs.constraint_row(d));
  }
  EXPECT_EQ(dofs.kind(11), DofKind::second_order);
  EXPECT_EQ(dofs.kind(12), DofKind::first_order);
  EXPECT_EQ(dofs.kind(13), DofKind::algebraic);
  EXPECT_TRUE(dofs.second_order(0) && dofs.second_order(5) && dofs.second_order(11));
  EXPECT_FALSE(dofs.second_order(6) || dofs.second_order(12) || dofs.second_order(13));
  EXPECT_EQ(dofs.multiplier_count(), 5);
}

TEST(DofMap, AJointIsAConstraintBlockWithItsParentChildAndRows) {
  Fixture f;
  f.model.finalize();
  const DofMap& dofs = f.model.dof_map();
  ASSERT_EQ(dofs.constraints().size(), 1u);
  const ConstraintBlock& c = dofs.constraints()[0];
  EXPECT_EQ(c.element, 0);
  EXPECT_EQ(c.parent, 0);
  EXPECT_EQ(c.child, f.free_node);
  ASSERT_EQ(c.rows.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(c.rows[static_cast<size_t>(i)], 6 + i);
  EXPECT_EQ(dofs.constraint_of(0), 0);
}

TEST(DofMap, AMultiplierOfNoElementOrOfTwoIsABuilderError) {
  Fixture none(false);
  EXPECT_THROW(none.model.finalize(), std::logic_error);
  Fixture two;
  two.add_revolute("second");
  EXPECT_THROW(two.model.finalize(), std::logic_error);
}

}  // namespace
}  // namespace colibri
