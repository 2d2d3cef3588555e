// ServoDyn -> rotor.controller and the generator efficiency (docs/openfast_import.md, "ServoDyn").
#include <cctype>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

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
    if (pc == 0 && vs == 0) c.refuse(sd.get("VSContrl"), "no torque control (VSContrl 0, an induction generator) is not supported");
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
