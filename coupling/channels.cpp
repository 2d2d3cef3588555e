#include "coupling/channels.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "core/suggest.hpp"

namespace fowt::coupling {

namespace {

void add_vec(std::vector<Channel>& out, const std::string& prefix, const std::string& suffix, const std::string& unit,
             std::function<Vec3(const PlatformSnapshot&, const VecX&)> f, double scale = 1.0) {
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    out.push_back({{prefix + axes[k] + suffix, unit},
                   [f, k, scale](const PlatformSnapshot& s, const VecX& a) { return scale * f(s, a)(k); }});
}

}  // namespace

std::vector<Channel> available_channels(const FloatingPlatform& sys) {
  std::vector<Channel> c;
  c.push_back({{"Time", "s"}, [](const PlatformSnapshot& s, const VecX&) { return s.t_s; }});
  const hydro::WaveField* waves = &sys.waves();
  c.push_back({{"Wave1Elev", "m"}, [waves](const PlatformSnapshot& s, const VecX&) {
                 return s.ramp * waves->elevation(s.t_s, 0.0, 0.0);
               }});
  c.push_back({{"PtfmSurge", "m"}, [](const PlatformSnapshot& s, const VecX&) { return s.body.position_m.x(); }});
  c.push_back({{"PtfmSway", "m"}, [](const PlatformSnapshot& s, const VecX&) { return s.body.position_m.y(); }});
  c.push_back({{"PtfmHeave", "m"}, [](const PlatformSnapshot& s, const VecX&) { return s.body.position_m.z(); }});
  const char* rot[3] = {"PtfmRoll", "PtfmPitch", "PtfmYaw"};
  for (int k = 0; k < 3; ++k)
    c.push_back({{rot[k], "deg"}, [k](const PlatformSnapshot& s, const VecX&) {
                   return kRadToDeg * euler_from_rotation(s.body.orientation)(k);
                 }});
  add_vec(c, "PtfmTV", "i", "m/s", [](const PlatformSnapshot& s, const VecX&) { return s.body.velocity_ms; });
  add_vec(c, "PtfmRV", "i", "deg/s", [](const PlatformSnapshot& s, const VecX&) { return s.body.omega_rads; },
          kRadToDeg);
  add_vec(c, "PtfmTA", "i", "m/s^2", [](const PlatformSnapshot&, const VecX& a) { return Vec3(a.head<3>()); });
  add_vec(c, "PtfmRA", "i", "deg/s^2", [](const PlatformSnapshot&, const VecX& a) { return Vec3(a.segment<3>(3)); },
          kRadToDeg);
  // Hydrodynamic loads on the platform about the reference point (HydroDyn's HydroF*i, in N).
  add_vec(c, "HydroF", "i", "N", [](const PlatformSnapshot& s, const VecX&) { return s.hull.total.force_N; });
  add_vec(c, "HydroM", "i", "N-m", [](const PlatformSnapshot& s, const VecX&) { return s.hull.total.moment_Nm; });
  if (sys.wave_drift()) {  // second-order slow drift (platform.wave_drift), N and N-m
    add_vec(c, "HydroDriftF", "i", "N", [](const PlatformSnapshot& s, const VecX&) { return s.drift.force_N; });
    add_vec(c, "HydroDriftM", "i", "N-m", [](const PlatformSnapshot& s, const VecX&) { return s.drift.moment_Nm; });
  }
  add_vec(c, "MoorF", "i", "N", [](const PlatformSnapshot& s, const VecX&) { return s.mooring.force_N; });
  add_vec(c, "MoorM", "i", "N-m", [](const PlatformSnapshot& s, const VecX&) { return s.mooring.moment_Nm; });
  // Mooring line tensions (MoorDyn/MAP names), N.
  if (const mooring::MooringModel* moor = sys.mooring()) {
    for (std::size_t l = 0; l < moor->n_lines(); ++l) {
      c.push_back({{"FAIRTEN" + std::to_string(l + 1), "N"},
                   [moor, l](const PlatformSnapshot&, const VecX&) { return moor->tensions()[l].fairlead_N; }});
      c.push_back({{"ANCHTEN" + std::to_string(l + 1), "N"},
                   [moor, l](const PlatformSnapshot&, const VecX&) { return moor->tensions()[l].anchor_N; }});
      // 1 once line l has broken (an event), else 0.
      c.push_back({{"LINEBRK" + std::to_string(l + 1), "-"}, [moor, l](const PlatformSnapshot&, const VecX&) {
                     for (const auto& e : moor->events())
                       if (e.line == l) return 1.0;
                     return 0.0;
                   }});
    }
  }
  // Node positions of dynamic lines (global, m): L<l>N<n>PX, PY, PZ; node 0 is the anchor.
  if (const mooring::MooringModel* moor = sys.mooring()) {
    for (std::size_t l = 0; l < moor->n_lines(); ++l)
      for (std::size_t k = 0; k < moor->n_nodes(l); ++k)
        for (int ax = 0; ax < 3; ++ax)
          c.push_back({{"L" + std::to_string(l + 1) + "N" + std::to_string(k) + "P" + "XYZ"[ax], "m"},
                       [moor, l, k, ax](const PlatformSnapshot&, const VecX&) { return moor->node_position(l, k)(ax); }});
  }
  // Per-member totals (new names, docs/channels.md): M<k>FD* drag, M<k>FI* inertia, M<k>FB* buoyancy.
  const std::size_t nm = sys.has_hull() ? sys.hull().definition().members.size() : 0;
  for (std::size_t m = 0; m < nm; ++m) {
    const std::string p = "M" + std::to_string(m + 1);
    add_vec(c, p + "FD", "i", "N", [m](const PlatformSnapshot& s, const VecX&) { return s.hull.members[m].drag.force_N; });
    add_vec(c, p + "FI", "i", "N",
            [m](const PlatformSnapshot& s, const VecX&) { return s.hull.members[m].inertia.force_N; });
    add_vec(c, p + "FB", "i", "N",
            [m](const PlatformSnapshot& s, const VecX&) { return s.hull.members[m].buoyancy.force_N; });
  }
  // Wind drag on the above-water hull and topsides (new names, docs/channels.md), N and N-m.
  if (sys.windage()) {
    add_vec(c, "PtfmWndF", "i", "N", [](const PlatformSnapshot& s, const VecX&) { return s.windage.force_N; });
    add_vec(c, "PtfmWndM", "i", "N-m", [](const PlatformSnapshot& s, const VecX&) { return s.windage.moment_Nm; });
  }
  add_tower_channels(sys, c);
  add_rotor_channels(sys, c);
  if (nm > 0) add_flooding_channels(sys, c);
  for (const auto& m : sys.modules()) m->add_channels(c);
  return c;
}

std::vector<std::string> default_channel_names(const FloatingPlatform& sys) {
  std::vector<std::string> n = {"Time",      "Wave1Elev", "PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll",
                                "PtfmPitch", "PtfmYaw",   "PtfmTVxi",  "PtfmTVyi", "PtfmTVzi",  "PtfmRVxi",
                                "PtfmRVyi",  "PtfmRVzi",  "HydroFxi",  "HydroFyi", "HydroFzi",  "HydroMxi",
                                "HydroMyi",  "HydroMzi"};
  if (const mooring::MooringModel* moor = sys.mooring())
    for (std::size_t l = 0; l < moor->n_lines(); ++l) n.push_back("FAIRTEN" + std::to_string(l + 1));
  if (const FloodingCoupling* f = sys.flooding()) {
    n.push_back("PtfmHeel");
    for (std::size_t k = 0; k < f->n(); ++k)
      for (const char* t : {"FldMass", "FldLevel", "FldQ"}) n.push_back(t + std::to_string(k + 1));
    for (const char* t : {"FldMassTot", "FldQSea", "PtfmGMT", "EventCount"}) n.push_back(t);
  }
  if (sys.windage())
    for (const char* t : {"PtfmWndFxi", "PtfmWndFyi", "PtfmWndFzi", "PtfmWndMxi", "PtfmWndMyi", "PtfmWndMzi"})
      n.push_back(t);
  if (sys.tower())
    for (const char* t : {"TTDspFA", "TTDspSS", "TwrBsFxt", "TwrBsFyt", "TwrBsFzt", "TwrBsMxt", "TwrBsMyt", "TwrBsMzt"})
      n.push_back(t);
  if (sys.rotor())
    for (const char* t : {"RotSpeed", "GenSpeed", "BldPitch1", "GenTq", "GenPwr", "RotThrust", "RotTorq", "RtAeroCp", "RtVAvgxh"})
      n.push_back(t);
  if (sys.n_blade_dofs() > 0)  // elastic blades
    for (const char* t : {"OoPDefl1", "IPDefl1", "RootMyc1", "RootMxc1"}) n.push_back(t);
  for (const auto& m : sys.modules()) m->add_default_channels(n);
  return n;
}

std::vector<Channel> select_channels(const FloatingPlatform& sys, const std::vector<std::string>& names,
                                     const std::string& key_path) {
  const std::vector<Channel> all = available_channels(sys);
  std::vector<Channel> out;
  ErrorList errs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    auto it = std::find_if(all.begin(), all.end(), [&](const Channel& c) { return c.info.name == names[i]; });
    if (it != all.end()) {
      out.push_back(*it);
      continue;
    }
    std::vector<std::string> known;
    for (const auto& c : all) known.push_back(c.info.name);
    const std::string best = closest(names[i], known);
    errs.add(key_path + "[" + std::to_string(i) + "]: unknown channel '" + names[i] + "'" +
             (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; channels are listed in docs/channels.md");
  }
  errs.throw_if_any();
  return out;
}

}  // namespace fowt::coupling
