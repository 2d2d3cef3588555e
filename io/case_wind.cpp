/// \file The `wind:` section of a case file (docs/wind.md).
#include "io/case_wind.hpp"

#include <cmath>
#include <filesystem>

#include "aero/full_field_wind.hpp"
#include "aero/steady_wind.hpp"
#include "aero/turbulence_spectrum.hpp"
#include "aero/veers_generator.hpp"
#include "aero/wind_gust.hpp"
#include "coupling/system_definition.hpp"
#include "io/turbsim_bts.hpp"

namespace fowt::io {

namespace {

namespace fs = std::filesystem;

/// The keys every wind type shares: the frame of the field.
struct Frame {
  double direction_rad = 0.0;
  double upflow_rad = 0.0;
  double surface_level_m = 0.0;
};

Frame read_frame(const Node& n) {
  Frame f;
  const double dir = n.number("direction_deg", 0.0);
  if (std::abs(dir) > 360.0) n.error_at("direction_deg", "must be within [-360, 360] degrees");
  f.direction_rad = dir * kDegToRad;
  const double up = n.number("upflow_deg", 0.0);
  if (!(std::abs(up) < 90.0) && !std::isnan(up)) n.error_at("upflow_deg", "must be within (-90, 90) degrees");
  f.upflow_rad = up * kDegToRad;
  f.surface_level_m = n.number("surface_level_m", 0.0);
  return f;
}

aero::IecClass read_iec_class(const Node& g, bool need_turbine_class) {
  aero::IecClass c;
  if (need_turbine_class) {
    const std::string tc = g.choice("turbine_class", {"I", "II", "III"}, "");
    c.v_ref_ms = tc == "II" ? 42.5 : tc == "III" ? 37.5 : 50.0;  // IEC 61400-1 ed.3 table 1
  }
  const std::string tu = g.choice("turbulence_class", {"A", "B", "C"}, "");
  c.i_ref = tu == "B" ? 0.14 : tu == "C" ? 0.12 : 0.16;  // IEC 61400-1 ed.3 table 1
  return c;
}

aero::WindGust read_gust(const Node& g, const aero::SteadyWindParams& p) {
  aero::WindGust gust;
  const std::size_t n0 = g.errors()->size();
  const std::string type = g.choice("type", {"step", "ramp", "eog", "edc"}, "");
  if (g.errors()->size() != n0) return gust;  // missing or unknown type: its keys mean nothing yet
  gust.start_time_s = g.number("start_time_s");
  // Hub height and the profile speed there (IEC's V_hub) for the IEC gusts.
  auto hub = [&](double& z_hub, double& v_hub) {
    z_hub = g.positive("hub_height_m", p.reference_height_m);
    v_hub = std::isfinite(z_hub) && z_hub > 0.0 && p.reference_height_m > 0.0
                ? p.speed_ms * std::pow(z_hub / p.reference_height_m, p.shear_exponent)
                : p.speed_ms;
  };
  const std::vector<std::string> iec_keys = {"rotor_diameter_m", "turbine_class", "turbulence_class", "hub_height_m"};
  auto reject_with = [&](const std::string& direct) {
    for (const auto& k : iec_keys)
      if (g.has(k)) g.error_at(k, "give either `" + direct + "` or the IEC class keys (rotor_diameter_m, ...), not both");
  };
  if (type == "step") {
    g.allow_only({"type", "start_time_s", "speed_change_mps"});
    gust.kind = aero::GustKind::step;
    gust.speed_change_ms = g.number("speed_change_mps");
  } else if (type == "ramp") {
    g.allow_only({"type", "start_time_s", "duration_s", "speed_change_mps"});
    gust.kind = aero::GustKind::ramp;
    gust.duration_s = g.positive("duration_s");
    gust.speed_change_ms = g.number("speed_change_mps");
  } else if (type == "eog") {
    g.allow_only({"type", "start_time_s", "period_s", "v_gust_mps", "rotor_diameter_m", "turbine_class",
                  "turbulence_class", "hub_height_m"});
    gust.kind = aero::GustKind::eog;
    gust.duration_s = g.positive("period_s", 10.5);  // IEC 61400-1 ed.3 6.3.2.2: T = 10.5 s
    if (g.has("v_gust_mps")) {
      reject_with("v_gust_mps");
      gust.speed_change_ms = g.non_negative("v_gust_mps", 0.0);
    } else {
      double z_hub = 0.0, v_hub = 0.0;
      hub(z_hub, v_hub);
      const double d = g.positive("rotor_diameter_m");
      const aero::IecClass c = read_iec_class(g, true);
      gust.speed_change_ms = aero::iec_eog_magnitude(v_hub, z_hub, d, c);
    }
  } else if (type == "edc") {
    g.allow_only({"type", "start_time_s", "period_s", "direction_change_deg", "sense", "rotor_diameter_m",
                  "turbulence_class", "hub_height_m"});
    gust.kind = aero::GustKind::edc;
    gust.duration_s = g.positive("period_s", 6.0);  // IEC 61400-1 ed.3 6.3.2.4: T = 6 s
    if (g.has("direction_change_deg")) {
      reject_with("direction_change_deg");
      if (g.has("sense")) g.error_at("sense", "the sign of direction_change_deg gives the sense; drop `sense`");
      const double th = g.number("direction_change_deg");
      if (std::abs(th) > 180.0) g.error_at("direction_change_deg", "must be within [-180, 180] degrees");
      gust.direction_change_rad = th * kDegToRad;
    } else {
      double z_hub = 0.0, v_hub = 0.0;
      hub(z_hub, v_hub);
      const double d = g.positive("rotor_diameter_m");
      const aero::IecClass c = read_iec_class(g, false);
      const std::string sense = g.choice("sense", {"positive", "negative"}, "positive");
      if (!(v_hub > 0.0)) g.error("the IEC direction change needs a wind speed > 0 at the hub");
      else gust.direction_change_rad = (sense == "negative" ? -1.0 : 1.0) * aero::iec_edc_magnitude(v_hub, z_hub, d, c);
    }
  }
  return gust;
}

aero::WindDefinition read_steady(const Node& n) {
  const std::size_t before = n.errors()->size();
  n.allow_only({"type", "speed_mps", "reference_height_m", "shear_exponent", "direction_deg", "upflow_deg",
                "surface_level_m", "gust"});
  const Frame f = read_frame(n);
  aero::SteadyWindParams p;
  p.direction_rad = f.direction_rad;
  p.upflow_rad = f.upflow_rad;
  p.surface_level_m = f.surface_level_m;
  p.speed_ms = n.number("speed_mps");
  if (p.speed_ms < 0.0)
    n.error_at("speed_mps", "must be >= 0, got " + n.raw()["speed_mps"].Scalar() + " (direction_deg gives the sense)");
  p.reference_height_m = n.positive("reference_height_m");
  p.shear_exponent = n.number("shear_exponent", 0.0);
  if (!(p.shear_exponent >= 0.0 && p.shear_exponent <= 1.0) && !std::isnan(p.shear_exponent))
    n.error_at("shear_exponent", "must be in [0, 1] (0 uniform, 0.2 IEC 61400-1 normal profile, 0.14 offshore)");
  aero::WindGust gust;
  if (auto g = n.optional_child("gust")) gust = read_gust(*g, p);
  if (gust.kind == aero::GustKind::step || gust.kind == aero::GustKind::ramp) {
    if (p.speed_ms + gust.speed_change_ms < 0.0)
      n.error_at("gust", "speed_change_mps takes the reference speed below zero");
  }
  if (n.errors()->size() != before) return {};  // reported with file and line
  (void)aero::SteadyWind(p, gust);  // its own checks: throws InputError if something slipped through
  return aero::SteadyWindDefinition{p, gust};
}

aero::WindDefinition read_turbsim(const Node& n, const std::string& case_file) {
  const std::size_t before = n.errors()->size();
  n.allow_only({"type", "file", "direction_deg", "upflow_deg", "surface_level_m", "out_of_grid"});
  const Frame f = read_frame(n);
  aero::FullFieldOptions o;
  o.direction_rad = f.direction_rad;
  o.upflow_rad = f.upflow_rad;
  o.surface_level_m = f.surface_level_m;
  o.out_of_grid = n.choice("out_of_grid", {"error", "clamp"}, "error") == "clamp" ? aero::OutOfGrid::clamp
                                                                                   : aero::OutOfGrid::error;
  const std::string file = n.text("file");
  if (file.empty()) return {};
  const fs::path path = fs::path(case_file).parent_path() / file;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    n.error_at("file", "cannot open TurbSim file '" + path.string() + "' (relative to the case file's folder)");
    return {};
  }
  try {
    TurbSimFile ts = read_turbsim_bts(path.string());  // read even after other errors: report them all
    if (n.errors()->size() != before) return {};
    auto data = std::make_shared<const aero::FullFieldData>(std::move(ts.field));
    (void)aero::FullFieldWind(data, o);  // checks the data and the options (InputError)
    return aero::FullFieldWindDefinition{file, std::move(data), o};
  } catch (const InputError& e) {
    n.error_at("file", e.what());
    return {};
  }
}

/// What a turbulent field takes from the rest of the case for its defaults (docs/wind.md).
struct TurbineContext {
  bool has_rotor = false, has_tower = false;
  double hub_height_m = 0.0, rotor_radius_m = 0.0, t_end_s = 0.0;
};

TurbineContext turbine_context(const coupling::SystemDefinition& sys) {
  TurbineContext c;
  c.t_end_s = sys.sim.t_end_s;
  c.has_tower = sys.tower.has_value();
  if (sys.tower && sys.rotor) {
    const structure::BeamModelInput& b = sys.tower->beam;
    c.has_rotor = true;
    c.hub_height_m = sys.sim.initial_displacement(2) + sys.tower->base_m.z() + (b.top_z_m - b.base_z_m) +
                     sys.rotor->drivetrain.apex_from_tower_top_m.z();
    c.rotor_radius_m = sys.rotor->rotor.hub_radius_m + sys.rotor->rotor.blade.length_m();
  }
  return c;
}

const std::vector<std::string> kTurbulentKeys = {
    "type", "speed_mps", "reference_height_m", "hub_height_m", "profile", "shear_exponent", "roughness_m",
    "turbulence_class", "ti", "turbulence_model", "turbine_class", "etm_c_mps", "seed", "grid", "coherence_cutoff",
    "direction_deg", "upflow_deg", "surface_level_m", "out_of_grid"};
const std::vector<std::string> kGridKeys = {"ny", "nz", "width_m", "height_m", "dt_s", "duration_s", "tower_points"};

/// `type: turbulent`. Without `ctx` (the first pass, before the rotor is read) only the keys are
/// checked; with it the defaults are filled and the field generated.
aero::WindDefinition read_turbulent(const Node& n, const TurbineContext* ctx) {
  const std::size_t before = n.errors()->size();
  n.allow_only(kTurbulentKeys);
  const Frame f = read_frame(n);
  aero::FullFieldOptions o;
  o.direction_rad = f.direction_rad;
  o.upflow_rad = f.upflow_rad;
  o.surface_level_m = f.surface_level_m;
  o.out_of_grid = n.choice("out_of_grid", {"error", "clamp"}, "error") == "clamp" ? aero::OutOfGrid::clamp
                                                                                   : aero::OutOfGrid::error;
  aero::TurbulenceSpec s;
  s.source = n.location("type") + ": wind (type: turbulent)";
  const std::string model = n.choice("turbulence_model", {"NTM", "ETM", "EWM1", "EWM50"}, "NTM");
  const aero::IecTurbulenceModel m = model == "ETM"    ? aero::IecTurbulenceModel::etm
                                     : model == "EWM1"  ? aero::IecTurbulenceModel::ewm1
                                     : model == "EWM50" ? aero::IecTurbulenceModel::ewm50
                                                        : aero::IecTurbulenceModel::ntm;
  aero::IecClass cls;
  if (m != aero::IecTurbulenceModel::ntm) {
    if (!n.has("turbine_class")) n.error_at("turbine_class", "required with turbulence_model " + model + " (I, II or III: V_ref)");
    const std::string tc = n.choice("turbine_class", {"I", "II", "III"}, "I");
    cls.v_ref_ms = tc == "II" ? 42.5 : tc == "III" ? 37.5 : 50.0;  // IEC 61400-1 ed.3 table 1
  } else if (n.has("turbine_class")) {
    (void)n.choice("turbine_class", {"I", "II", "III"}, "I");  // harmless with NTM: checked only
  }
  const bool ewm = m == aero::IecTurbulenceModel::ewm1 || m == aero::IecTurbulenceModel::ewm50;
  double ti = -1.0;
  if (n.has("ti")) {
    if (n.has("turbulence_class")) n.error_at("ti", "give either `ti` or `turbulence_class`, not both");
    if (m != aero::IecTurbulenceModel::ntm) n.error_at("ti", "an explicit intensity goes with turbulence_model NTM (the default) only");
    ti = n.number("ti");
    if (!(ti >= 0.0 && ti <= 1.0)) n.error_at("ti", "must be in [0, 1] (sigma_u / U at the hub; 0.15 = 15 %)");
  } else if (!ewm) {
    if (!n.has("turbulence_class")) n.error_at("turbulence_class", "required (A, B or C), or give `ti`");
    const std::string tu = n.choice("turbulence_class", {"A", "B", "C"}, "B");
    cls.i_ref = tu == "A" ? 0.16 : tu == "C" ? 0.12 : 0.14;  // IEC 61400-1 ed.3 table 1
  } else if (n.has("turbulence_class")) {
    (void)n.choice("turbulence_class", {"A", "B", "C"}, "B");
  }
  // Keys that go with one model only are read (and written back by check --print) with it.
  const double etm_c = n.has("etm_c_mps") || m == aero::IecTurbulenceModel::etm ? n.positive("etm_c_mps", 2.0) : 2.0;
  if (n.has("etm_c_mps") && m != aero::IecTurbulenceModel::etm) n.error_at("etm_c_mps", "goes with turbulence_model ETM only");
  s.profile = n.choice("profile", {"power_law", "log"}, "power_law") == "log" ? aero::MeanProfileKind::log
                                                                              : aero::MeanProfileKind::power_law;
  const double alpha0 = ewm ? 0.11 : 0.2;  // IEC 6.3.1.2 NWP; 6.3.2.1 EWM
  s.shear_exponent =
      n.has("shear_exponent") || s.profile != aero::MeanProfileKind::log ? n.number("shear_exponent", alpha0) : alpha0;
  if (!(s.shear_exponent >= 0.0 && s.shear_exponent <= 1.0) && !std::isnan(s.shear_exponent))
    n.error_at("shear_exponent", "must be in [0, 1] (0.2 IEC 61400-1 normal profile, 0.14 offshore, 0.11 EWM)");
  if (n.has("shear_exponent") && s.profile == aero::MeanProfileKind::log)
    n.error_at("shear_exponent", "goes with profile power_law; the log profile takes roughness_m");
  s.roughness_m = n.has("roughness_m") || s.profile == aero::MeanProfileKind::log ? n.positive("roughness_m", 0.03) : 0.03;
  if (n.has("roughness_m") && s.profile != aero::MeanProfileKind::log) n.error_at("roughness_m", "goes with profile: log");
  s.coherence_cutoff = n.positive("coherence_cutoff", 1e-4);
  if (!(s.coherence_cutoff < 0.1)) n.error_at("coherence_cutoff", "must be in (0, 0.1)");
  if (!n.has("seed")) n.error_at("seed", "required: the random phases take an explicit seed (0 .. 2^64 - 1)");
  s.seed = n.unsigned_integer("seed", 1);
  const bool speed_given = n.has("speed_mps");
  if (!speed_given && !ewm) n.error_at("speed_mps", "required: the mean speed at reference_height_m [m/s]");
  const double speed = speed_given ? n.number("speed_mps") : 0.0;
  if (speed_given && !(speed > 0.0))
    n.error_at("speed_mps", "must be > 0, got " + n.raw()["speed_mps"].Scalar() + " (direction_deg gives the sense)");
  const double hub_given = n.has("hub_height_m") ? n.positive("hub_height_m") : 0.0;
  const double ref_given = n.has("reference_height_m") ? n.positive("reference_height_m") : 0.0;
  std::optional<Node> g = n.optional_child("grid");
  if (g) {
    if (!g->is_map()) g->error("expected a mapping {ny, nz, width_m, height_m, dt_s, duration_s, tower_points}");
    else g->allow_only(kGridKeys);
  }
  auto gnum = [&](const char* k, double fallback) { return g && g->is_map() && g->has(k) ? g->positive(k) : fallback; };
  auto gint = [&](const char* k) {
    return g && g->is_map() && g->has(k) ? static_cast<int>(g->integer(k, 31, 2, 200)) : 31;
  };
  s.grid.ny = gint("ny");
  s.grid.nz = gint("nz");
  const double width = gnum("width_m", 0.0), height = gnum("height_m", 0.0);
  const double dt = gnum("dt_s", 0.05), duration = gnum("duration_s", 0.0);
  const bool tower_given = g && g->is_map() && g->has("tower_points");
  const bool tower = tower_given ? g->boolean("tower_points", false) : false;
  if (n.errors()->size() != before || !ctx) return {};

  // Second pass: defaults from the turbine and the run.
  const std::string no_rotor = " (the case has no rotor on a tower to take it from)";
  s.grid.hub_height_m = hub_given > 0.0 ? hub_given : ctx->hub_height_m;
  if (!(s.grid.hub_height_m > 0.0)) n.error_at("hub_height_m", "required" + no_rotor);
  s.reference_height_m = ref_given > 0.0 ? ref_given : s.grid.hub_height_m;
  // Grid: 1.15 rotor diameters square (the NREL 5 MW deck's 145 m for 126 m), at most as high as
  // the room below the hub allows (the bottom row 1 % of the hub height above the surface).
  s.grid.width_m = width > 0.0 ? width : 2.3 * ctx->rotor_radius_m;
  if (!(s.grid.width_m > 0.0)) n.error_at("grid", "width_m required" + no_rotor);
  s.grid.height_m = height > 0.0 ? height : std::min(s.grid.width_m, 1.98 * s.grid.hub_height_m);
  s.grid.dt_s = dt;
  s.grid.tower_points = tower_given ? tower : ctx->has_tower;
  if (n.errors()->size() != before) return {};
  s.reference_speed_ms = speed;
  if (!speed_given) {  // EWM: V_e50 or V_e1 at the hub (IEC 6.3.2.1), given at the reference height
    s.reference_speed_ms = 1.0;
    const double ratio = aero::mean_speed_at(s, s.grid.hub_height_m);
    s.reference_speed_ms = aero::iec_extreme_speed(m, cls) / ratio;
  }
  const double u_hub = aero::mean_speed_at(s, s.grid.hub_height_m);
  s.grid.duration_s = duration > 0.0 ? duration : ctx->t_end_s + s.grid.width_m / u_hub;  // InflowWind's convection allowance
  s.sigma_u_ms = ti >= 0.0 ? ti * u_hub
                 : m == aero::IecTurbulenceModel::etm ? aero::iec_etm_sigma1(u_hub, cls, etm_c)
                                                      : aero::iec_sigma1(m, u_hub, cls);
  try {
    auto data = std::make_shared<const aero::FullFieldData>(aero::generate_turbulence(s));
    (void)aero::FullFieldWind(data, o);
    return aero::FullFieldWindDefinition{"(generated: seed " + std::to_string(s.seed) + ")", std::move(data), o};
  } catch (const InputError& e) {
    n.error(e.what());
    return {};
  }
}

}  // namespace

aero::WindDefinition parse_wind(const Node& section, const std::string& case_file) {
  ErrorList* errs = section.errors();
  const std::size_t before = errs->size();
  if (!section.is_map()) {
    section.error("expected a mapping with `type: none | steady | turbsim | turbulent` (docs/wind.md)");
    return {};
  }
  const std::string type = section.choice("type", {"none", "steady", "turbsim", "turbulent"}, "");
  if (errs->size() != before) return {};  // missing or unknown type: its keys mean nothing yet
  aero::WindDefinition field;
  try {
    if (type == "none") section.allow_only({"type"});
    else if (type == "steady") field = read_steady(section);
    else if (type == "turbsim") field = read_turbsim(section, case_file);
    else if (type == "turbulent") field = read_turbulent(section, nullptr);  // keys only; complete_wind generates
  } catch (const InputError& e) {
    section.error(e.what());
  }
  if (errs->size() != before) return {};
  return field;
}

}  // namespace fowt::io

namespace fowt::io {

void complete_wind(const Node& section, coupling::SystemDefinition& sys) {
  if (!section.is_map() || !section.has("type") || section.raw()["type"].Scalar() != "turbulent") return;
  ErrorList* errs = section.errors();
  if (!errs->empty()) return;  // the first pass (or another section) reported: nothing to build on
  const TurbineContext ctx = turbine_context(sys);
  try {
    sys.wind = read_turbulent(section, &ctx);
  } catch (const InputError& e) {
    section.error(e.what());
  }
}

}  // namespace fowt::io
