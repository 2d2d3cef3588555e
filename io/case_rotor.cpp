// The `rotor:` section: the BEM rotor (AeroDyn blade and airfoil files), the drivetrain, where the
// rotor sits on the tower top, and the controller. docs/case_format.md describes the keys.
#include <cmath>
#include <fstream>

#include "control/baseline_controller.hpp"
#include "control/discon_controller.hpp"
#include "control/induction_generator.hpp"
#include "control/parked_controller.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "io/aerodyn_airfoil.hpp"
#include "io/aerodyn_blade.hpp"
#include "io/case_sections.hpp"
#include "io/elastodyn_blade.hpp"
#include "io/elastodyn_blade_modal.hpp"
#include "io/input_files.hpp"
#include "structure/tower.hpp"

namespace fowt::io {

namespace {

void read_bem(const Node& b, aero::RotorDefinition& def) {
  aero::BemOptions& o = def.bem;
  b.allow_only({"tip_loss", "hub_loss", "tangential_induction", "drag_in_axial", "drag_in_tangential",
                "high_induction_correction", "induction_relation", "skew_correction", "warm_start", "dynamic_inflow", "dynamic_inflow_k",
                "dynamic_inflow_tau1", "dynamic_stall", "dynamic_stall_tau_factor", "dynamic_stall_cutout_deg",
                "speed_of_sound_mps"});
  o.warm_start = b.boolean("warm_start", o.warm_start);
  // Øye's dynamic inflow (AeroDyn DBEMT_Mod 0 / 2, or 1 with dynamic_inflow_tau1 > 0 [s]).
  aero::DynamicInflowOptions& di = def.dynamic_inflow;
  di.model = b.choice("dynamic_inflow", {"none", "oye"}, "none") == "oye" ? aero::DynamicInflowModel::oye
                                                                          : aero::DynamicInflowModel::none;
  di.k = b.number("dynamic_inflow_k", di.k);
  di.tau1_const_s = b.non_negative("dynamic_inflow_tau1", di.tau1_const_s);
  // Dynamic stall (OpenFAST UA_Mod 0 / 6 Øye / 3 Beddoes-Leishman, Minnema/Pierce).
  aero::DynamicStallOptions& ds = def.dynamic_stall;
  const std::string dsm = b.choice("dynamic_stall", {"none", "oye", "beddoes_leishman"}, "none");
  ds.model = dsm == "oye"                ? aero::DynamicStallModel::oye
             : dsm == "beddoes_leishman" ? aero::DynamicStallModel::beddoes_leishman
                                         : aero::DynamicStallModel::none;
  // Beddoes-Leishman's Mach number (AeroDyn SpdSound), read with that model only (the other models'
  // printed cases stay as they were).
  if (ds.model == aero::DynamicStallModel::beddoes_leishman || b.has("speed_of_sound_mps"))
    ds.speed_of_sound_mps = b.positive("speed_of_sound_mps", ds.speed_of_sound_mps);
  ds.tau_factor = b.positive("dynamic_stall_tau_factor", ds.tau_factor);
  ds.cutout_rad = b.positive("dynamic_stall_cutout_deg", ds.cutout_rad * kRadToDeg) * kDegToRad;
  o.tip_loss = b.boolean("tip_loss", o.tip_loss);
  o.hub_loss = b.boolean("hub_loss", o.hub_loss);
  o.tangential_induction = b.boolean("tangential_induction", o.tangential_induction);
  o.drag_in_axial = b.boolean("drag_in_axial", o.drag_in_axial);
  o.drag_in_tangential = b.boolean("drag_in_tangential", o.drag_in_tangential);
  o.high_induction_correction = b.boolean("high_induction_correction", o.high_induction_correction);
  o.induction_relation = b.choice("induction_relation", {"buhl", "madsen"},
                                  o.induction_relation == aero::InductionRelation::madsen ? "madsen" : "buhl") == "madsen"
                             ? aero::InductionRelation::madsen
                             : aero::InductionRelation::buhl;
  o.skew_correction = b.boolean("skew_correction", o.skew_correction);
}

// rotor.tower_influence: the tower table (heights from the tower base along its axis, as AeroDyn's
// TwrElev less the base elevation) and which influences on the blade inflow are on.
void read_tower_influence(const Node& t, aero::TowerAeroDefinition& tw) {
  t.allow_only({"potential_flow", "shadow", "drag", "height", "diameter", "cd"});
  tw.potential_flow = t.boolean("potential_flow", false);
  tw.shadow = t.boolean("shadow", false);
  tw.drag = t.boolean("drag", false);
  tw.height_m = t.numbers("height");
  tw.diameter_m = t.numbers("diameter");
  tw.cd = t.has("cd") ? t.numbers("cd") : std::vector<double>(tw.height_m.size(), 1.0);
  try {
    tw.validate(t.path().c_str());
  } catch (const InputError& e) {
    t.error(e.what());
  }
}

// The baseline controller's minimum pitch below rated (docs/case_format.md): `min_speed_pitch: fixed |
// optimal | schedule` (default: the preset's), a table `min_pitch_schedule: {wind_speed: [m/s],
// pitch_deg: [deg]}` (ROSCO PS_WindSpeeds / PS_BldPitchMin; given, it is the schedule in force) and the
// time constant of the filter on the hub-height wind, `min_pitch_wind_filter` [s].
void read_min_pitch(const Node& c, control::BaselineControllerParams& p) {
  p.min_pitch_wind_filter_s = c.positive("min_pitch_wind_filter", p.min_pitch_wind_filter_s);
  const std::string preset_mode = p.min_speed_pitch_optimal        ? "optimal"
                                  : !p.min_pitch_schedule.empty() ? "schedule"
                                                                   : "fixed";
  const auto s = c.optional_child("min_pitch_schedule");
  const std::string mode = c.choice("min_speed_pitch", {"fixed", "optimal", "schedule"}, s ? "schedule" : preset_mode);
  if (s && mode != "schedule")
    c.error_at("min_speed_pitch", "`" + mode + "` and a `min_pitch_schedule` exclude each other: give one of them");
  p.min_speed_pitch_optimal = mode == "optimal";
  if (mode != "schedule") p.min_pitch_schedule = {};
  if (!s) {
    if (mode == "schedule" && p.min_pitch_schedule.empty())
      c.error_at("min_speed_pitch", "`schedule` needs a `min_pitch_schedule: {wind_speed: [..], pitch_deg: [..]}` "
                                    "(this preset has none)");
    return;
  }
  s->allow_only({"wind_speed", "pitch_deg"});
  const std::size_t n_errors = s->errors()->size();
  const std::vector<double> v = s->numbers("wind_speed"), th = s->numbers("pitch_deg");
  bool ok = s->errors()->size() == n_errors;  // both lists there, numbers only
  if (ok && v.empty()) {
    s->error_at("wind_speed", "expected at least one wind speed [m/s]");
    ok = false;
  }
  if (ok && th.size() != v.size()) {
    s->error_at("pitch_deg", "expected as many values as wind_speed (" + std::to_string(v.size()) + "), got " +
                                 std::to_string(th.size()));
    ok = false;
  }
  for (std::size_t i = 0; ok && i < v.size(); ++i) {
    if (!(std::isfinite(v[i]) && v[i] >= 0.0)) {
      s->error_at("wind_speed", "expected speeds >= 0 m/s, entry " + std::to_string(i + 1) + " is " + format_number(v[i]));
      ok = false;
    } else if (i > 0 && !(v[i] > v[i - 1])) {
      s->error_at("wind_speed", "expected strictly increasing speeds, entry " + std::to_string(i + 1) + " (" +
                                    format_number(v[i]) + ") is not above entry " + std::to_string(i) + " (" +
                                    format_number(v[i - 1]) + ")");
      ok = false;
    }
  }
  for (std::size_t i = 0; ok && i < th.size(); ++i)
    if (!(std::isfinite(th[i]) && th[i] > -90.0 && th[i] < 90.0)) {
      s->error_at("pitch_deg", "expected angles in (-90, 90) deg, entry " + std::to_string(i + 1) + " is " +
                                   format_number(th[i]));
      ok = false;
    }
  if (!ok) return;
  p.min_pitch_schedule.wind_speed_ms = v;
  p.min_pitch_schedule.pitch_rad.clear();
  for (double x : th) p.min_pitch_schedule.pitch_rad.push_back(x * kDegToRad);
}

control::ControllerDefinition read_controller(const Node& c, int n_blades) {
  const std::string type = c.choice("type", {"baseline", "discon", "parked", "none"}, "baseline");
  if (type == "baseline") {
    c.allow_only({"type", "preset", "sample_interval", "min_speed_pitch", "min_pitch_schedule", "min_pitch_wind_filter"});
    const std::string preset =
        c.choice("preset", {"nrel5mw_land", "nrel5mw_oc3_floating", "dtu10mw_land", "dtu10mw_nautilus_floating"}, "nrel5mw_land");
    control::BaselineControllerParams p =
        preset == "nrel5mw_land"                ? control::BaselineControllerParams::nrel5mw_land()
        : preset == "dtu10mw_land"              ? control::BaselineControllerParams::dtu10mw_land()
        : preset == "dtu10mw_nautilus_floating" ? control::BaselineControllerParams::dtu10mw_nautilus_floating()
                                                : control::BaselineControllerParams::nrel5mw_oc3_floating();
    p.sample_interval_s = c.positive("sample_interval", p.sample_interval_s);
    read_min_pitch(c, p);
    ErrorList errs;
    p.validate(errs, c.path());
    for (const auto& m : errs.messages()) c.error(m);
    return p;
  }
  if (type == "parked") {
    c.allow_only({"type", "pitch_deg", "brake"});
    control::ParkedControllerParams p;
    p.feather_pitch_rad = c.number("pitch_deg", 90.0) * kDegToRad;
    p.brake_on = c.boolean("brake", false);
    return p;
  }
  if (type == "discon") {
    c.allow_only({"type", "library", "procedure", "in_file", "interval", "individual_pitch"});
    control::DisconParams p;
    p.library_path = c.relative_to_file(c.text("library"));
    p.procedure = c.text("procedure", p.procedure);
    p.in_file = c.text("in_file", p.in_file);
    p.comm_interval_s = c.positive("interval", p.comm_interval_s);
    // Record 28 on the first call (ServoDyn Ptch_Cntrl): ROSCO's individual pitch control needs 1.
    p.individual_pitch = c.boolean("individual_pitch", p.individual_pitch);
    p.num_blades = n_blades;
    // The library and its parameter file are inputs of the case (a sweep's cache key covers them).
    note_input_file(p.library_path);
    if (std::ifstream(p.in_file)) note_input_file(p.in_file);
    // Load it now: a missing library or entry point is an input error of this key, before any run.
    try {
      (void)control::DisconController(p);
    } catch (const InputError& e) {
      c.error_at("library", e.what());
    }
    return p;
  }
  c.allow_only({"type"});
  return {};
}

/// `rotor.generator`: ServoDyn's generator models without a torque controller
/// (control/induction_generator.hpp), with ServoDyn's keys in fowtsim's units.
control::InductionGeneratorDefinition read_generator(const Node& g, double efficiency) {
  const std::string type = g.choice("type", {"simple_induction", "thevenin"}, "simple_induction");
  control::InductionGeneratorDefinition def;
  if (type == "simple_induction") {
    g.allow_only({"type", "synchronous_speed_rpm", "rated_slip_percent", "rated_torque", "pullout_ratio"});
    control::SimpleInductionGenerator s;
    s.synchronous_speed_rads = g.positive("synchronous_speed_rpm") * kRpmToRads;
    s.rated_slip = g.positive("rated_slip_percent") / 100.0;
    s.rated_torque_Nm = g.positive("rated_torque");
    s.pullout_ratio = g.number("pullout_ratio");
    if (!(s.pullout_ratio >= 1.0)) g.error_at("pullout_ratio", "expected >= 1 (the pull-out torque over the rated one), got " + format_number(s.pullout_ratio));
    s.efficiency = efficiency;
    def = s;
  } else {
    g.allow_only({"type", "line_frequency_hz", "poles", "stator_resistance", "rotor_resistance", "line_voltage",
                  "stator_leakage_reactance", "rotor_leakage_reactance", "magnetizing_reactance"});
    control::TheveninInductionGenerator t;
    t.line_frequency_hz = g.positive("line_frequency_hz");
    t.poles = static_cast<int>(g.integer("poles", 0, 0));
    if (t.poles <= 0 || t.poles % 2 != 0) g.error_at("poles", "expected an even number > 0 (TEC_NPol)");
    t.stator_resistance_ohm = g.positive("stator_resistance");
    t.rotor_resistance_ohm = g.positive("rotor_resistance");
    t.line_voltage_V = g.positive("line_voltage");
    t.stator_leakage_reactance_ohm = g.positive("stator_leakage_reactance");
    t.rotor_leakage_reactance_ohm = g.positive("rotor_leakage_reactance");
    t.magnetizing_reactance_ohm = g.positive("magnetizing_reactance");
    def = t;
  }
  return def;
}

}  // namespace

/// rotor.blades: rigid (the default) or ElastoDyn's modal blades from its blade file.
void read_blades(const Node& b, const aero::RotorDefinition& def, const std::optional<structure::RnaInput>& rna,
                 coupling::RotorSetup& rs) {
  b.allow_only({"model", "blade_file", "n_nodes", "tip_mass"});
  const std::string model = b.text("model", "rigid");
  if (model != "rigid" && model != "elastic") {
    b.error_at("model", "expected rigid or elastic, got '" + model + "'");
  } else if (model == "elastic") {
    std::string path;
    if (b.has("blade_file")) path = b.relative_to_file(b.text("blade_file"));
    else if (rna && !rna->blade_file.empty()) path = rna->blade_file;
    const int n_nodes = static_cast<int>(b.integer("n_nodes", 50));
    if (n_nodes < 2 || n_nodes > 1000) b.error_at("n_nodes", "expected 2 .. 1000 structural nodes (ElastoDyn's BldNodes)");
    const double tip_mass = b.non_negative("tip_mass", 0.0);
    if (path.empty()) {
      b.error("elastic blades need ElastoDyn's blade file: give blades.blade_file, or tower.rna.elastodyn.blade_file");
    } else if (!def.blade.nodes.empty() && n_nodes >= 2 && n_nodes <= 1000) {
      const double tip_r = rna && rna->tip_radius_m > 0.0 ? rna->tip_radius_m : def.hub_radius_m + def.blade.nodes.back().span_m;
      try {
        coupling::ElasticBladesDefinition eb;
        eb.modal = blade_modal_input(read_elastodyn_blade(path), def.hub_radius_m, tip_r, n_nodes, tip_mass);
        rs.elastic_blades = eb;  // what only the modal model can check is its builder's (coupling/assembly.cpp)
      } catch (const InputError& e) {
        b.error_at(b.has("blade_file") ? "blade_file" : "model", e.what());
      }
    }
  }
}

/// rotor.shutdown: a grid loss / scheduled stop (control/shutdown_controller.hpp).
control::ShutdownParams read_shutdown(const Node& sd, bool has_controller) {
  sd.allow_only({"time", "overspeed_rpm", "pitch_rate_deg_s", "pitch_deg", "torque_rate", "brake_delay"});
  control::ShutdownParams p;
  p.shutdown_time_s = sd.non_negative("time", p.shutdown_time_s);
  if (sd.has("overspeed_rpm")) p.overspeed_gen_speed_rads = sd.positive("overspeed_rpm") * kRpmToRads;
  p.pitch_rate_rads = sd.positive("pitch_rate_deg_s", p.pitch_rate_rads * kRadToDeg) * kDegToRad;
  p.feather_pitch_rad = sd.number("pitch_deg", p.feather_pitch_rad * kRadToDeg) * kDegToRad;
  if (sd.has("torque_rate")) p.torque_rate_Nms = sd.positive("torque_rate");
  if (sd.has("brake_delay")) p.brake_delay_s = sd.non_negative("brake_delay", 0.0);
  if (!sd.has("time") && !sd.has("overspeed_rpm")) sd.error("expected `time` [s] and/or `overspeed_rpm` (the trigger)");
  if (!has_controller) sd.error("a shutdown wraps the rotor's controller: give `controller` too");
  return p;
}

/// rotor.initial: the start's rotor speed and pitch, or the steady operating point.
void read_initial(const Node& i, coupling::RotorSetup& rs) {
  i.allow_only({"rotor_speed_rpm", "pitch_deg", "steady"});
  const double rpm = i.number("rotor_speed_rpm", 0.0), pitch = i.number("pitch_deg", 0.0);
  // A rotor turning backwards, or a pitch no blade reaches (ROSCO's limits: feathered at 90 deg,
  // a few degrees below fine pitch), is a typo, not a start.
  if (rpm < 0.0) i.error_at("rotor_speed_rpm", "must be >= 0 rpm, got " + format_number(rpm));
  if (pitch < -10.0 || pitch > 95.0) i.error_at("pitch_deg", "must be in [-10, 95] deg, got " + format_number(pitch));
  rs.initial_rotor_speed_rads = rpm * kRpmToRads;
  rs.initial_pitch_rad = pitch * kDegToRad;
  rs.steady_start = i.boolean("steady", !(i.has("rotor_speed_rpm") || i.has("pitch_deg")));
}

void read_rotor(const Node& n, coupling::SystemDefinition& sys, const std::optional<structure::RnaInput>& rna) {
  n.allow_only({"blade", "airfoils", "n_blades", "hub_radius", "precone_deg", "shaft_tilt_deg", "apex", "air_density",
                "bem", "tower_influence", "nacelle_drag", "drivetrain", "controller", "generator", "initial", "shutdown", "blades"});
  coupling::RotorSetup rs;
  aero::RotorDefinition& def = rs.rotor;
  // Geometry defaults from the tower's RNA in ElastoDyn terms, when given there (one source).
  def.n_blades = static_cast<int>(n.integer("n_blades", rna ? rna->n_blades : 3));
  if (def.n_blades < 1 || def.n_blades > 3) n.error_at("n_blades", "expected 1, 2 or 3 blades");
  def.hub_radius_m = n.non_negative("hub_radius", rna ? rna->hub_radius_m : 0.0);
  // OpenFAST signs: PreCone < 0 cones the blades upwind; ShftTilt < 0 lifts the upwind end.
  def.precone_rad = n.number("precone_deg", rna ? rna->precone_rad * kRadToDeg : 0.0) * kDegToRad;
  const double shft_tilt = n.number("shaft_tilt_deg", rna ? rna->shaft_tilt_rad * kRadToDeg : 0.0) * kDegToRad;
  rs.drivetrain.shaft_tilt_up_rad = -shft_tilt;
  rs.drivetrain.apex_from_tower_top_m = n.vec3("apex", rna ? structure::rotor_apex_m(*rna) : Vec3::Zero());
  if (!n.has("apex") && !rna) n.error_at("apex", "missing: the rotor apex from the tower top [m] (or give the tower's rna as elastodyn)");
  def.air_density_kgm3 = n.positive("air_density", 1.225);
  if (auto b = n.optional_child("bem")) read_bem(*b, def);
  if (auto t = n.optional_child("tower_influence")) read_tower_influence(*t, def.tower);
  if (auto nd = n.optional_child("nacelle_drag")) {  // AeroDyn NacelleDrag: {cd_area [m^2], point [m, tower-top axes]}
    nd->allow_only({"cd_area", "point"});
    rs.drivetrain.nacelle_cd_area_m2 = nd->non_negative("cd_area", 0.0);
    rs.drivetrain.nacelle_drag_point_m = nd->vec3("point", Vec3::Zero());
  }

  // Airfoils first (the blade file's airfoil IDs are checked against their count).
  const std::vector<std::string> afs = n.texts("airfoils");
  for (std::size_t i = 0; i < afs.size(); ++i) {
    try {
      const AeroDynAirfoil af = read_aerodyn_airfoil(n.relative_to_file(afs[i]));
      if (def.dynamic_stall.model == aero::DynamicStallModel::beddoes_leishman) af.check_beddoes_leishman();
      def.airfoils.push_back(af.polar());
    } catch (const InputError& e) {
      n.error_at("airfoils", "entry " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  if (afs.empty()) n.error_at("airfoils", "expected the AeroDyn airfoil files, in the order of the blade's airfoil IDs");
  if (n.has("blade")) {
    try {
      // The IDs against the files listed, not those read: one unreadable airfoil is one error (its
      // own), not one more per blade node that names a later airfoil. The model is not built then.
      def.blade = read_aerodyn_blade(n.relative_to_file(n.text("blade")), afs.size()).blade;
    } catch (const InputError& e) {
      n.error_at("blade", e.what());
    }
  } else {
    n.error_at("blade", "missing: the AeroDyn blade file");
  }

  if (auto b = n.optional_child("blades")) read_blades(*b, def, rna, rs);

  // Drivetrain: rotor inertia from the RNA's blades and hub unless given.
  double rotor_inertia = 0.0;
  if (rna) {
    const double c = std::cos(rna->precone_rad);
    rotor_inertia = rna->n_blades * rna->blade.second_moment_apex_kgm2 * c * c + rna->hub_inertia_kgm2;
  }
  if (auto d = n.optional_child("drivetrain")) {
    d->allow_only({"gearbox_ratio", "generator_inertia", "rotor_inertia", "generator_efficiency", "brake_torque"});
    rs.drivetrain.brake_torque_hss_Nm = d->non_negative("brake_torque", 0.0);
    rs.drivetrain.gearbox_ratio = d->positive("gearbox_ratio", 1.0);
    rs.drivetrain.generator_inertia_kgm2 = d->non_negative("generator_inertia", 0.0);
    rotor_inertia = d->positive("rotor_inertia", rotor_inertia > 0.0 ? rotor_inertia : 1.0);
    rs.drivetrain.generator_efficiency = d->positive("generator_efficiency", 1.0);
    if (rs.drivetrain.generator_efficiency > 1.0) d->error_at("generator_efficiency", "expected a fraction in (0, 1]");
  }
  if (!(rotor_inertia > 0.0)) n.error("drivetrain.rotor_inertia: missing (no RNA blade data to compute it from)");
  rs.drivetrain.rotor_inertia_kgm2 = rotor_inertia;

  if (auto c = n.optional_child("controller")) {
    rs.controller = read_controller(*c, def.n_blades);
    if (c->text("type", "") == "parked" && c->boolean("brake", false) && rs.drivetrain.brake_torque_hss_Nm <= 0.0)
      c->error_at("brake", "a braked rotor needs the brake's torque: give drivetrain.brake_torque [N m, high-speed shaft] "
                           "(NREL 5 MW: 28116.2, ServoDyn HSSBrTqF)");
  }
  if (auto g = n.optional_child("generator")) {
    rs.drivetrain.generator = read_generator(*g, rs.drivetrain.generator_efficiency);
    if (n.has("controller"))
      g->error("a generator on the grid sets the torque itself (ServoDyn VSContrl 0): give no `controller` with it "
               "(the blades stay at rotor.initial.pitch_deg)");
  }
  if (auto sd = n.optional_child("shutdown")) rs.shutdown = read_shutdown(*sd, n.has("controller"));
  if (auto i = n.optional_child("initial")) read_initial(*i, rs);
  if (!sys.tower) n.error("a rotor needs a `tower` section (with `modes: {fore_aft: 0, side_side: 0}` for a rigid one)");

  // What only the models can check (blade span against airfoils, precone, the blades' modal model)
  // is the builder's, as errors of `rotor` (coupling/assembly.cpp).
  sys.rotor = std::move(rs);
}

}  // namespace fowt::io
