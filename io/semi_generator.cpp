#include "io/semi_generator.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/format.hpp"
#include "core/error.hpp"
#include "hydro/hull.hpp"

namespace fowt::io {

namespace {

constexpr double kPi = std::numbers::pi;

Vec3 heading(double deg) { return {std::cos(deg * kPi / 180.0), std::sin(deg * kPi / 180.0), 0.0}; }

/// Rounds away the last bits of trigonometry (cos 60 deg = 0.5000000000000001) so that the members
/// print and compare as a hand-written deck's.
Vec3 tidy(Vec3 v) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(v(i)) < 1e-12) v(i) = 0.0;
  return v;
}

hydro::MemberDefinition member(std::string name, const Vec3& a, const Vec3& b, double d, const SemiCoefficients& c,
                               double strip) {
  hydro::MemberDefinition m;
  m.name = std::move(name);
  m.end_a_m = tidy(a);
  m.end_b_m = tidy(b);
  m.diameter_m = d;
  m.cd = c.cd;
  m.cd_z = c.cd;
  m.ca = c.ca;
  m.ca_z = c.ca;
  m.strip_length_m = strip;
  return m;
}

struct Levels {
  double keel, top, base_top, centre_keel, centre_top, upper, lower, brace_in, brace_out;
};

Levels levels(const SemiParameters& p, double draft) {
  Levels l{};
  l.keel = -draft;
  l.top = l.keel + p.height_m;
  l.base_top = l.keel + (p.base_diameter_m > 0.0 ? p.base_height_m : 0.0);
  l.centre_keel = -(p.centre_draft_m ? *p.centre_draft_m : draft);
  l.centre_top = l.centre_keel + p.centre_height_m;
  l.lower = p.lower_z_m ? *p.lower_z_m
                        : l.keel + (p.base_diameter_m > 0.0 ? 0.5 * p.base_height_m : p.pontoon_diameter_m);
  l.upper = p.upper_z_m ? *p.upper_z_m : l.top - 2.0;
  l.brace_in = p.brace_inner_z_m ? *p.brace_inner_z_m : l.lower + 0.5 * p.pontoon_diameter_m;
  l.brace_out = p.brace_outer_z_m ? *p.brace_outer_z_m : l.upper - 0.5 * p.pontoon_diameter_m;
  return l;
}

/// Radius of an offset column's surface at height z (base column below its top).
double column_radius_at(const SemiParameters& p, const Levels& l, double z) {
  return (p.base_diameter_m > 0.0 && z < l.base_top) ? 0.5 * p.base_diameter_m : 0.5 * p.column_diameter_m;
}

double centre_radius(const SemiParameters& p) { return p.centre_column ? 0.5 * p.centre_diameter_m : 0.0; }

double volume(const std::vector<hydro::MemberDefinition>& members, const hydro::SeaEnvironment& sea, double heave_m) {
  hydro::HullDefinition def;
  def.members = members;
  const hydro::Hull hull(def, sea);
  RigidMotion pose;
  pose.position_m.z() = heave_m;
  return hull.hydrostatics(pose).volume_m3;
}

Mat3 item_inertia(const SemiMassItem& m) {
  if (!m.radii_of_gyration_m) return m.inertia_kgm2;
  const Vec3& r = *m.radii_of_gyration_m;
  return Vec3(m.mass_kg * r.x() * r.x(), m.mass_kg * r.y() * r.y(), m.mass_kg * r.z() * r.z()).asDiagonal();
}

/// Solid water cylinder (radius r, from z0 to z1) on axis point c, as a rigid mass.
structure::RigidMass water_cylinder(const Vec3& c, double r, double z0, double z1, double rho) {
  structure::RigidMass w;
  const double L = z1 - z0;
  w.mass_kg = rho * kPi * r * r * L;
  w.cog_m = Vec3(c.x(), c.y(), 0.5 * (z0 + z1));
  const double ixx = w.mass_kg * (3.0 * r * r + L * L) / 12.0;
  w.inertia_kgm2 = Vec3(ixx, ixx, 0.5 * w.mass_kg * r * r).asDiagonal();
  return w;
}

}  // namespace

std::vector<hydro::MemberDefinition> semi_members(const SemiParameters& p, double draft) {
  const Levels l = levels(p, draft);
  const double s = p.strip_length_m;
  std::vector<hydro::MemberDefinition> out;
  Vec3 c[3], u[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = heading(p.first_column_deg + 120.0 * k);
    c[k] = p.column_radius_m * u[k];
  }
  const auto at = [](const Vec3& xy, double z) { return Vec3(xy.x(), xy.y(), z); };
  const auto num = [](int k) { return std::to_string(k + 1); };
  if (p.centre_column)
    out.push_back(member("Main Column", {0, 0, l.centre_keel}, {0, 0, l.centre_top}, p.centre_diameter_m, p.centre, s));
  for (int k = 0; k < 3; ++k) {
    auto m = member("Upper Column " + num(k), at(c[k], l.base_top), at(c[k], l.top), p.column_diameter_m, p.upper, s);
    if (p.base_diameter_m <= 0.0) m.end_a = {0.0, p.base_axial.cd, p.base_axial.ca};
    out.push_back(m);
  }
  if (p.base_diameter_m > 0.0)
    for (int k = 0; k < 3; ++k) {
      auto m = member("Base Column " + num(k), at(c[k], l.keel), at(c[k], l.base_top), p.base_diameter_m, p.base, s);
      m.end_a = {0.0, p.base_axial.cd, p.base_axial.ca};
      out.push_back(m);
    }
  const double rc = centre_radius(p);
  struct Level {
    const char* name;
    double z;
    bool on;
  };
  const Level lv[2] = {{"Upper", l.upper, p.upper_pontoons}, {"Lower", l.lower, p.lower_pontoons}};
  if (p.delta_pontoons)
    for (const Level& v : lv) {
      if (!v.on) continue;
      const double r = column_radius_at(p, l, v.z);
      for (int k = 0; k < 3; ++k) {
        const int n = (k + 1) % 3;
        const Vec3 e = (c[n] - c[k]).normalized();
        out.push_back(member(std::string("Delta Pontoon, ") + v.name + " " + num(k), at(c[k] + r * e, v.z),
                             at(c[n] - r * e, v.z), p.pontoon_diameter_m, p.pontoon, s));
      }
    }
  if (p.y_pontoons)
    for (const Level& v : lv) {
      if (!v.on) continue;
      const double r = column_radius_at(p, l, v.z);
      for (int k = 0; k < 3; ++k)
        out.push_back(member(std::string("Y Pontoon, ") + v.name + " " + num(k), at(rc * u[k], v.z),
                             at((p.column_radius_m - r) * u[k], v.z), p.pontoon_diameter_m, p.pontoon, s));
    }
  if (p.braces) {
    const double r = column_radius_at(p, l, l.brace_out);
    for (int k = 0; k < 3; ++k)
      out.push_back(member("Cross Brace " + num(k), at(rc * u[k], l.brace_in),
                           at((p.column_radius_m - r) * u[k], l.brace_out), p.brace_diameter_m, p.brace, s));
  }
  return out;
}

namespace {

void problem(SemiDesign& d, const std::string& key, const std::string& what) { d.problems.emplace_back(key, what); }

/// Total-mass mode: the draft at which rho V(draft) = total + payload (V grows monotonically with
/// the draft; the hull is built once, at the deepest draft, and heaved up by height - draft).
/// False, with the problem, when the platform sinks or is too light to float on its keel.
bool solve_draft(const SemiParameters& p, const hydro::SeaEnvironment& sea, SemiDesign& d) {
  const double rho = sea.density_kgm3;
  const double target = *p.total_kg + p.payload_kg;
  const double d_max = p.height_m;
  const auto members = semi_members(p, d_max);
  const auto f = [&](double draft) { return rho * volume(members, sea, d_max - draft) - target; };
  double lo = 1e-6 * p.height_m, hi = d_max;
  double flo = f(lo), fhi = f(hi);
  if (fhi < 0.0) {
    problem(d, "mass.total", "the platform and payload (" + format_number(target) + " kg) outweigh the fully submerged columns (" +
                              format_number(fhi + target) + " kg of water): it sinks");
    return false;
  }
  if (flo > 0.0) {
    problem(d, "mass.total", "too light to float on the columns' keel (" + format_number(target) + " kg)");
    return false;
  }
  // Illinois (regula falsi) with a bisection safeguard.
  int side = 0;
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200 && hi - lo > 1e-12 * p.height_m; ++it) {
    x = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (fx == 0.0) break;
    if (fx < 0.0) {
      lo = x, flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = x, fhi = fx;
      if (side == 1) flo *= 0.5;
      side = 1;
    }
  }
  d.draft_m = x;
  return true;
}

/// Ballast water as solids of the columns' water: the base columns from the keel, then the upper
/// columns; the same level in all three.
void add_ballast_water(const SemiParameters& p, double rho_b, const Levels& l, SemiDesign& d) {
  std::vector<structure::RigidMass> parts;
  double left = d.ballast_kg / rho_b;  // m^3
  double z = l.keel;
  const auto fill = [&](double r, double z_top) {
    if (left <= 0.0 || z_top <= z) return;
    const double cap = 3.0 * kPi * r * r * (z_top - z);
    const double z1 = left >= cap ? z_top : z + left / (3.0 * kPi * r * r);
    for (int k = 0; k < 3; ++k)
      parts.push_back(water_cylinder(p.column_radius_m * heading(p.first_column_deg + 120.0 * k), r, z, z1, rho_b));
    left -= std::min(left, cap);
    z = z1;
  };
  if (p.base_diameter_m > 0.0) fill(0.5 * p.base_diameter_m, l.base_top);
  fill(0.5 * p.column_diameter_m, l.top);
  if (left > 1e-9 * d.ballast_kg / rho_b)
    problem(d, "mass", "the ballast (" + format_number(d.ballast_kg) + " kg) does not fit in the offset columns (" +
                        format_number(left * rho_b) + " kg left over)");
  d.ballast_level_z_m = z;
  if (!parts.empty()) {
    const auto b = structure::MassProperties::combine(parts);
    structure::RigidMass bm;
    bm.name = "ballast";
    bm.mass_kg = b.mass_kg;
    bm.cog_m = b.cog_m;
    bm.inertia_kgm2 = b.inertia_cog_kgm2;
    d.masses.push_back(bm);
  }
}

/// The platform's masses: one item (total-mass mode), or the dry structure and its ballast.
void add_semi_masses(const SemiParameters& p, double rho_b, const Levels& l, SemiDesign& d) {
  if (p.whole) {
    structure::RigidMass m;
    m.name = "platform";
    m.mass_kg = p.whole->mass_kg;
    m.cog_m = Vec3(0, 0, p.whole->cog_z_m + (p.whole->cog_above_keel ? l.keel : 0.0));
    m.inertia_kgm2 = item_inertia(*p.whole);
    d.masses.push_back(m);
  } else if (p.structure) {
    structure::RigidMass st;
    st.name = "structure";
    st.mass_kg = p.structure->mass_kg;
    st.cog_m = Vec3(0, 0, p.structure->cog_z_m + (p.structure->cog_above_keel ? l.keel : 0.0));
    st.inertia_kgm2 = item_inertia(*p.structure);
    d.masses.push_back(st);
    d.ballast_kg = p.total_kg ? *p.total_kg - st.mass_kg : d.displacement_kg - st.mass_kg - p.payload_kg;
    if (d.ballast_kg < 0.0) {
      problem(d, p.total_kg ? "mass.structure.mass" : "mass.structure.mass",
              p.total_kg ? "exceeds mass.total by " + format_number(-d.ballast_kg) + " kg (no room for ballast)"
                         : "the structure and payload outweigh the displacement at this draft (" +
                               format_number(d.displacement_kg) + " kg) by " + format_number(-d.ballast_kg) + " kg");
      d.ballast_kg = 0.0;
    }
    add_ballast_water(p, rho_b, l, d);
  }
}

/// The fairleads: at the given radius, or on the outer surface of the offset column at that height
/// (the base column's up to its top): OC4's fairleads at 40.868 m = 28.868 + 24 / 2, on the base
/// columns' top edge.
void add_semi_fairleads(const SemiParameters& p, const Levels& l, SemiDesign& d) {
  if (p.fairlead_z_m || p.fairlead_above_keel_m) {
    const double z = p.fairlead_z_m ? *p.fairlead_z_m : l.keel + *p.fairlead_above_keel_m;
    double radius = p.fairlead_radius_m ? *p.fairlead_radius_m : 0.0;
    if (!p.fairlead_radius_m) {
      if (!(z > l.keel && z < l.top)) {
        problem(d, p.fairlead_z_m ? "fairleads.z" : "fairleads.above_keel",
                "z = " + format_number(z) + " m is not on the offset columns (keel " + format_number(l.keel) +
                                   " m, top " + format_number(l.top) + " m): give fairleads.radius, or a z between them");
        return;
      }
      // At the base column's top edge (OC4: z = -14 m) on the base column's surface.
      radius = p.column_radius_m + ((p.base_diameter_m > 0.0 && z <= l.base_top) ? 0.5 * p.base_diameter_m
                                                                                : 0.5 * p.column_diameter_m);
    }
    for (int k = 0; k < 3; ++k) {
      Vec3 f = tidy(radius * heading(p.first_column_deg + 120.0 * k));
      f.z() = z;
      d.fairleads_m.push_back(f);
    }
  }
}

}  // namespace

SemiDesign generate_semi(const SemiParameters& p, const hydro::SeaEnvironment& sea_in) {
  SemiDesign d;
  // The balance is in the body frame, whose z = 0 is the still-water level: with a tide
  // (mean_level_m != 0) the same platform floats that much higher in the global frame, its draft,
  // ballast and fairleads unchanged (only the keel-above-seabed check sees the tide).
  hydro::SeaEnvironment sea = sea_in;
  sea.mean_level_m = 0.0;
  const double rho = sea.density_kgm3;
  const double rho_b = p.ballast_density_kgm3 ? *p.ballast_density_kgm3 : rho;
  try {
    if (p.draft_m) d.draft_m = *p.draft_m;
    else if (!solve_draft(p, sea, d)) return d;
    if (d.draft_m >= sea_in.column_m())
      problem(d, "offset_columns.draft", "the keel at z = " + format_number(sea_in.mean_level_m - d.draft_m) +
                                             " m lies at or below the seabed (z = " + format_number(-sea_in.depth_m) + " m)");
    if (d.draft_m >= p.height_m)
      problem(d, p.draft_m ? "offset_columns.draft" : "mass.total",
              "draft " + format_number(d.draft_m) + " m leaves no freeboard (column height " + format_number(p.height_m) + " m)");
    d.members = semi_members(p, d.draft_m);
    d.displaced_volume_m3 = volume(d.members, sea, 0.0);
  } catch (const InputError& e) {
    problem(d, "offset_columns", std::string("the generated hull is invalid: ") + e.what());
    return d;
  }
  d.displacement_kg = rho * d.displaced_volume_m3;
  const Levels l = levels(p, d.draft_m);
  add_semi_masses(p, rho_b, l, d);
  for (const auto& m : d.masses) d.platform_mass_kg += m.mass_kg;
  d.imbalance_kg = d.displacement_kg - d.platform_mass_kg - p.payload_kg;
  add_semi_fairleads(p, l, d);
  return d;
}

}  // namespace fowt::io
