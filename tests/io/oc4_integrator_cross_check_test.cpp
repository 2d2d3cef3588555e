// HHT-alpha and the adaptive SUNDIALS ARKODE integrator on the same OC4 free decay (the case file
// cases/oc4/free_decay_pitch.yaml, shortened): two independent integrations of the same model
// must agree. Reference: ARKODE ERK at rtol 1e-8 (its own error control), HHT at dt = 0.05 s.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "support/capture_sink.hpp"

using namespace fowt;

namespace {


test::CaptureSink run(coupling::SystemDefinition def) {
  test::CaptureSink c;
  analysis::Simulation sim(def);
  sim.run(c);
  return c;
}

}  // namespace

TEST(Oc4CrossCheck, HhtAndArkodeAgreeOnCoupledFreeDecay) {
  io::LoadedCase lc = io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/oc4/free_decay_pitch.yaml");
  coupling::SystemDefinition def = lc.system;
  def.sim.t_end_s = 60.0;
  def.sim.initial_displacement(0) = 2.0;  // surge as well, so that several DOFs move
  def.out.channels = {"Time", "PtfmSurge", "PtfmHeave", "PtfmPitch"};
  def.sim.integrator = coupling::IntegratorKind::hht;
  def.sim.hht.alpha = 0.0;
  def.sim.hht.newton_tol = 1e-8;
  const test::CaptureSink hht = run(def);
  def.sim.integrator = coupling::IntegratorKind::arkode;
  def.sim.arkode.rtol = 1e-8;
  def.sim.arkode.atol = 1e-9;
  const test::CaptureSink ark = run(def);
  ASSERT_EQ(hht.rows.size(), ark.rows.size());
  // Amplitudes: surge 2 m, pitch 5 deg. HHT's second-order phase error at dt = 0.05 s over two
  // pitch periods is ~ (w dt)^2/12 * w t ~ 1e-3 rad: a few thousandths of the amplitude.
  double err_surge = 0, err_pitch = 0, err_heave = 0;
  for (std::size_t i = 0; i < hht.rows.size(); ++i) {
    err_surge = std::max(err_surge, std::abs(hht.rows[i][1] - ark.rows[i][1]));
    err_heave = std::max(err_heave, std::abs(hht.rows[i][2] - ark.rows[i][2]));
    err_pitch = std::max(err_pitch, std::abs(hht.rows[i][3] - ark.rows[i][3]));
  }
  std::printf("HHT vs ARKODE, 60 s OC4 decay: max |d surge| %.2e m, |d heave| %.2e m, |d pitch| %.2e deg\n",
              err_surge, err_heave, err_pitch);
  EXPECT_LT(err_surge, 0.01 * 2.0);
  EXPECT_LT(err_pitch, 0.01 * 5.0);
  EXPECT_LT(err_heave, 0.01);
}
