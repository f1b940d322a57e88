// The arm of a tipover::Model as an orocos KDL chain, to check and time our Newton–Euler
// recursion against KDL's ChainIdSolver_RNE. Used by tipover-bench and test_kdl_agreement.
//
// KDL's RNE returns joint torques only. To have it compute the wrench on the platform too,
// the chain can start with six massless virtual joints at zero, rooted in frame R: prismatic
// along x, y, z, then revolute about x, y, z. Their "torques" are the force and the moment
// (about O_R, frame R) that the platform must exert on the arm, i.e. minus
// report.baseForce / baseMoment. KDL's base does not move, so the platform is static here.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>
#include <string>
#include <vector>

#include "tipover/core/model.hpp"

namespace tipover {

constexpr unsigned kKdlVirtualBaseJoints = 6;

// The chain in frame R: the virtual base joints (when `withVirtualBase`), then a segment
// holding the arm root link (a fixed one without the virtual base), then one segment per arm
// joint; the payload is a point mass added to the last body.
[[nodiscard]] KDL::Chain kdlArmChain(const Model& model, const Payload& payload,
                                     bool withVirtualBase);

// KDL's external wrenches for `chain` (one per segment, in each segment's frame about its
// origin): zero except the last segment's, which carries the environment's wrench on the tool.
[[nodiscard]] std::vector<KDL::Wrench> kdlExternalWrenches(const KDL::Chain& chain,
                                                           const Model& model,
                                                           const Vec6& toolWrench);

// The whole tree for KDL::TreeIdSolver_RNE: the virtual base and the arm root as in
// kdlArmChain, then one segment per tree joint (state joints, then mimics), named after its
// joint and hung from its parent's; payloads[t] is a point mass on tool t's body. KDL knows
// no mimic: a mimic is an independent joint there, its q set from its leader's.
[[nodiscard]] KDL::Tree kdlArmTree(const Model& model, const std::vector<Payload>& payloads);
// The segment of tree joint k (state joints, then mimics) and of the tool's body.
[[nodiscard]] const std::string& kdlSegmentName(const Model& model, int k);
// The environment's wrench on tool `tool` in its body's segment frame, about its origin.
[[nodiscard]] KDL::Wrench kdlToolWrench(const Model& model, int tool, const Vec6& toolWrench);

[[nodiscard]] KDL::Vector kdlVector(const Vec3& v);

}  // namespace tipover
