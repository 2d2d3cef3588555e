// The `tower:` section: a flexible tower (beam finite elements, reduced to fixed-base modes) with
// the rotor-nacelle assembly as a rigid body on top. docs/case_format.md describes the keys.
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "io/case_sections.hpp"
#include "io/elastodyn_blade.hpp"
#include "io/elastodyn_tower.hpp"
#include "structure/tower.hpp"

namespace fowt::io {

namespace {

structure::TipBody read_rna(const Node& r, std::optional<structure::RnaInput>& rna_out) {
  r.allow_only({"mass", "cog", "inertia", "elastodyn"});
  if (auto ed = r.optional_child("elastodyn")) {
    if (r.has("mass") || r.has("cog") || r.has("inertia"))
      r.error("give either the RNA as a rigid body (mass, cog, inertia) or its ElastoDyn inputs (elastodyn), not both");
    ed->allow_only({"twr2shft", "overhang", "shaft_tilt_deg", "precone_deg", "n_blades", "blade_file", "blade_mass",
                    "hub_radius", "tip_radius", "hub_mass", "hub_cm", "hub_inertia", "nacelle_mass", "nacelle_cm",
                    "nacelle_yaw_inertia"});
    structure::RnaInput in;
    in.twr2shft_m = ed->number("twr2shft");
    in.overhang_m = ed->number("overhang");
    in.shaft_tilt_rad = ed->number("shaft_tilt_deg", 0.0) * kDegToRad;
    in.precone_rad = ed->number("precone_deg", 0.0) * kDegToRad;
    in.n_blades = static_cast<int>(ed->integer("n_blades", 3));
    if (in.n_blades < 1) ed->error_at("n_blades", "must be >= 1");
    const double hub_r = ed->non_negative("hub_radius", 0.0);
    in.hub_radius_m = hub_r;
    const double tip_r = ed->positive("tip_radius", 1.0);
    if (ed->has("tip_radius") && tip_r <= hub_r) ed->error_at("tip_radius", "must be above hub_radius");
    if (ed->has("tip_radius")) in.tip_radius_m = tip_r;
    if (ed->has("blade_file")) {
      const std::string path = ed->relative_to_file(ed->text("blade_file"));
      in.blade_file = path;
      try {
        const ElastoDynBlade b = read_elastodyn_blade(path);
        in.blade = structure::blade_mass_line(b.span_fraction, b.adjusted_mass_per_length_kgm(), hub_r, tip_r);
      } catch (const InputError& e) {
        ed->error_at("blade_file", e.what());
      }
    } else if (ed->has("blade_mass")) {
      // A uniform blade of this mass from hub_radius to tip_radius.
      const double m = ed->positive("blade_mass");
      in.blade = structure::blade_mass_line({0.0, 1.0}, {m / (tip_r - hub_r), m / (tip_r - hub_r)}, hub_r, tip_r);
    }
    in.hub_mass_kg = ed->non_negative("hub_mass", 0.0);
    in.hub_cm_m = ed->number("hub_cm", 0.0);
    in.hub_inertia_kgm2 = ed->non_negative("hub_inertia", 0.0);
    in.nacelle_mass_kg = ed->non_negative("nacelle_mass", 0.0);
    in.nacelle_cm_m = ed->vec3("nacelle_cm", Vec3::Zero());
    in.nacelle_yaw_inertia_kgm2 = ed->non_negative("nacelle_yaw_inertia", 0.0);
    rna_out = in;
    return structure::rna_tip_body(in);
  }
  structure::TipBody tip;
  tip.mass_kg = r.positive("mass");
  tip.cog_m = r.vec3("cog", Vec3::Zero());
  tip.inertia_cog_kgm2 = read_inertia(r);
  return tip;
}

}  // namespace

std::optional<structure::RnaInput> read_tower(const Node& n, coupling::SystemDefinition& sys) {
  std::optional<structure::RnaInput> rna;
  n.allow_only({"table", "stations", "base", "height", "n_elements", "modes", "damping_ratio", "material", "rna"});
  structure::FlexibleTowerInput t;
  structure::TubeMaterial mat;
  if (auto m = n.optional_child("material")) {
    m->allow_only({"youngs_modulus", "shear_modulus", "density"});
    mat.youngs_modulus_Pa = m->positive("youngs_modulus", mat.youngs_modulus_Pa);
    mat.shear_modulus_Pa = m->positive("shear_modulus", mat.shear_modulus_Pa);
    mat.density_kgm3 = m->positive("density", mat.density_kgm3);
  }
  const double height = n.positive("height");
  t.base_m = n.vec3("base", Vec3::Zero());
  t.beam.base_z_m = 0.0;
  t.beam.top_z_m = height;
  t.beam.gravity_ms2 = sys.sea.gravity_ms2;
  t.beam.n_elements = static_cast<int>(n.integer("n_elements", 20));
  if (t.beam.n_elements < 1 || t.beam.n_elements > 1000) n.error_at("n_elements", "expected 1 .. 1000 elements");
  t.beam.source = n.file() + ": " + (n.path().empty() ? std::string("tower") : n.path());

  // Stations: an ElastoDyn tower file (users bring their OpenFAST decks) or an inline table.
  std::vector<double> damping_from_file;
  if (n.has("table") == n.has("stations")) {
    n.error("give the tower's section properties as `table: <ElastoDyn tower file>` or as `stations:` (one of them)");
  } else if (n.has("table")) {
    const std::string path = n.relative_to_file(n.text("table"));
    try {
      const ElastoDynTower ed = read_elastodyn_tower(path);
      t.beam.source = path;
      const auto m = ed.adjusted_mass_per_length_kgm(), fa = ed.adjusted_fa_stiffness_Nm2(),
                 ss = ed.adjusted_ss_stiffness_Nm2();
      for (std::size_t i = 0; i < m.size(); ++i)
        t.beam.stations.push_back({ed.height_fraction[i] * height, structure::thin_tube_section(m[i], fa[i], ss[i], mat)});
      damping_from_file = {ed.fa_damping_pct[0], ed.fa_damping_pct[1], ed.ss_damping_pct[0], ed.ss_damping_pct[1]};
    } catch (const InputError& e) {
      n.error_at("table", e.what());
    }
  } else {
    // [height_fraction, mass_per_length kg/m, EI fore-aft N m^2, EI side-side N m^2] per row.
    const Node st = n.child("stations");
    for (const Node& row : st.sequence()) {
      const YAML::Node& raw = row.raw();
      if (!raw.IsSequence() || raw.size() != 4) {
        row.error("expected [height_fraction, mass_per_length, ei_fore_aft, ei_side_side]");
        continue;
      }
      double v[4];
      bool ok = true;
      for (std::size_t c = 0; c < 4; ++c) {
        try {
          v[c] = raw[c].as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) {
        row.error("expected 4 numbers [height_fraction, mass_per_length, ei_fore_aft, ei_side_side]");
        continue;
      }
      t.beam.stations.push_back({v[0] * height, structure::thin_tube_section(v[1], v[2], v[3], mat)});
    }
  }

  if (auto m = n.optional_child("modes")) {
    m->allow_only({"fore_aft", "side_side"});
    t.n_fore_aft = static_cast<int>(m->integer("fore_aft", 2));
    t.n_side_side = static_cast<int>(m->integer("side_side", 2));
    if (t.n_fore_aft < 0 || t.n_fore_aft > 10) m->error_at("fore_aft", "expected 0 .. 10 modes");
    if (t.n_side_side < 0 || t.n_side_side > 10) m->error_at("side_side", "expected 0 .. 10 modes");
  }
  const std::size_t n_modes = static_cast<std::size_t>(std::max(0, t.n_fore_aft) + std::max(0, t.n_side_side));
  if (n.has("damping_ratio")) {
    t.damping_ratio = n.raw()["damping_ratio"].IsSequence() ? n.numbers("damping_ratio")
                                                             : std::vector<double>{n.non_negative("damping_ratio", 0.01)};
    if (t.damping_ratio.size() != 1 && t.damping_ratio.size() != n_modes)
      n.error_at("damping_ratio", "give one ratio or one per retained mode (fore-aft modes first), " +
                                      std::to_string(n_modes) + " here");
  } else if (!damping_from_file.empty()) {
    // TwrFADmp(1..2), TwrSSDmp(1..2) of the ElastoDyn file, in %: fore-aft modes first.
    t.damping_ratio.clear();
    for (int k = 0; k < t.n_fore_aft; ++k) t.damping_ratio.push_back(0.01 * damping_from_file[static_cast<std::size_t>(std::min(k, 1))]);
    for (int k = 0; k < t.n_side_side; ++k) t.damping_ratio.push_back(0.01 * damping_from_file[2 + static_cast<std::size_t>(std::min(k, 1))]);
    if (t.damping_ratio.empty()) t.damping_ratio = {0.01};
  }
  if (auto r = n.optional_child("rna")) t.beam.tip = read_rna(*r, rna);
  // What only the model can check (stations, stiffness, mesh, mode count) is the builder's, as
  // errors of the `tower` key (coupling/assembly.cpp).
  sys.tower = t;
  return rna;
}

}  // namespace fowt::io
