// MAP++ -> mooring, model quasi_static: the line dictionary, the lines between a fix (anchor) and a
// Vessel (fairlead) node, and the solver option `repeat` (copies of the lines turned about z); MAP's
// seabed friction CB per line type (docs/openfast_import.md, "MAP++").
#include <cmath>
#include <map>
#include <set>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {

struct Node {
  std::string type;  // fix, vessel, connect
  double x, y, z;
  int line;
};

}  // namespace

void map_map(const DeckFile& fst, const DeckFile& mp, Context& c) {
  auto M = [&](const std::string& l) { c.out.add("mooring", l); };
  const double depth = fst.number("WtrDpth");
  const auto types = mp.section("LINE DICTIONARY", 2);
  if (types.empty()) mp.fail(0, "LINE DICTIONARY", "no line type");
  M("  model: quasi_static  # " + mp.name() + ": MAP++'s quasi-static catenary lines");
  std::vector<std::string> type_lines;
  std::map<std::string, double> friction;
  for (const auto& r : types) {
    if (r.second.size() < 9) mp.fail(r.first, "LINE DICTIONARY", "expected LineType Diam MassDenInAir EA CB CIntDamp Ca Cdn Cdt");
    const double d = row_number(mp, r, 1, "Diam"), m = row_number(mp, r, 2, "MassDenInAir"), ea = row_number(mp, r, 3, "EA"), cb = row_number(mp, r, 4, "CB");
    if (!(d > 0)) mp.fail(r.first, "Diam", "expected > 0 m");
    if (!(m > 0)) mp.fail(r.first, "MassDenInAir", "expected > 0 kg/m");
    if (!(ea > 0)) mp.fail(r.first, "EA", "expected > 0 N");
    if (cb < 0) mp.fail(r.first, "CB", "expected >= 0 (the seabed friction coefficient)");
    friction[r.second[0]] = cb;
    type_lines.push_back("    - {name: " + r.second[0] + ", diameter: " + num(d) + ", mass_per_length: " + num(m) + ", ea: " + num(ea) + "}" +
                         src(mp, r.first, "line type " + r.second[0] + " (CIntDamp, Ca, Cdn, Cdt: MAP's quasi-static lines do not use them)"));
  }
  M("  line_types:");
  for (const std::string& l : type_lines) M(l);

  std::map<std::string, Node> nodes;
  for (const auto& r : mp.section("NODE PROPERTIES", 2)) {
    if (r.second.size() < 7) mp.fail(r.first, "NODE PROPERTIES", "expected Node Type X Y Z M B FX FY FZ");
    const std::string type = lower(r.second[1]);
    if (type != "fix" && type != "vessel" && type != "connect") mp.fail(r.first, "Type", "expected fix, vessel or connect, got '" + r.second[1] + "'");
    double z = 0;
    if (lower(r.second[4]) == "depth") z = -depth;
    else z = row_number(mp, r, 4, "Z");
    const double nm = row_number(mp, r, 5, "M"), nb = row_number(mp, r, 6, "B");
    if (nm != 0.0 || nb != 0.0) c.refuse(DeckValue{{r.second[5]}, mp.name(), "M/B", r.first}, "clump masses and buoys on MAP nodes are not mapped yet");
    if (nodes.count(r.second[0])) mp.fail(r.first, "Node", "node " + r.second[0] + " given twice");
    nodes[r.second[0]] = Node{type, row_number(mp, r, 2, "X"), row_number(mp, r, 3, "Y"), z, r.first};
  }

  // Solver options: `repeat A1 A2 ...` copies every line turned by each angle [deg] about z; the
  // solver's tolerances and iteration settings are MAP's own and have no fowtsim meaning.
  std::vector<double> repeat = {0.0};
  int repeat_line = 0;
  static const std::set<std::string> solver_only = {"help", "inner_ftol", "inner_gtol", "inner_xtol", "inner_max_its", "outer_tol",
                                                    "outer_max_its", "outer_epsilon", "outer_bd", "outer_cd", "outer_fd", "pg_cooked",
                                                    "integration_dt", "kb_default", "cb_default", "krylov_accelerator", "powell",
                                                    "seg_size", "wave_kinematics"};
  for (const auto& r : mp.section("SOLVER OPTIONS", 2)) {
    if (r.second.empty()) continue;
    const std::string o = lower(r.second[0]);
    if (o == "repeat") {
      repeat_line = r.first;
      for (std::size_t i = 1; i < r.second.size(); ++i) repeat.push_back(row_number(mp, r, i, "repeat"));
    } else if (o == "ref_position") {
      for (std::size_t i = 1; i < r.second.size(); ++i)
        if (row_number(mp, r, i, "ref_position") != 0.0) c.refuse(DeckValue{{r.second[i]}, mp.name(), "ref_position", r.first}, "a MAP reference position off the origin is not mapped yet");
    } else if (o == "lm_model") {
      c.refuse(DeckValue{{r.second[0]}, mp.name(), "lm_model", r.first}, "MAP's lumped-mass option is not mapped (use MoorDyn's deck for lumped-mass lines)");
    } else if (!solver_only.count(o)) {
      mp.fail(r.first, "SOLVER OPTIONS", "unknown MAP++ option '" + r.second[0] + "'");
    }
  }

  const auto lines = mp.section("LINE PROPERTIES", 2);
  if (lines.empty()) mp.fail(0, "LINE PROPERTIES", "no line");
  struct Out {
    std::string type;
    double ax, ay, az, fx, fy, fz, len;
    int line;
    std::string id;
    bool fair_out, anch_out;  ///< Flags tension_fair / tension_anch: MAP's outputs T[k] / T_a[k]
  };
  std::vector<Out> base;
  for (const auto& r : lines) {
    if (r.second.size() < 5) mp.fail(r.first, "LINE PROPERTIES", "expected Line LineType UnstrLen NodeAnch NodeFair Flags");
    if (!friction.count(r.second[1])) mp.fail(r.first, "LineType", "no line type '" + r.second[1] + "' in LINE DICTIONARY");
    for (int e : {3, 4})
      if (!nodes.count(r.second[static_cast<std::size_t>(e)]))
        mp.fail(r.first, e == 3 ? "NodeAnch" : "NodeFair", "no node '" + r.second[static_cast<std::size_t>(e)] + "' in NODE PROPERTIES");
    const Node& a = nodes[r.second[3]];
    const Node& f = nodes[r.second[4]];
    if (a.type != "fix" || f.type != "vessel") {
      c.refuse(DeckValue{{r.second[0]}, mp.name(), "line", r.first}, "only lines from a fix node to a Vessel node are mapped (no connect nodes yet)");
      continue;
    }
    const double len = row_number(mp, r, 2, "UnstrLen");
    if (!(len > 0)) mp.fail(r.first, "UnstrLen", "expected > 0 m");
    bool fair = false, anch = false;
    for (std::size_t q = 5; q < r.second.size(); ++q) {
      fair = fair || lower(r.second[q]) == "tension_fair";
      anch = anch || lower(r.second[q]) == "tension_anch";
    }
    base.push_back({r.second[1], a.x, a.y, a.z, f.x, f.y, f.z, len, r.first, r.second[0], fair, anch});
  }
  // One seabed friction for the whole system when the types agree, else per line.
  std::set<double> cbs;
  for (const Out& o : base) cbs.insert(friction[o.type]);
  if (cbs.size() == 1) M("  seabed_friction: " + num(*cbs.begin()) + src(mp, types.front().first, "CB"));
  M("  lines:");
  int k = 0;
  for (double ang : repeat)
    for (const Out& o : base) {
      ++k;
      // MAP turns a repeat clockwise seen from above (by -A about z): the r-test baselines say so
      // (5MW_OC4Semi_Linear.outb, `repeat 240 120`: its T[2] is the line whose anchor is at 180 deg,
      // the one that slackens as the platform surges to -x; README "The linearisation decks").
      const double t = -ang * 3.14159265358979323846 / 180.0, cs = std::cos(t), sn = std::sin(t);
      auto rot = [&](double x, double y) { return std::make_pair(cs * x - sn * y, sn * x + cs * y); };
      const auto A = rot(o.ax, o.ay);
      const auto F = rot(o.fx, o.fy);
      std::string l = "    - {name: line" + std::to_string(k) + ", type: " + o.type + ", anchor: [" + numc(A.first) + ", " + numc(A.second) + ", " +
                      num(o.az) + "], fairlead: [" + numc(F.first) + ", " + numc(F.second) + ", " + num(o.fz) + "], length: " + num(o.len);
      if (cbs.size() > 1) l += ", seabed_friction: " + num(friction[o.type]);
      l += "}" + src(mp, o.line, "line " + o.id + (ang != 0.0 ? ", turned " + num(ang) + " deg clockwise by repeat :" + std::to_string(repeat_line) : ""));
      M(l);
      // MAP's outputs of the line's flags (T[k], T_a[k] in OpenFAST's file): fowtsim's FAIRTENk, ANCHTENk.
      if (o.fair_out) c.out.add("channels", "FAIRTEN" + std::to_string(k) + "|" + mp.name());
      if (o.anch_out) c.out.add("channels", "ANCHTEN" + std::to_string(k) + "|" + mp.name());
    }
}

}  // namespace fowt::io::deck
