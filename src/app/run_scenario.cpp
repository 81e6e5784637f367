#include "app/run_scenario.hpp"

#include "app/run_driver.hpp"

namespace stemsim {

RunOutcome run_scenario(const Scenario& sc, const RunOptions& options) {
  RunDriver driver(sc, options);  // throws InputError before anything is written
  return driver.run();
}

}  // namespace stemsim
