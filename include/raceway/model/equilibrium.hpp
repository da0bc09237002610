// Static equilibrium of a whole model::System under gravity, preload, springs and constant
// loads (the default initial state of a run, DESIGN.md §1 "quasi-static solve").
//
// Solves F(q) = 0 for the generalised forces of model::generalised_forces with velocities zero,
// no excitation, no unbalance and shafts at their start angle. Connector first-order states are
// relaxed (ż = 0 by construction: a Maxwell element carries no static load), and returned with q.
// Levenberg–Marquardt on the Newton step with a central-difference Jacobian: robust from zero when
// bearings have clearance (no element loaded at the start, J singular) and cheap for a few dozen
// DOFs.
#pragma once

#include <vector>

#include "raceway/model/system.hpp"

namespace raceway::model {

struct EquilibriumResult {
  std::vector<double> displacement;  ///< q at equilibrium (n)
  /// Connector first-order states at equilibrium (m): relaxed, so that ż = 0 there.
  std::vector<double> first_order;
  int iterations = 0;
  double residual = 0.0;  ///< max |F_i| [N or N m] at the solution
};

/// Throws raceway::ComputeError with a plain message when no equilibrium is found (e.g. an
/// unsupported body: gravity with nothing to carry it).
EquilibriumResult static_equilibrium(const System& system, SystemData& data,
                                     std::vector<double> start = {});

}  // namespace raceway::model
