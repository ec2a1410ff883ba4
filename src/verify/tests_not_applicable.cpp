// The guideline tests this model cannot express, each with its reason (listed in the report, never
// dropped silently).
#include "verify/tests.hpp"

namespace pedroute::verify {

std::vector<TestResult> not_applicable_tests() {
  const std::string stairs = "The model is two-dimensional on one level: the scenario format has no stairs and no "
                             "speed reduction on them.";
  return {
      not_applicable("rimea-2", "RiMEA 3.0.0, test 2", "Walking speed up a staircase", stairs),
      not_applicable("rimea-3", "RiMEA 3.0.0, test 3", "Walking speed down a staircase", stairs),
      not_applicable("rimea-8", "RiMEA 3.0.0, test 8", "Parameter analysis (three-storey building)",
                     "The building has storeys joined by stairs, which the model cannot express; the guideline asks "
                     "only to document the sensitivity, with no criterion."),
      not_applicable("rimea-13", "RiMEA 3.0.0, test 13", "Congestion in front of a staircase", stairs),
      not_applicable("rimea-14", "RiMEA 3.0.0, test 14", "Choice of route across levels", stairs),
      not_applicable("imo-2", "IMO MSC.1/Circ.1533, Annex 3, test 2", "Walking speed up a staircase", stairs),
      not_applicable("imo-3", "IMO MSC.1/Circ.1533, Annex 3, test 3", "Walking speed down a staircase", stairs),
      not_applicable("imo-11", "IMO MSC.1/Circ.1533, Annex 3, test 11", "Staircase", stairs),
  };
}

}  // namespace pedroute::verify
