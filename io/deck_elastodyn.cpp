// ElastoDyn main file -> tower (table, geometry, RNA), platform structural mass, initial conditions,
// drivetrain ratio and generator inertia (docs/openfast_import.md, "ElastoDyn").
#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {

/// The values of KEY(1..n) must agree (fowtsim has one per rotor): returns KEY(1)'s.
double same_per_blade(const DeckFile& ed, const std::string& key, int n, Context& c) {
  const std::string k1 = key + "(1)";
  const double v = ed.number(k1);
  for (int b = 2; b <= n; ++b) {
    const std::string kb = key + "(" + std::to_string(b) + ")";
    if (ed.has(kb) && ed.number(kb) != v) c.refuse(ed.get(kb), "differs from " + k1 + ": fowtsim has one value for all blades");
  }
  return v;
}

}  // namespace

void map_elastodyn(const DeckFile& /*fst*/, const DeckFile& ed, Context& c) {
  // Degrees of freedom.
  // The blade DOFs: flap 1, flap 2 and edge 1 together are fowtsim's elastic blades (rotor.blades);
  // `--allow rigid_blades` keeps the blades rigid anyway.
  const bool fl1 = ed.flag("FlapDOF1"), fl2 = ed.flag("FlapDOF2"), edg = ed.flag("EdgeDOF");
  bool elastic = false;
  if (fl1 || fl2 || edg) {
    const DeckValue& first = ed.get(fl1 ? "FlapDOF1" : fl2 ? "FlapDOF2" : "EdgeDOF");
    if (c.opt.allow.count("rigid_blades")) {
      for (const char* k : {"FlapDOF1", "FlapDOF2", "EdgeDOF"})
        if (ed.flag(k)) c.approximate("rigid_blades", ed.get(k), "the blades are rigid in fowtsim");
    } else if (fl1 && fl2 && edg)
      elastic = true;
    else
      c.approximate("rigid_blades", first,
                    "fowtsim's elastic blades have flap 1, flap 2 and edge 1 together, not a subset of them: rigid blades");
  }
  if (ed.has("PitchDOF") && ed.flag("PitchDOF")) c.refuse(ed.get("PitchDOF"), "pitch-actuator DOF not supported");
  if (ed.flag("DrTrDOF"))
    c.approximate("rigid_drivetrain", ed.get("DrTrDOF"), "the drivetrain is torsionally rigid in fowtsim");
  if (!ed.flag("GenDOF")) c.refuse(ed.get("GenDOF"), "a fixed rotor speed (GenDOF False) is not supported");
  if (ed.flag("YawDOF"))
    c.approximate("fixed_yaw", ed.get("YawDOF"), "the nacelle yaw is fixed at NacYaw in fowtsim (no yaw DOF)");
  if (ed.number("NacYaw") != 0.0) c.refuse(ed.get("NacYaw"), "a nacelle yaw other than 0 is not supported");
  const bool fa1 = ed.flag("TwFADOF1"), fa2 = ed.flag("TwFADOF2"), ss1 = ed.flag("TwSSDOF1"), ss2 = ed.flag("TwSSDOF2");
  if (fa2 && !fa1) c.refuse(ed.get("TwFADOF2"), "a second fore-aft tower mode without the first is not supported");
  if (ss2 && !ss1) c.refuse(ed.get("TwSSDOF2"), "a second side-side tower mode without the first is not supported");
  static const char* const pdof[] = {"PtfmSgDOF", "PtfmSwDOF", "PtfmHvDOF", "PtfmRDOF", "PtfmPDOF", "PtfmYDOF"};
  static const char* const pname[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::string dofs;
  int nfree = 0;
  for (int i = 0; i < 6; ++i)
    if (ed.flag(pdof[i])) {
      dofs += std::string(nfree++ ? ", " : "") + pname[i];
    }
  if (nfree < 6) c.out.add("simulation", "  dofs: [" + dofs + "]" + src(ed, ed.get("PtfmSgDOF").line, "PtfmSgDOF..PtfmYDOF"));

  // Geometry and masses of the turbine.
  const long nbl = ed.integer("NumBl");
  if (nbl != 3 && nbl != 2) ed.fail(ed.get("NumBl").line, "NumBl", "expected 2 or 3");
  const int nb = static_cast<int>(nbl);
  for (int b = 1; b <= nb; ++b) {
    const std::string k = "TipMass(" + std::to_string(b) + ")";
    if (ed.has(k) && ed.number(k) != 0.0) c.refuse(ed.get(k), "tip-brake masses are not supported");
  }
  if (ed.number("YawBrMass") != 0.0) c.refuse(ed.get("YawBrMass"), "a yaw-bearing mass is not supported");
  if (ed.number("NacCMyn") != 0.0) c.refuse(ed.get("NacCMyn"), "a lateral nacelle CM offset is not supported");
  if (ed.number("GBoxEff") != 100.0) c.refuse(ed.get("GBoxEff"), "a gearbox efficiency other than 100 % is not supported");
  for (const char* k : {"PtfmXYIner", "PtfmYZIner", "PtfmXZIner"})
    if (ed.has(k) && ed.number(k) != 0.0) c.refuse(ed.get(k), "platform products of inertia are not mapped yet");
  if (ed.number("PtfmRefzt") != 0.0) c.refuse(ed.get("PtfmRefzt"), "a platform reference point off the still-water level is not supported");
  for (const char* k : {"PtfmRefxt", "PtfmRefyt"})
    if (ed.has(k) && ed.number(k) != 0.0) c.refuse(ed.get(k), "a platform reference point off the platform axis is not supported");
  if (ed.has("Furling") && ed.flag("Furling")) c.refuse(ed.get("Furling"), "furling is not supported");

  const double tower_ht = ed.number("TowerHt"), tower_bs = ed.number("TowerBsHt");
  if (!(tower_ht > tower_bs)) ed.fail(ed.get("TowerHt").line, "TowerHt", "expected above TowerBsHt (" + num(tower_bs) + " m)");
  const std::filesystem::path twr = c.data_file(ed, "TwrFile");
  const std::filesystem::path bld = c.data_file(ed, "BldFile(1)");
  for (int b = 2; b <= nb; ++b) {
    const std::string k = "BldFile(" + std::to_string(b) + ")";
    if (ed.has(k) && c.resolve(ed, ed.text(k)) != c.resolve(ed, ed.text("BldFile(1)")))
      c.refuse(ed.get(k), "differs from BldFile(1): fowtsim has one blade for the rotor");
  }
  auto T = [&](const std::string& l) { c.out.add("tower", l); };
  T("  table: " + c.rel(twr) + src(ed.get("TwrFile")));
  T("  height: " + numc(tower_ht - tower_bs) + src(ed, ed.get("TowerHt").line, "TowerHt - TowerBsHt (line " + std::to_string(ed.get("TowerBsHt").line) + ")"));
  T("  base: [0, 0, " + num(tower_bs) + "]" + src(ed.get("TowerBsHt")));
  T("  n_elements: " + std::to_string(ed.integer("TwrNodes")) + src(ed.get("TwrNodes")));
  T("  modes: {fore_aft: " + std::to_string(int(fa1) + int(fa1 && fa2)) + ", side_side: " + std::to_string(int(ss1) + int(ss1 && ss2)) + "}" +
    src(ed, ed.get("TwFADOF1").line, "TwFADOF1, TwFADOF2, TwSSDOF1, TwSSDOF2"));
  T("  rna:");
  T("    elastodyn:");
  auto E = [&](const std::string& yk, const std::string& key) { T("      " + yk + ": " + num(ed.number(key)) + src(ed.get(key))); };
  E("twr2shft", "Twr2Shft");
  E("overhang", "OverHang");
  E("shaft_tilt_deg", "ShftTilt");
  T("      precone_deg: " + num(same_per_blade(ed, "PreCone", nb, c)) + src(ed.get("PreCone(1)")));
  T("      n_blades: " + std::to_string(nb) + src(ed.get("NumBl")));
  T("      blade_file: " + c.rel(bld) + src(ed.get("BldFile(1)")));
  E("hub_radius", "HubRad");
  E("tip_radius", "TipRad");
  E("hub_mass", "HubMass");
  E("hub_cm", "HubCM");
  E("hub_inertia", "HubIner");
  E("nacelle_mass", "NacMass");
  T("      nacelle_cm: [" + num(ed.number("NacCMxn")) + ", " + num(ed.number("NacCMyn")) + ", " + num(ed.number("NacCMzn")) + "]" +
    src(ed, ed.get("NacCMxn").line, "NacCMxn, NacCMyn, NacCMzn"));
  E("nacelle_yaw_inertia", "NacYIner");

  // The platform's structural mass (HydroDyn's filled members add the ballast: io/deck_hydrodyn.cpp).
  const double pm = ed.number("PtfmMass");
  if (pm < 0) ed.fail(ed.get("PtfmMass").line, "PtfmMass", "expected >= 0");
  if (pm > 0)
    c.out.add("platform_masses", "    - {name: platform, mass: " + num(pm) + ", cog: [" + num(ed.number("PtfmCMxt")) + ", " +
                                     num(ed.number("PtfmCMyt")) + ", " + num(ed.number("PtfmCMzt")) + "], inertia: [" +
                                     num(ed.number("PtfmRIner")) + ", " + num(ed.number("PtfmPIner")) + ", " +
                                     num(ed.number("PtfmYIner")) + "]}" +
                                     src(ed, ed.get("PtfmMass").line, "PtfmMass; PtfmCM*t lines " + std::to_string(ed.get("PtfmCMxt").line) + "-" +
                                                  std::to_string(ed.get("PtfmCMzt").line) + "; PtfmR/P/YIner lines " +
                                                  std::to_string(ed.get("PtfmRIner").line) + "-" + std::to_string(ed.get("PtfmYIner").line)));

  // Initial conditions (absolute, as ElastoDyn reads them).
  static const char* const ikey[] = {"PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw", "TTDspFA", "TTDspSS"};
  static const char* const iname[] = {"surge", "sway", "heave", "roll_deg", "pitch_deg", "yaw_deg", "tower_fa", "tower_ss"};
  for (int i = 0; i < 8; ++i)
    if (ed.number(ikey[i]) != 0.0) c.out.add("simulation_initial", "    " + std::string(iname[i]) + ": " + num(ed.number(ikey[i])) + src(ed.get(ikey[i])));
  for (const char* k : {"OoPDefl", "IPDefl"})
    if (ed.number(k) != 0.0) {
      if (elastic) c.notes.push_back(ed.get(k).where() + ": the elastic blades start from their static deflection instead");
      else c.approximate("rigid_blades", ed.get(k), "an initial blade deflection is dropped with rigid blades");
    }
  if (elastic) {
    c.out.add("rotor_blades", "    model: elastic" + src(ed, ed.get("FlapDOF1").line, "FlapDOF1, FlapDOF2, EdgeDOF"));
    c.out.add("rotor_blades", "    n_nodes: " + std::to_string(ed.integer("BldNodes")) + src(ed.get("BldNodes")));
  }
  if (ed.number("Azimuth") != 0.0) c.refuse(ed.get("Azimuth"), "an initial azimuth other than 0 is not mapped yet");
  const double rpm = ed.number("RotSpeed");
  if (rpm < 0) ed.fail(ed.get("RotSpeed").line, "RotSpeed", "expected >= 0 rpm");
  c.out.add("rotor_initial", "    rotor_speed_rpm: " + num(rpm) + src(ed.get("RotSpeed")));
  c.out.add("rotor_initial", "    pitch_deg: " + num(same_per_blade(ed, "BlPitch", nb, c)) + src(ed.get("BlPitch(1)")));
  c.out.add("drivetrain", "    gearbox_ratio: " + num(ed.number("GBRatio")) + src(ed.get("GBRatio")));
  c.out.add("drivetrain", "    generator_inertia: " + num(ed.number("GenIner")) + src(ed.get("GenIner")));

  for (const std::string& n : ed.out_list("OutList")) c.out.add("channels", n + "|" + ed.name());
}

}  // namespace fowt::io::deck
