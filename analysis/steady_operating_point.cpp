#include "analysis/steady_operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"

namespace fowt::analysis {

namespace {

// Root of f on [a, b] with f(a) f(b) <= 0, by bisection to a relative width of 1e-10.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && std::abs(b - a) > 1e-10 * std::max(1.0, std::abs(b)); ++i) {
    const double c = 0.5 * (a + b), fc = f(c);
    if ((fc < 0.0) == (fa < 0.0)) {
      a = c;
      fa = fc;
    } else {
      b = c;
    }
  }
  return 0.5 * (a + b);
}

// The maximiser of f on [a, b]: a scan in steps of `step`, then golden section on the bracket
// around the best sample to a width of `tol`. `a` itself when f falls from there.
double maximise(const std::function<double(double)>& f, double a, double b, double step, double tol) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / step - 1e-9)));
  const double h = (b - a) / n;
  int best = 0;
  double fbest = f(a);
  for (int i = 1; i <= n; ++i) {
    const double fi = f(a + h * i);
    if (fi > fbest) {
      best = i;
      fbest = fi;
    }
  }
  double lo = a + h * std::max(0, best - 1), hi = a + h * std::min(n, best + 1);
  if (best == 0 && !(f(a + tol) > fbest)) return a;  // falls from the lower bound
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > tol) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SteadyControlLaw steady_control_law(const control::BaselineController& c, double gearbox_ratio) {
  const control::BaselineControllerParams& p = c.params();
  SteadyControlLaw law;
  law.torque_Nm = [&c](double w, double pitch, double min_pitch) {
    return std::min(c.torque_law(w, pitch, min_pitch), c.params().max_torque_Nm);
  };
  law.pitch_reference_speed_rads = p.pitch_reference_speed_rads;
  law.min_pitch_rad = p.min_pitch_rad;
  law.max_pitch_rad = p.max_pitch_rad;
  law.gearbox_ratio = gearbox_ratio;
  law.max_rotor_speed_rads = 2.0 * p.pitch_reference_speed_rads / gearbox_ratio;
  if (!p.min_pitch_schedule.empty()) law.min_pitch_at_wind = [&c](double v) { return c.min_pitch_at_wind(v); };
  law.optimal_min_speed_pitch = p.min_speed_pitch_optimal && p.min_pitch_schedule.empty();
  law.min_speed_gen_rads = p.region2_start_speed_rads;
  return law;
}

SteadyOperatingPoint steady_operating_point(const aero::RotorAero& rotor, aero::RotorKinematics kin,
                                            const aero::WindField& wind, double t_s, const SteadyControlLaw& law) {
  aero::RotorAeroOutput out = rotor.make_output();
  const double N = law.gearbox_ratio;
  auto aero_torque = [&](double omega, double pitch) {
    kin.rotor_speed_rads = omega;
    kin.set_collective_pitch(pitch);
    rotor.evaluate(kin, wind, t_s, out);
    return out.torque_Nm;
  };
  SteadyOperatingPoint op;
  const double omega_ref = law.pitch_reference_speed_rads / N;
  // The minimum pitch at the hub-height wind (what the controller measures).
  const double pitch_min = law.min_pitch_at_wind
                               ? std::max(law.min_pitch_rad, law.min_pitch_at_wind(wind.velocity(t_s, kin.hub_position_m).norm()))
                               : law.min_pitch_rad;
  // Below rated: torque balance in speed at the minimum pitch (`pitch`, the minimum in force).
  double pitch = pitch_min;
  auto residual_speed = [&](double omega) {
    return aero_torque(omega, pitch) - N * law.torque_Nm(N * omega, pitch, pitch);
  };
  const double w_lo = 1e-3, w_hi = std::min(law.max_rotor_speed_rads, omega_ref);
  auto balance_speed = [&]() {
    // Not even the lowest speed is driven: the rotor does not turn the generator (below cut-in).
    return residual_speed(w_lo) < 0.0 ? 0.0 : bisect(residual_speed, w_lo, w_hi);
  };
  const double r_hi = residual_speed(w_hi);
  if (r_hi <= 0.0) {
    op.rotor_speed_rads = balance_speed();
    if (law.optimal_min_speed_pitch && N * op.rotor_speed_rads < law.min_speed_gen_rads) {
      // The minimum-speed region: the pitch of the most power at the minimum speed.
      const double omega_min = law.min_speed_gen_rads / N;
      const double best = maximise([&](double th) { return aero_torque(omega_min, th); }, pitch_min,
                                   std::min(law.max_pitch_rad, pitch_min + 20.0 * kDegToRad), 0.5 * kDegToRad, 1e-6);
      if (best > pitch_min) {
        pitch = best;
        op.rotor_speed_rads = balance_speed();
      }
    }
    op.pitch_rad = pitch;
  } else {
    // Above rated: the speed is held at the set point; the pitch sheds the surplus torque.
    op.region3 = true;
    op.rotor_speed_rads = omega_ref;
    auto residual_pitch = [&](double p) {
      return aero_torque(omega_ref, p) - N * law.torque_Nm(law.pitch_reference_speed_rads, p, pitch_min);
    };
    if (residual_pitch(law.max_pitch_rad) > 0.0)
      throw NumericalError("steady operating point: even at the maximum pitch the aerodynamic torque exceeds the "
                           "generator's at wind " + std::to_string(wind.reference_speed()) + " m/s");
    op.pitch_rad = bisect(residual_pitch, pitch_min, law.max_pitch_rad);
  }
  op.gen_torque_Nm =
      op.rotor_speed_rads > 0.0 ? law.torque_Nm(N * op.rotor_speed_rads, op.pitch_rad, op.region3 ? pitch_min : pitch)
                                : 0.0;
  op.aero_torque_Nm = aero_torque(op.rotor_speed_rads, op.pitch_rad);
  op.thrust_N = out.thrust_N;
  op.aero_power_W = out.power_W;
  op.cp = out.cp;
  op.ct = out.ct;
  return op;
}

control::MinPitchSchedule optimal_min_pitch_schedule(const aero::RotorAero& rotor, const aero::RotorKinematics& kin,
                                                     const aero::SteadyWindParams& wind, const SteadyControlLaw& law) {
  SteadyControlLaw l = law;
  l.min_pitch_at_wind = nullptr;
  l.optimal_min_speed_pitch = true;
  control::MinPitchSchedule s;
  for (int i = 0; i <= 44; ++i) {  // 3 .. 25 m/s at most
    aero::SteadyWindParams wp = wind;
    wp.speed_ms = 3.0 + 0.5 * i;
    const aero::SteadyWind w(wp);
    const SteadyOperatingPoint op = steady_operating_point(rotor, kin, w, 0.0, l);
    s.wind_speed_ms.push_back(w.velocity(0.0, kin.hub_position_m).norm());
    s.pitch_rad.push_back(op.pitch_rad);
    if (op.region3 || !(op.pitch_rad > l.min_pitch_rad)) break;
  }
  return s;
}

}  // namespace fowt::analysis
