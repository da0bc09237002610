// Fault-family vocabulary; see include/raceway/analysis/fault_families.hpp.
#include "raceway/analysis/fault_families.hpp"

namespace raceway::analysis {

using signal::LineFamily;

std::vector<FamilyFundamental> family_fundamentals(const kinematics::DefectFrequencies& f,
                                                   double shaft_hz) {
  return {{LineFamily::shaft, "f_shaft", shaft_hz},
          {LineFamily::cage, "FTF", f.ftf},
          {LineFamily::outer, "BPFO", f.bpfo},
          {LineFamily::inner, "BPFI", f.bpfi},
          {LineFamily::element, "2xBSF", f.element_defect}};
}

nlohmann::json fault_frequencies_json(const kinematics::DefectFrequencies& f, double shaft_hz,
                                      double per) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& fundamental : family_fundamentals(f, shaft_hz)) {
    out[std::string(signal::family_name(fundamental.family))] = fundamental.frequency / per;
  }
  out["bsf"] = f.bsf / per;
  return out;
}

}  // namespace raceway::analysis
