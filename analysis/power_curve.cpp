#include "analysis/power_curve.hpp"

#include <memory>

#include "aero/steady_wind.hpp"
#include "control/baseline_controller.hpp"
#include "core/error.hpp"
#include "analysis/simulation.hpp"

namespace fowt::analysis {

namespace {

/// The case with nothing but the rotor on its tower mattering: no waves, a short run.
struct RotorAtRest {
  std::unique_ptr<Simulation> sim;
  aero::RotorKinematics kin;
  aero::SteadyWindParams wind;
  double tip_radius_m = 0.0;
};

RotorAtRest rotor_at_rest(const SystemDefinition& sys_in) {
  if (!sys_in.rotor) throw InputError("curve: the case has no `rotor` section");
  SystemDefinition sys = sys_in;
  sys.waves.clear();
  sys.sim.t_end_s = sys.sim.dt_s;
  sys.sim.equilibrium = false;
  sys.sim.initial_displacement.setZero();
  sys.rotor->steady_start = false;  // the curve finds its own operating points
  sys.rotor->controller = {};  // ... with its own controller (none is run here)
  RotorAtRest r;
  r.sim = std::make_unique<Simulation>(sys);
  FloatingPlatform& p = r.sim->platform();
  const VecX zero = VecX::Zero(p.n_tower());
  r.kin = p.rotor()->kinematics(RigidMotion{}, *p.tower(), zero, zero, 0.0, 0.0, 0.0);
  if (const auto* sw = std::get_if<aero::SteadyWindDefinition>(&sys_in.wind)) {
    r.wind = sw->params;
  } else {
    r.wind.reference_height_m = std::max(1.0, r.kin.hub_position_m.z());
  }
  r.tip_radius_m = p.rotor()->rotor().tip_radius_m();
  return r;
}

}  // namespace

std::vector<CurvePoint> power_curve(const SystemDefinition& sys, const std::vector<double>& winds_ms) {
  RotorAtRest r = rotor_at_rest(sys);
  const RotorSetup& rs = *sys.rotor;
  const auto* params = std::get_if<control::BaselineControllerParams>(&rs.controller);
  const std::unique_ptr<control::BaselineController> ctrl =
      params ? std::make_unique<control::BaselineController>(*params) : nullptr;
  const control::BaselineController* baseline = ctrl.get();
  if (!baseline)
    throw InputError("curve: the steady curve needs the case's controller to be `baseline` (its torque law and "
                     "pitch set point define the steady state)");
  const SteadyControlLaw law = steady_control_law(*baseline, rs.drivetrain.gearbox_ratio);
  const aero::RotorAero& rotor = r.sim->platform().rotor()->rotor();
  std::vector<CurvePoint> out;
  for (double v : winds_ms) {
    aero::SteadyWindParams wp = r.wind;
    wp.speed_ms = v;
    const aero::SteadyWind wind(wp);
    CurvePoint c;
    c.wind_ms = v;
    c.op = steady_operating_point(rotor, r.kin, wind, 0.0, law);
    c.gen_power_W = c.op.gen_torque_Nm * c.op.rotor_speed_rads * rs.drivetrain.gearbox_ratio *
                    rs.drivetrain.generator_efficiency;
    out.push_back(c);
  }
  return out;
}

std::vector<AeroMapPoint> aero_map(const SystemDefinition& sys, double rotor_speed_rads, const std::vector<double>& tsr,
                                   const std::vector<double>& pitch_rad) {
  RotorAtRest r = rotor_at_rest(sys);
  const aero::RotorAero& rotor = r.sim->platform().rotor()->rotor();
  aero::RotorAeroOutput out = rotor.make_output();
  std::vector<AeroMapPoint> map;
  for (double l : tsr)
    for (double pr : pitch_rad) {
      AeroMapPoint m;
      m.tsr = l;
      m.pitch_rad = pr;
      m.wind_ms = rotor_speed_rads * r.tip_radius_m / l;
      aero::SteadyWindParams wp = r.wind;
      wp.speed_ms = m.wind_ms;
      wp.shear_exponent = 0.0;  // the map is of the rotor in uniform flow
      const aero::SteadyWind wind(wp);
      aero::RotorKinematics k = r.kin;
      k.rotor_speed_rads = rotor_speed_rads;
      k.set_collective_pitch(pr);
      constexpr int kAz = 3;
      for (int i = 0; i < kAz; ++i) {
        k.azimuth_rad = 2.0 * kPi / (3.0 * kAz) * i;
        rotor.evaluate(k, wind, 0.0, out);
        m.power_W += out.power_W / kAz;
        m.thrust_N += out.thrust_N / kAz;
      }
      const double q = 0.5 * rotor.definition().air_density_kgm3 * m.wind_ms * m.wind_ms * kPi * r.tip_radius_m *
                       r.tip_radius_m;
      m.cp = m.power_W / (q * m.wind_ms);
      m.ct = m.thrust_N / q;
      map.push_back(m);
    }
  return map;
}

}  // namespace fowt::analysis
