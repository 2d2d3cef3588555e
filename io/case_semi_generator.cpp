// `platform.semi` (docs/case_format.md): the parametric three-column semi-submersible, read into
// io::SemiParameters, checked (every problem with file, line and key path), and generated into
// the hull's members and the platform's masses (io/semi_generator.hpp).
#include <cmath>
#include <sstream>

#include "core/format.hpp"
#include "io/case_sections.hpp"
#include "io/semi_generator.hpp"

namespace fowt::io {

namespace {

bool is_scalar(const Node& n, const std::string& key, const std::string& value) {
  return n.is_map() && n.raw()[key] && n.raw()[key].IsScalar() && n.raw()[key].Scalar() == value;
}

SemiCoefficients read_coefficients(const Node& n, SemiCoefficients c) {
  c.cd = n.non_negative("cd", c.cd);
  c.ca = n.non_negative("ca", c.ca);
  return c;
}

SemiMassItem read_mass_item(const Node& n, double mass_kg, bool solve) {
  SemiMassItem m;
  m.mass_kg = mass_kg;
  if (n.has("cog_z") == n.has("cog_above_keel"))
    n.error_at("cog_z", "give either cog_z (from the SWL) or cog_above_keel (from the keel), not both or neither");
  if (n.has("cog_above_keel")) {
    m.cog_z_m = n.number("cog_above_keel");
    m.cog_above_keel = true;
  } else if (n.has("cog_z")) {
    m.cog_z_m = n.number("cog_z");
    if (solve) n.error_at("cog_z", "not with offset_columns.draft: equilibrium (the draft is not known yet); give cog_above_keel");
  }
  if (n.has("radii_of_gyration") && n.has("inertia"))
    n.error_at("inertia", "give either radii_of_gyration or inertia, not both");
  if (n.has("radii_of_gyration")) {
    const auto r = n.numbers("radii_of_gyration");
    if (r.size() != 3) n.error_at("radii_of_gyration", "expected [rx, ry, rz] in m (about the cog)");
    else if (r[0] < 0 || r[1] < 0 || r[2] < 0) n.error_at("radii_of_gyration", "must be >= 0");
    else m.radii_of_gyration_m = Vec3(r[0], r[1], r[2]);
  } else if (n.has("inertia")) {
    m.inertia_kgm2 = read_inertia(n);
  } else {
    n.error_at("radii_of_gyration", "missing: give radii_of_gyration [rx, ry, rz] (m) or inertia [Ixx, Iyy, Izz] (kg m^2)");
  }
  return m;
}

/// Reports a generator problem ("offset_columns.draft", what) at that key of `semi` if it exists.
void report(const Node& semi, const std::string& key, const std::string& what) {
  Node at = semi;
  std::string rest = key;
  for (std::size_t dot; (dot = rest.find('.')) != std::string::npos;) {
    const std::string head = rest.substr(0, dot);
    if (!at.has(head)) break;
    at = at.child(head);
    rest = rest.substr(dot + 1);
  }
  at.error_at(rest, what);
}

/// `offset_columns` without their base; returns whether the draft is solved for (`equilibrium`).
bool read_offset_columns(const Node& oc, SemiParameters& p, double depth_m) {
  oc.allow_only({"radius", "first_heading_deg", "diameter", "draft", "freeboard", "height", "cd", "ca", "base"});
  p.column_radius_m = oc.positive("radius");
  p.first_column_deg = oc.number("first_heading_deg", 60.0);
  p.column_diameter_m = oc.positive("diameter");
  const bool solve = is_scalar(oc, "draft", "equilibrium");
  if (!solve) {
    p.draft_m = oc.positive("draft");
    if (std::isfinite(*p.draft_m) && std::isfinite(depth_m) && *p.draft_m >= depth_m)
      oc.error_at("draft", "the keel at z = " + format_number(-*p.draft_m) + " m lies at or below the seabed (water depth " +
                               format_number(depth_m) + " m)");
  } else {
    oc.note("draft");
    p.draft_m.reset();
  }
  if (oc.has("freeboard") == oc.has("height"))
    oc.error_at("height", "give either height (keel to top) or freeboard (SWL to top), not both or neither");
  if (oc.has("height")) {
    p.height_m = oc.positive("height");
    if (p.draft_m && std::isfinite(p.height_m) && p.height_m <= *p.draft_m)
      oc.error_at("height", "must exceed the draft (" + format_number(*p.draft_m) + " m): the freeboard would be " +
                                format_number(p.height_m - *p.draft_m) + " m, expected > 0");
  } else if (oc.has("freeboard")) {
    const double fb = oc.positive("freeboard");
    if (solve) oc.error_at("freeboard", "with draft: equilibrium give the column height (keel to top) instead");
    else p.height_m = *p.draft_m + fb;
  }
  p.upper = read_coefficients(oc, p.upper);
  return solve;
}

/// `offset_columns.base`: the base columns (heave plates), none when absent.
void read_column_base(const Node& oc, SemiParameters& p) {
  if (auto b = oc.optional_child("base")) {
    b->allow_only({"diameter", "height", "height_fraction", "cd", "ca", "axial"});
    p.base_diameter_m = b->positive("diameter");
    if (std::isfinite(p.base_diameter_m) && std::isfinite(p.column_diameter_m) && p.base_diameter_m < p.column_diameter_m)
      b->error_at("diameter", "the base column (heave plate) of " + format_number(p.base_diameter_m) +
                                  " m is smaller than the offset column (" + format_number(p.column_diameter_m) +
                                  " m); expected >= offset_columns.diameter");
    if (b->has("height") == b->has("height_fraction"))
      b->error_at("height", "give either height (m) or height_fraction (of the offset column height), not both or neither");
    if (b->has("height")) p.base_height_m = b->positive("height");
    else if (b->has("height_fraction")) p.base_height_m = b->positive("height_fraction") * p.height_m;
    if (std::isfinite(p.base_height_m) && std::isfinite(p.height_m) && p.base_height_m >= p.height_m)
      b->error_at(b->has("height") ? "height" : "height_fraction",
                  "the base column (" + format_number(p.base_height_m) + " m) must be lower than the offset column (" +
                      format_number(p.height_m) + " m)");
    p.base = read_coefficients(*b, p.base);
    if (auto ax = b->optional_child("axial")) {
      ax->allow_only({"cd", "ca"});
      p.base_axial = read_coefficients(*ax, p.base_axial);
    }
  } else {
    p.base_diameter_m = 0.0;
    p.base_height_m = 0.0;
    p.base_axial = {0.0, 0.0};
  }

}

/// `centre_column`, if any.
void read_centre_column(const Node& n, SemiParameters& p, bool solve) {
  p.centre_column = n.has("centre_column");
  if (auto cc = n.optional_child("centre_column")) {
    cc->allow_only({"diameter", "freeboard", "height", "draft", "cd", "ca"});
    p.centre_diameter_m = cc->positive("diameter");
    if (cc->has("draft")) {
      if (solve) cc->error_at("draft", "not with offset_columns.draft: equilibrium (the keels move together)");
      else p.centre_draft_m = cc->positive("draft");
    }
    const double cdraft = p.centre_draft_m ? *p.centre_draft_m : (p.draft_m ? *p.draft_m : 0.0);
    if (cc->has("freeboard") && cc->has("height")) cc->error_at("height", "give either height or freeboard, not both");
    if (cc->has("height")) p.centre_height_m = cc->positive("height");
    else if (cc->has("freeboard")) {
      const double fb = cc->positive("freeboard");
      if (solve) cc->error_at("freeboard", "with offset_columns.draft: equilibrium give the height (keel to top) instead");
      else p.centre_height_m = cdraft + fb;
    } else {
      p.centre_height_m = p.height_m + (cdraft - (p.draft_m ? *p.draft_m : 0.0));  // top level with the offset tops
    }
    p.centre = read_coefficients(*cc, p.centre);
    if (std::isfinite(p.centre_diameter_m) && std::isfinite(p.column_radius_m) &&
        0.5 * p.centre_diameter_m + 0.5 * std::max(p.base_diameter_m, p.column_diameter_m) >= p.column_radius_m)
      cc->error_at("diameter", "the centre column (D " + format_number(p.centre_diameter_m) + " m) touches the offset columns at radius " +
                                   format_number(p.column_radius_m) + " m");
  }
}

/// `pontoons` and `braces` (their levels only with a given draft).
void read_pontoons_and_braces(const Node& n, SemiParameters& p, bool solve) {
  auto level = [&](const Node& m, const std::string& key, std::optional<double>& z) {
    if (!m.has(key)) return;
    if (solve) {
      m.error_at(key, "not with offset_columns.draft: equilibrium (the default levels follow the keel and the tops)");
      return;
    }
    z = m.number(key);
    const double keel = -*p.draft_m, top = keel + p.height_m;
    if (std::isfinite(*z) && std::isfinite(top) && (*z <= keel || *z >= top))
      m.error_at(key, "z = " + format_number(*z) + " m lies outside the offset columns (keel " + format_number(keel) + " m, top " + format_number(top) + " m)");
  };
  if (is_scalar(n, "pontoons", "none")) {
    p.delta_pontoons = p.y_pontoons = false;
  } else if (auto po = n.optional_child("pontoons")) {
    po->allow_only({"diameter", "upper_z", "lower_z", "delta", "y", "upper", "lower", "cd", "ca"});
    p.pontoon_diameter_m = po->positive("diameter", p.pontoon_diameter_m);
    level(*po, "upper_z", p.upper_z_m);
    level(*po, "lower_z", p.lower_z_m);
    p.delta_pontoons = po->boolean("delta", true);
    p.y_pontoons = po->boolean("y", p.centre_column);
    p.upper_pontoons = po->boolean("upper", true);
    p.lower_pontoons = po->boolean("lower", true);
    p.pontoon = read_coefficients(*po, p.pontoon);
  }
  if (!p.centre_column && !n.has("pontoons")) p.y_pontoons = false;
  if (is_scalar(n, "braces", "none")) {
    p.braces = false;
  } else if (auto br = n.optional_child("braces")) {
    br->allow_only({"diameter", "inner_z", "outer_z", "cd", "ca"});
    p.brace_diameter_m = br->positive("diameter", p.pontoon_diameter_m);
    level(*br, "inner_z", p.brace_inner_z_m);
    level(*br, "outer_z", p.brace_outer_z_m);
    p.brace = read_coefficients(*br, p.brace);
  } else {
    p.braces = p.centre_column;
    p.brace_diameter_m = p.pontoon_diameter_m;
  }

}

/// `mass`: total-mass mode, or ballast from the draft with the dry structure.
void read_semi_masses(const Node& n, const Node& oc, SemiParameters& p, bool solve) {
  const Node m = n.child("mass");
  m.allow_only({"total", "cog_z", "cog_above_keel", "radii_of_gyration", "inertia", "structure", "ballast", "ballast_density", "payload"});
  const bool from_draft = is_scalar(m, "ballast", "from_draft");
  if (m.has("ballast") && !from_draft) m.error_at("ballast", "expected `from_draft` (or leave it out and give mass.total)");
  if (m.has("total") == from_draft)
    m.error_at("total", "give either total (total-mass mode) or ballast: from_draft (ballast-from-draft mode)");
  if (m.has("total")) p.total_kg = m.positive("total");
  if (m.has("structure")) {
    const Node s = m.child("structure");
    s.allow_only({"mass", "cog_z", "cog_above_keel", "radii_of_gyration", "inertia"});
    p.structure = read_mass_item(s, s.positive("mass"), solve);
    if (m.has("cog_z") || m.has("cog_above_keel") || m.has("radii_of_gyration") || m.has("inertia"))
      m.error_at("cog_z", "with a structure the platform's cog and inertia are computed (structure + ballast water)");
  } else if (from_draft) {
    m.error_at("structure", "missing: ballast: from_draft needs the dry structure {mass, cog_z, radii_of_gyration}");
  } else if (m.has("total")) {
    p.whole = read_mass_item(m, *p.total_kg, solve);
  }
  if (from_draft && solve)
    oc.error_at("draft", "ballast: from_draft needs a draft (a number); `equilibrium` is for mass.total");
  if (m.has("ballast_density")) p.ballast_density_kgm3 = m.positive("ballast_density");
  p.payload_kg = m.non_negative("payload", 0.0);

}

/// `fairleads`, if any.
void read_semi_fairleads(const Node& n, SemiParameters& p) {
  if (auto f = n.optional_child("fairleads")) {
    f->allow_only({"radius", "z", "above_keel"});
    if (f->has("radius")) p.fairlead_radius_m = f->positive("radius");  // default: on the column's surface
    if (f->has("z") && f->has("above_keel"))
      f->error_at("above_keel", "give the fairleads' height once: z (from the SWL) or above_keel (from the keel)");
    else if (f->has("above_keel"))
      p.fairlead_above_keel_m = f->positive("above_keel");
    else
      p.fairlead_z_m = f->number("z");
  }
}

}  // namespace

SemiParameters read_semi_parameters(const Node& n, double depth_m) {
  SemiParameters p;
  n.allow_only({"offset_columns", "centre_column", "pontoons", "braces", "mass", "fairleads", "hydrostatics",
                "strip_length"});
  p.strip_length_m = n.positive("strip_length", 1.0);
  const Node oc = n.child("offset_columns");
  const bool solve = read_offset_columns(oc, p, depth_m);
  read_column_base(oc, p);
  read_centre_column(n, p, solve);
  if (std::isfinite(p.column_radius_m) && std::sqrt(3.0) * p.column_radius_m <= std::max(p.base_diameter_m, p.column_diameter_m))
    oc.error_at("radius", "the offset columns overlap (their distance " + format_number(std::sqrt(3.0) * p.column_radius_m) +
                              " m is not more than their diameter)");

  read_pontoons_and_braces(n, p, solve);
  read_semi_masses(n, oc, p, solve);
  read_semi_fairleads(n, p);
  return p;
}

void read_semi(const Node& n, coupling::SystemDefinition& sys, CaseContext& ctx) {
  ctx.semi = true;
  const std::size_t before = n.errors()->size();
  const SemiParameters p = read_semi_parameters(n, sys.sea.column_m());
  const std::string hs = n.choice("hydrostatics", {"nonlinear", "linear"}, "nonlinear");
  sys.hull.hydrostatics = hs == "linear" ? hydro::HydrostaticsModel::linear : hydro::HydrostaticsModel::nonlinear;
  if (n.errors()->size() != before) return;  // values may be NaN: nothing to generate
  const SemiDesign d = generate_semi(p, sys.sea);
  for (const auto& [key, what] : d.problems) report(n, key, what);
  if (!d.problems.empty()) return;
  ctx.semi_ok = true;
  ctx.semi_fairleads = d.fairleads_m;
  sys.hull.members = d.members;
  for (const auto& mass : d.masses) sys.masses.push_back(mass);
}

}  // namespace fowt::io
