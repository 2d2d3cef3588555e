/// \file The `wind:` section of a case file (docs/wind.md).
#include "io/case_wind.hpp"

#include <cmath>
#include <filesystem>

#include "aero/full_field_wind.hpp"
#include "aero/steady_wind.hpp"
#include "aero/wind_gust.hpp"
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

}  // namespace

aero::WindDefinition parse_wind(const Node& section, const std::string& case_file) {
  ErrorList* errs = section.errors();
  const std::size_t before = errs->size();
  if (!section.is_map()) {
    section.error("expected a mapping with `type: none | steady | turbsim` (docs/wind.md)");
    return {};
  }
  const std::string type = section.choice("type", {"none", "steady", "turbsim"}, "");
  if (errs->size() != before) return {};  // missing or unknown type: its keys mean nothing yet
  aero::WindDefinition field;
  try {
    if (type == "none") section.allow_only({"type"});
    else if (type == "steady") field = read_steady(section);
    else if (type == "turbsim") field = read_turbsim(section, case_file);
  } catch (const InputError& e) {
    section.error(e.what());
  }
  if (errs->size() != before) return {};
  return field;
}

}  // namespace fowt::io
