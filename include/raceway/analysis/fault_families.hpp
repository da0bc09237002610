// The fault families in the form programs read them: one vocabulary for every JSON Raceway
// writes (`raceway analyze`, `raceway freq`, report data) and for dataset labels.
//
//   family   fundamental                         human label
//   shaft    f_shaft = |f_i − f_o|               f_shaft
//   cage     FTF = |f_c|                         FTF
//   outer    BPFO (outer-race defect)            BPFO
//   inner    BPFI (inner-race defect)            BPFI
//   element  2·BSF (element defect, both races)  2xBSF
//
// `bsf` (element spin about its own axis) is listed with them as a frequency, not a family: a
// defect on an element strikes a race at 2·BSF.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "raceway/kinematics/frequencies.hpp"
#include "raceway/signal/peaks.hpp"

namespace raceway::analysis {

/// The fundamental of one family.
struct FamilyFundamental {
  signal::LineFamily family = signal::LineFamily::none;
  const char* label = "";  ///< human label ("BPFO", "2xBSF")
  double frequency = 0.0;  ///< [Hz]
};

/// shaft, cage, outer, inner, element in this order.
std::vector<FamilyFundamental> family_fundamentals(const kinematics::DefectFrequencies& f,
                                                   double shaft_hz);

/// {"shaft", "cage", "outer", "inner", "element", "bsf"}: the fundamentals divided by `per`
/// (1: in Hz; |f_i − f_o|: in orders of the relative ring speed).
nlohmann::json fault_frequencies_json(const kinematics::DefectFrequencies& f, double shaft_hz,
                                      double per = 1.0);

}  // namespace raceway::analysis
