// Energy balance (physics.md §5) of a run that starts with the stems already pressed: the
// two-layer press's top plate overlaps the upper layer by 0.05 mm at t = 0, so the contacts
// hold elastic energy from the start. That energy is part of E_0; the plastic work of the
// contacts is W_absorbed + E(0) - E(t), never negative, and the balance closes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace stemsim::test {
namespace {

TEST(EnergyBalance, ClosesForARunThatStartsWithTheStemsPressed) {
  TempDir dir("energy-balance");
  const std::string out = (dir / "out").string();
  // ~150 steps (5 under the sanitizers).
  const std::string duration = kSanitized ? "1e-05" : "0.0003";
  const CliResult r = run_stemsim_args({"run", (data_dir() / "press-bed.yaml").string(), "--out", out,
                                        "--quiet", "--set", "simulation.duration=" + duration});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  const auto& energy = summary["energy"];
  // The contacts still hold elastic energy (the plate kept pressing).
  EXPECT_GT(energy["elastic"].get<double>(), 0.0);
  EXPECT_GE(energy["dissipated"]["plastic"].get<double>(), 0.0) << energy.dump();
  EXPECT_LT(energy["balance_error"].get<double>(), 1e-2) << energy.dump();
}

}  // namespace
}  // namespace stemsim::test
