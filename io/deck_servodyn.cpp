// ServoDyn -> rotor.controller and the generator efficiency (docs/openfast_import.md, "ServoDyn").
#include <cctype>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {

/// VSContrl 0 (no torque controller) and PCMode 0 (the blades held at BlPitch): the generator on the
/// grid, GenModel 1 (simple induction generator) or 2 (Thevenin equivalent), as `rotor.generator`
/// (control/induction_generator.hpp), with ServoDyn's own checks of its keys.
void map_generator(const DeckFile& sd, Context& c) {
  const DeckValue gm = sd.get("GenModel");
  const long model = sd.integer("GenModel");
  auto positive = [&](const char* k) {
    const double v = sd.number(k);
    if (!(v > 0.0)) sd.fail(sd.get(k).line, k, "expected > 0 (GenModel " + std::to_string(model) + "), got " + num(v));
    return v;
  };
  // On line from the start and all through the run: ServoDyn's start and stop by time or speed.
  if (sd.flag("GenTiStr") && sd.number("TimGenOn") > 0.0)
    c.refuse(sd.get("TimGenOn"), "a generator put on line after the start is not mapped (fowtsim's is on from t = 0)");
  if (!sd.flag("GenTiStr")) c.refuse(sd.get("GenTiStr"), "a generator put on line at a speed (SpdGenOn) is not mapped (fowtsim's is on from t = 0)");
  if (sd.flag("GenTiStp") && sd.number("TimGenOf") < c.t_end_s)
    c.refuse(sd.get("TimGenOf"), "a generator taken off line during the run is not mapped");
  if (!sd.flag("GenTiStp")) c.refuse(sd.get("GenTiStp"), "a generator taken off line when its power falls to 0 is not mapped");
  std::string l;
  if (model == 1) {
    const double por = sd.number("SIG_PORt");
    if (!(por >= 1.0)) sd.fail(sd.get("SIG_PORt").line, "SIG_PORt", "expected >= 1 (the pull-out over the rated torque), got " + num(por));
    l = "  generator: {type: simple_induction, synchronous_speed_rpm: " + num(positive("SIG_SySp")) +
        ", rated_slip_percent: " + num(positive("SIG_SlPc")) + ", rated_torque: " + num(positive("SIG_RtTq")) +
        ", pullout_ratio: " + num(por) + "}" +
        src(sd, gm.line, "GenModel 1 (VSContrl 0); SIG_SlPc, SIG_SySp, SIG_RtTq, SIG_PORt lines " + std::to_string(sd.get("SIG_SlPc").line) + "-" +
                             std::to_string(sd.get("SIG_PORt").line));
  } else if (model == 2) {
    const long poles = sd.integer("TEC_NPol");
    if (poles <= 0 || poles % 2 != 0) sd.fail(sd.get("TEC_NPol").line, "TEC_NPol", "expected an even number > 0, got " + std::to_string(poles));
    l = "  generator: {type: thevenin, line_frequency_hz: " + num(positive("TEC_Freq")) + ", poles: " + std::to_string(poles) +
        ", stator_resistance: " + num(positive("TEC_SRes")) + ", rotor_resistance: " + num(positive("TEC_RRes")) +
        ", line_voltage: " + num(positive("TEC_VLL")) + ", stator_leakage_reactance: " + num(positive("TEC_SLR")) +
        ", rotor_leakage_reactance: " + num(positive("TEC_RLR")) + ", magnetizing_reactance: " + num(positive("TEC_MR")) + "}" +
        src(sd, gm.line, "GenModel 2 (VSContrl 0); TEC_Freq..TEC_MR lines " + std::to_string(sd.get("TEC_Freq").line) + "-" +
                             std::to_string(sd.get("TEC_MR").line));
  } else {
    if (model == 3) c.refuse(gm, "a user-defined generator (UserGen) is not supported");
    else sd.fail(gm.line, "GenModel", "expected 1 (simple induction), 2 (Thevenin) or 3 (user-defined), got " + std::to_string(model));
    return;
  }
  if (c.rotor) {
    c.out.add("rotor", l);
    return;
  }
  // CompAero 0: fowtsim has no rotor without aerodynamics (the RNA is a rigid mass): the generator
  // has nothing to act on.
  c.generator_without_rotor = gm.where() + " = " + std::to_string(model) + " (the generator on the grid)";
}

}  // namespace

void map_servodyn(const DeckFile& sd, const DeckFile& /*ed*/, Context& c) {
  const long pc = sd.integer("PCMode"), vs = sd.integer("VSContrl");
  for (const std::string& n : sd.out_list("OutList")) c.out.add("channels", n + "|" + sd.name());
  c.out.add("drivetrain", "    generator_efficiency: " + numc(sd.number("GenEff") / 100.0) + src(sd.get("GenEff")) + " / 100");
  if (sd.integer("YCMode") != 0) c.refuse(sd.get("YCMode"), "yaw control is not supported");
  if (sd.integer("HSSBrMode") != 0) c.refuse(sd.get("HSSBrMode"), "an HSS brake model is not mapped yet");
  if (sd.has("AfCmode") && sd.integer("AfCmode") != 0) c.refuse(sd.get("AfCmode"), "airfoil (flap) control is not supported");
  for (const char* k : {"NumBStC", "NumNStC", "NumTStC", "NumSStC"})
    if (sd.has(k) && sd.integer(k) != 0) c.refuse(sd.get(k), "structural controllers (StC) are not supported");
  for (const char* k : {"CompNTMD", "CompTTMD"})
    if (sd.has(k) && sd.flag(k)) c.refuse(sd.get(k), "tuned mass dampers are not supported");
  if (pc != 0 && pc != 5) c.refuse(sd.get("PCMode"), "only no pitch control (0) or a Bladed-style library (5) are supported");
  if (vs != 0 && vs != 5) c.refuse(sd.get("VSContrl"), "only a Bladed-style library (5) is supported for the torque");
  if (pc != 5 || vs != 5) {
    if (pc == 0 && vs == 0) map_generator(sd, c);
    else if ((pc == 5) != (vs == 5)) c.refuse(sd.get("PCMode"), "pitch and torque must both come from the library (PCMode 5, VSContrl 5)");
    return;
  }
  const DeckValue lib = sd.get("DLL_FileName");
  std::string stem = std::filesystem::path(lib.values.front()).stem().string();
  for (char& ch : stem) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (stem == "discon_oc3hywind") {
    // r-test 5MW_Baseline/ServoData/DISCON_OC3: the NREL 5 MW baseline controller with the gains
    // detuned for floating platforms (Jonkman 2010), = fowtsim's preset (data/nrel5mw/README.md).
    c.out.add("rotor", "  controller: {type: baseline, preset: nrel5mw_oc3_floating}" + src(lib) +
                           " (the NREL 5 MW OC3 floating baseline controller, rebuilt in fowtsim)");
    c.notes.push_back(lib.where() + ": " + lib.values.front() +
                      " is the NREL 5 MW floating baseline controller: fowtsim's preset nrel5mw_oc3_floating is used");
    return;
  }
  if (stem == "discon") {
    c.out.add("rotor", "  controller: {type: baseline, preset: nrel5mw_land}" + src(lib) +
                           " (the NREL 5 MW land-based baseline controller, rebuilt in fowtsim)");
    c.notes.push_back(lib.where() + ": " + lib.values.front() + " is the NREL 5 MW baseline controller: fowtsim's preset nrel5mw_land is used");
    return;
  }
  const std::filesystem::path p = c.resolve(sd, lib.values.front());
  if (!std::filesystem::is_regular_file(p)) {
    c.refuse(lib, "the controller library does not exist (looked for " + p.string() + ")");
    return;
  }
  std::string line = "  controller: {type: discon, library: " + c.rel(p) + ", procedure: " + sd.text("DLL_ProcName");
  const DeckValue in = sd.get("DLL_InFile");
  const std::filesystem::path inp = c.resolve(sd, in.values.front());
  if (std::filesystem::is_regular_file(inp)) line += ", in_file: " + c.rel(inp);
  const std::string dt = sd.text("DLL_DT");
  if (dt != "default" && dt != "DEFAULT" && dt != "Default") line += ", interval: " + num(sd.number("DLL_DT"));
  c.out.add("rotor", line + "}" + src(lib));
}

}  // namespace fowt::io::deck
