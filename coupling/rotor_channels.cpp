// Output channels of the rotor, drivetrain and controller (OpenFAST's names and units: rpm, deg,
// kN, kN-m, kW; ElastoDyn/AeroDyn/ServoDyn/InflowWind).
#include <cmath>
#include <cstdio>

#include "coupling/channels.hpp"

namespace fowt::coupling {

namespace {

using RotorValue = std::function<double(const RotorCoupling&, const RotorSnapshot&)>;

void add(std::vector<Channel>& c, const RotorCoupling* r, const std::string& name, const std::string& unit, RotorValue f) {
  c.push_back({{name, unit}, [r, f](const PlatformSnapshot& s, const VecX&) { return f(*r, s.rotor); }});
}

constexpr double kRadsToRpm = 30.0 / kPi;

}  // namespace

void add_rotor_channels(const FloatingPlatform& sys, std::vector<Channel>& c) {
  const RotorCoupling* r = sys.rotor();
  if (!r) return;
  add(c, r, "RotSpeed", "rpm", [](const RotorCoupling&, const RotorSnapshot& s) { return kRadsToRpm * s.rotor_speed_rads; });
  add(c, r, "GenSpeed", "rpm", [](const RotorCoupling& rc, const RotorSnapshot& s) {
    return kRadsToRpm * rc.drivetrain().gearbox_ratio * s.rotor_speed_rads;
  });
  add(c, r, "Azimuth", "deg", [](const RotorCoupling&, const RotorSnapshot& s) {
    const double a = std::fmod(s.azimuth_rad, 2.0 * kPi);
    return kRadToDeg * (a < 0.0 ? a + 2.0 * kPi : a);
  });
  for (int k = 0; k < 3; ++k)
    add(c, r, "BldPitch" + std::to_string(k + 1), "deg",
        [k](const RotorCoupling&, const RotorSnapshot& s) { return kRadToDeg * s.pitch_rad[static_cast<std::size_t>(k)]; });
  add(c, r, "GenTq", "kN-m", [](const RotorCoupling&, const RotorSnapshot& s) { return 1e-3 * s.gen_torque_Nm; });
  add(c, r, "GenPwr", "kW", [](const RotorCoupling& rc, const RotorSnapshot& s) {
    const auto& d = rc.drivetrain();
    if (d.generator) return 1e-3 * rc.electrical_power_W(s);
    return 1e-3 * d.generator_efficiency * s.gen_torque_Nm * d.gearbox_ratio * s.rotor_speed_rads;
  });
  add(c, r, "HSSBrTq", "kN-m", [](const RotorCoupling& rc, const RotorSnapshot& s) {
    return -1e-3 * rc.brake_torque_lss(s.rotor_speed_rads) / rc.drivetrain().gearbox_ratio;
  });
  add(c, r, "RotThrust", "kN", [](const RotorCoupling&, const RotorSnapshot& s) { return 1e-3 * s.aero.thrust_N; });
  add(c, r, "RotTorq", "kN-m", [](const RotorCoupling&, const RotorSnapshot& s) { return 1e-3 * s.aero.torque_Nm; });
  add(c, r, "RotPwr", "kW", [](const RotorCoupling&, const RotorSnapshot& s) { return 1e-3 * s.aero.power_W; });
  add(c, r, "RtAeroCp", "-", [](const RotorCoupling&, const RotorSnapshot& s) { return s.aero.cp; });
  add(c, r, "RtAeroCt", "-", [](const RotorCoupling&, const RotorSnapshot& s) { return s.aero.ct; });
  add(c, r, "RtVAvgxh", "m/s", [](const RotorCoupling&, const RotorSnapshot& s) { return s.aero.v_avg_xh_ms; });
  add(c, r, "RtTSR", "-", [](const RotorCoupling&, const RotorSnapshot& s) { return s.aero.tsr; });
  add(c, r, "RtSkew", "deg", [](const RotorCoupling&, const RotorSnapshot& s) { return kRadToDeg * s.aero.skew_rad; });
  const int nb = r->rotor().definition().n_blades;
  if (r->elastic_blades()) {
    // ElastoDyn's root moments of the elastic blade (aerodynamic + gravity + inertial: the modal
    // accelerations from the state's) and its tip deflections in the coned frame.
    const int ib = sys.blade_vel_index();
    for (int k = 0; k < nb; ++k) {
      const std::string b = std::to_string(k + 1);
      const std::size_t K = static_cast<std::size_t>(k);
      c.push_back({{"RootMyc" + b, "kN-m"}, [K, ib](const PlatformSnapshot& s, const VecX& a) {
                     const ElasticBladeSnapshot& e = s.rotor.blades;
                     const double qdd = a.size() > ib + 3 * static_cast<int>(K) + 2 ? e.myc_per_qdd[K].dot(a.segment<3>(ib + 3 * static_cast<int>(K))) : 0.0;
                     return 1e-3 * (e.root_myc_Nm[K] + qdd);
                   }});
      c.push_back({{"RootMxc" + b, "kN-m"}, [K, ib](const PlatformSnapshot& s, const VecX& a) {
                     const ElasticBladeSnapshot& e = s.rotor.blades;
                     const double qdd = a.size() > ib + 3 * static_cast<int>(K) + 2 ? e.mxc_per_qdd[K].dot(a.segment<3>(ib + 3 * static_cast<int>(K))) : 0.0;
                     return 1e-3 * (e.root_mxc_Nm[K] + qdd);
                   }});
      add(c, r, "OoPDefl" + b, "m", [K](const RotorCoupling&, const RotorSnapshot& s) { return s.blades.oop_tip_m[K]; });
      add(c, r, "IPDefl" + b, "m", [K](const RotorCoupling&, const RotorSnapshot& s) { return s.blades.ip_tip_m[K]; });
      add(c, r, "TipDxc" + b, "m", [K](const RotorCoupling&, const RotorSnapshot& s) { return s.blades.oop_tip_m[K]; });
      add(c, r, "TipDyc" + b, "m", [K](const RotorCoupling&, const RotorSnapshot& s) { return s.blades.ip_tip_m[K]; });
      const char* dof[3] = {"Flap1", "Flap2", "Edge1"};
      for (int i = 0; i < 3; ++i)  // the modal coordinates (fowtsim's names: tip deflection of the mode)
        add(c, r, std::string("Bld") + b + dof[i], "m", [K, i](const RotorCoupling&, const RotorSnapshot& s) { return s.blades.q[K](i); });
    }
  }
  for (int k = 0; k < nb && !r->elastic_blades(); ++k) {
    add(c, r, "RootMyc" + std::to_string(k + 1), "kN-m",
        [k](const RotorCoupling&, const RotorSnapshot& s) { return 1e-3 * s.aero.root_oop_moment_Nm[static_cast<std::size_t>(k)]; });
    add(c, r, "RootMxc" + std::to_string(k + 1), "kN-m",
        [k](const RotorCoupling&, const RotorSnapshot& s) { return 1e-3 * s.aero.root_ip_moment_Nm[static_cast<std::size_t>(k)]; });
  }
  // Every blade node, AeroDyn's all-blade-node names AB<b>N<nnn><quantity> (nnn from 001 at the
  // root), in AeroDyn's units.
  const int nn = static_cast<int>(r->rotor().definition().blade.nodes.size());
  struct NodeQty {
    const char* name;
    const char* unit;
    double (*get)(const aero::BladeNodeOutput&);
  };
  static const NodeQty kNodeQty[] = {
      {"Alpha", "deg", [](const aero::BladeNodeOutput& n) { return kRadToDeg * n.alpha_rad; }},
      {"Phi", "deg", [](const aero::BladeNodeOutput& n) { return kRadToDeg * n.phi_rad; }},
      {"AxInd", "-", [](const aero::BladeNodeOutput& n) { return n.a; }},
      {"TnInd", "-", [](const aero::BladeNodeOutput& n) { return n.ap; }},
      {"Vrel", "m/s", [](const aero::BladeNodeOutput& n) { return n.vrel_ms; }},
      {"Cl", "-", [](const aero::BladeNodeOutput& n) { return n.cl; }},
      {"Cd", "-", [](const aero::BladeNodeOutput& n) { return n.cd; }},
      {"Cm", "-", [](const aero::BladeNodeOutput& n) { return n.cm; }},
      {"Fn", "N/m", [](const aero::BladeNodeOutput& n) { return n.fn_Nm; }},
      {"Ft", "N/m", [](const aero::BladeNodeOutput& n) { return n.ft_Nm; }},
  };
  for (int k = 0; k < nb; ++k)
    for (int j = 0; j < nn; ++j) {
      char id[32];
      std::snprintf(id, sizeof id, "AB%dN%03d", k + 1, j + 1);
      for (const NodeQty& q : kNodeQty)
        add(c, r, std::string(id) + q.name, q.unit,
            [k, j, get = q.get](const RotorCoupling&, const RotorSnapshot& s) { return get(s.aero.node(k, j)); });
    }
  const char* ax = "XYZ";
  for (int k = 0; k < 3; ++k)
    add(c, r, std::string("Wind1Vel") + ax[k], "m/s",
        [k](const RotorCoupling&, const RotorSnapshot& s) { return s.hub_wind_vector_ms(k); });
}

}  // namespace fowt::coupling
