// Joint constraints eliminated from a linearized system (eigen analysis).
//
// The linearized equations with joints (structure/joint.hpp) are a saddle-point pencil,
//   [M 0; 0 0] s^2 + [G 0; 0 0] s + [K G_c^T; G_c 0],
// whose many infinite roots (index-3 constraints: Jordan chains) a Krylov eigen solver
// turns into spurious finite ones. Each joint's rows G_c = [G_A G_B] are solved for the
// child node B: dq_B = -G_B^+ G_A dq_A + Z_B theta, Z_B an orthonormal basis of null(G_B)
// (a revolute joint: its hinge rotation; spherical: three; prescribed: none), parents
// before children. That gives q = N y over the remaining coordinates (free nodes not a
// joint's child, the joints' null-space coordinates, scalars other than multipliers), and
// the constrained system is N^T M N s^2 + N^T G N s + N^T K N (G_c N = 0: the reactions
// drop out; their geometric stiffness stays in K). The joints, their parent and child nodes
// and their rows come from the dof map's constraint blocks (model/dof_map.hpp).
#pragma once

#include "analysis/eigen_analysis.hpp"
#include "model/model.hpp"

namespace colibri {

// True when the model has joints (constraint blocks in its dof map).
bool has_constraints(const Model& model);

// N (dof_count x reduced size). Throws std::runtime_error when a node is the child of two
// joints or a joint's child appears before its parent is reduced.
SparseMatrix constraint_null_space(const Model& model, const LinearizedSystem& system);

LinearizedSystem reduce(const LinearizedSystem& system, const SparseMatrix& N);

}  // namespace colibri
