// docs/conventions.md, Reproducibility: the same case and seed give bit-identical output on the same
// build; another seed gives another sea.
#include <gtest/gtest.h>

#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "support/capture_sink.hpp"

using namespace fowt;

namespace {
std::vector<std::vector<double>> run(std::uint64_t seed) {
  io::LoadedCase lc = io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/oc4/irregular_jonswap.yaml");
  lc.system.sim.t_end_s = 20.0;
  lc.system.wave_discretisation.repeat_period_s = 600.0;
  lc.system.wave_discretisation.seed = seed;
  test::CaptureSink c;
  analysis::Simulation sim(lc.system);
  sim.run(c);
  return c.rows;
}
}  // namespace

TEST(Reproducibility, SameSeedBitIdenticalOtherSeedDifferent) {
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "row " << i;
  EXPECT_NE(a.back(), c.back());
}
