// Benchmark: the OC4 DeepCwind platform (flexible tower, rigid RNA) in the irregular JONSWAP sea of
// cases/oc4/irregular_jonswap.yaml, simulated for 3 h (or the duration given) on one core.
// Reports simulated seconds per wall second and the cost per step split by module.
//
//   build/bin/bench_platform [CASE.yaml] [t_end_s]
#include <chrono>
#include <cstdio>
#include <string>

#include "analysis/simulation.hpp"
#include "coupling/assembly.hpp"
#include "mooring/lumped_mass_mooring.hpp"
#include "io/case_file.hpp"

using namespace fowt;
using Clock = std::chrono::steady_clock;

namespace {
struct NullSink : coupling::OutputSink {
  long rows = 0;
  void begin(const std::vector<coupling::ChannelInfo>&) override {}
  void row(const std::vector<double>&) override { ++rows; }
  void flush() override {}
};
double us_since(Clock::time_point t0, long n) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / static_cast<double>(n);
}
}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(FOWT_SOURCE_DIR_BENCH) + "/cases/oc4/irregular_jonswap.yaml";
  const double t_end = argc > 2 ? std::stod(argv[2]) : 10800.0;
  io::LoadedCase lc = io::load_case(path);
  coupling::SystemDefinition def = lc.system;
  def.sim.t_end_s = t_end;
  def.wave_discretisation.repeat_period_s = std::max(def.wave_discretisation.repeat_period_s, t_end);
  def.out.decimation = 1000000;  // output cost is not the subject here

  const auto t_setup = Clock::now();
  analysis::Simulation sim(def);
  const double setup_s = std::chrono::duration<double>(Clock::now() - t_setup).count();
  NullSink sink;
  const analysis::RunSummary s = sim.run(sink);
  const double per_step_us = 1e6 * s.wall_s / static_cast<double>(s.stats.steps);
  // Dynamic lines in the run: their work per step (trial integrations, commits reusing the last trial).
  std::string lines_work;
  if (const auto* lm = dynamic_cast<const mooring::LumpedMassMooring*>(sim.platform().mooring())) {
    mooring::LumpedMassLine::Counters c;
    for (std::size_t i = 0; i < lm->n_lines(); ++i) {
      const auto& k = lm->line(i).counters();
      c.trials += k.trials;
      c.commits_reused += k.commits_reused;
      c.commits_integrated += k.commits_integrated;
      c.substeps += k.substeps;
    }
    const double st = static_cast<double>(s.stats.steps) * static_cast<double>(lm->n_lines());
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "    (in the run, per line and step: %.2f trial integrations, %.2f integrating commits, %.2f reused; "
                  "%.1f sub-steps)\n",
                  c.trials / st, c.commits_integrated / st, c.commits_reused / st, c.substeps / st);
    lines_work = buf;
  }

  // Cost of each module per call, at states of a moving platform in the same sea.
  coupling::FloatingPlatform& p = sim.platform();
  const hydro::Hull& hull = p.hull();
  hydro::HullOutput hout = hull.make_output();
  const hydro::WaveInput win{&p.waves(), p.wave_cache()};
  const long n = 20000;
  RigidMotion body;
  auto state = [&](long i) {
    const double t = 0.05 * static_cast<double>(i);
    body.position_m = Vec3(2.0 * std::sin(0.06 * t), 0.0, 0.5 * std::sin(0.6 * t));
    body.orientation = Eigen::AngleAxisd(0.03 * std::sin(0.25 * t), Vec3::UnitY()).toRotationMatrix();
    body.velocity_ms = Vec3(0.12 * std::cos(0.06 * t), 0.0, 0.3 * std::cos(0.6 * t));
    body.omega_rads = Vec3(0.0, 0.0075 * std::cos(0.25 * t), 0.0);
    return t;
  };
  auto t0 = Clock::now();
  for (long i = 0; i < n; ++i) hull.evaluate(state(i), body, win, p.current(), 1.0, hout);
  const double hull_us = us_since(t0, n);
  // The mooring on its own: a fresh model of the same case (dynamic lines only move forward in time).
  // Per step, as in the run: two trial loads at the step's end time (a first iterate 1 mm off, then
  // the converged one) and the accept at the converged state (dynamic lines take over that trial).
  auto moor = fowt::coupling::build_mooring(def);
  t0 = Clock::now();
  Wrench w;
  for (long i = 0; i < n / 2; ++i) {
    const double t = state(i);
    RigidMotion first = body;
    first.position_m.x() += 1e-3;
    w += moor->loads(t, first);
    w += moor->loads(t, body);
    moor->accept(t, body);
  }
  const double moor_us = us_since(t0, n);  // per loads call (n calls), accepts included
  t0 = Clock::now();
  for (long i = 0; i < n / 10; ++i) {
    state(i);
    (void)hull.linearise(body);
  }
  const double lin_us = us_since(t0, n / 10);
  // The flexible tower's terms (mass blocks, elastic and gravity forces), if there is one.
  double tower_us = 0.0;
  if (const coupling::TowerCoupling* tc = p.tower()) {
    const int nt = tc->n();
    MatX M = MatX::Zero(6 + nt, 6 + nt);
    VecX F = VecX::Zero(6 + nt), eta = VecX::Constant(nt, 0.01);
    coupling::TowerSnapshot snap;
    t0 = Clock::now();
    for (long i = 0; i < n; ++i) {
      state(i);
      tc->add_mass(body.orientation, M, 6);
      tc->add_forces(body, eta, eta, F, 6, snap);
    }
    tower_us = us_since(t0, n);
    if (!F.allFinite() || !M.allFinite()) std::printf("(tower check failed)\n");
  }
  // The rotor's BEM (3 blades x 19 nodes), at its start state turning through the azimuth.
  double rotor_us = 0.0;
  if (coupling::RotorCoupling* rc = p.rotor()) {
    aero::RotorAeroOutput out = rc->rotor().make_output();
    aero::RotorKinematics kin = p.snapshot().rotor.kin;
    t0 = Clock::now();
    for (long i = 0; i < n / 10; ++i) {
      kin.azimuth_rad = 0.01 * static_cast<double>(i);
      rc->rotor().evaluate(kin, rc->wind(), 0.0, out);
    }
    rotor_us = us_since(t0, n / 10);
  }
  const double evals_per_step = static_cast<double>(s.stats.force_evaluations) / static_cast<double>(s.stats.steps);
  const double tangents_per_step = static_cast<double>(s.stats.tangent_evaluations) / static_cast<double>(s.stats.steps);

  std::printf("bench_platform: %s\n", path.c_str());
  std::printf("  simulated %.0f s in %.2f s wall: %.0f simulated s per wall s (setup %.2f s, of it waves %.2f s)\n",
              s.t_reached_s, s.wall_s, s.t_reached_s / s.wall_s, setup_s, s.wave_setup_wall_s);
  std::printf("  steps %ld (dt %.3f s), rejected %ld, Newton iterations %.2f per step, force evaluations %.2f per step\n",
              s.stats.steps, def.sim.dt_s, s.stats.rejected,
              static_cast<double>(s.stats.newton_iterations) / static_cast<double>(s.stats.steps), evals_per_step);
  std::printf("  cost per step %.1f us:\n", per_step_us);
  std::printf("    hull (Morison + hydrostatics, %zu strips): %.1f us per call x %.2f = %.1f us\n", hull.strip_count(),
              hull_us, evals_per_step, hull_us * evals_per_step);
  std::printf("    mooring (%zu lines, %s): %.2f us per call x %.2f = %.1f us\n", moor->n_lines(),
              moor->name().c_str(), moor_us, evals_per_step, moor_us * evals_per_step);
  std::printf("%s", lines_work.c_str());
  if (p.tower())
    std::printf("    tower (%d modes: mass blocks + forces):   %.2f us per call x %.2f = %.1f us\n", p.n_tower(), tower_us,
                evals_per_step, tower_us * evals_per_step);
  if (p.rotor())
    std::printf("    rotor BEM (%d blades x %zu nodes):        %.1f us per call x %.2f = %.1f us\n",
                p.rotor()->rotor().definition().n_blades, p.rotor()->rotor().definition().blade.nodes.size(), rotor_us,
                evals_per_step, rotor_us * evals_per_step);
  std::printf("    Jacobian (hull linearisation):            %.1f us per call x %.2f = %.1f us\n", lin_us,
              tangents_per_step, lin_us * tangents_per_step);
  std::printf("    integrator, rigid body, rest:             %.1f us\n",
              per_step_us - (hull_us + moor_us + tower_us + rotor_us) * evals_per_step - lin_us * tangents_per_step);
  std::printf("  (mooring check value %.3g)\n", w.force_N.norm());
  return 0;
}
