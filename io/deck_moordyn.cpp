// MoorDyn v2 (and v1's CONNECTION PROPERTIES) -> mooring, model lumped_mass: line types, the lines
// between a Fixed (anchor) and a Vessel (fairlead) point, seabed contact (docs/openfast_import.md).
#include <map>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {

bool has_section(const DeckFile& md, const std::string& title) {
  for (const std::string& l : md.lines())
    if (l.rfind("--", 0) == 0 && lower(l).find(lower(title)) != std::string::npos) return true;
  return false;
}

struct Point {
  std::string att;
  double x, y, z;
  int line;
};

}  // namespace

void map_moordyn(const DeckFile& fst, const DeckFile& md, Context& c) {
  auto M = [&](const std::string& l) { c.out.add("mooring", l); };
  for (const char* s : {"RODS", "BODIES", "FAILURE", "EXTERNAL LOADS"})
    if (has_section(md, s) && !md.section(s, 2).empty()) c.refuse(DeckValue{{s}, md.name(), s, 0}, "MoorDyn rods, bodies, failures and external loads are not supported");
  const auto types = md.section("LINE TYPES", 2);
  if (types.empty()) md.fail(0, "LINE TYPES", "no line type");
  M("  model: lumped_mass  # " + md.name() + ": MoorDyn's lumped-mass lines");
  M("  line_types:");
  std::map<std::string, int> type_line;
  double zeta = 0;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const auto& r = types[i];
    if (r.second.size() < 10) md.fail(r.first, "LINE TYPES", "expected Name Diam MassDen EA BA/-zeta EI Cd Ca CdAx CaAx");
    const double d = row_number(md, r, 1, "Diam"), m = row_number(md, r, 2, "MassDen"), ea = row_number(md, r, 3, "EA"), ba = row_number(md, r, 4, "BA/-zeta"),
                 ei = row_number(md, r, 5, "EI");
    if (!(d > 0)) md.fail(r.first, "Diam", "expected > 0 m");
    if (!(ea > 0)) md.fail(r.first, "EA", "expected > 0 N");
    if (ei != 0.0) c.refuse(DeckValue{{r.second[5]}, md.name(), "EI", r.first}, "bending stiffness is not supported");
    if (i == 0) zeta = ba;
    else if (ba != zeta) c.refuse(DeckValue{{r.second[4]}, md.name(), "BA/-zeta", r.first}, "fowtsim has one internal damping for all line types");
    type_line[r.second[0]] = r.first;
    M("    - {name: " + r.second[0] + ", diameter: " + num(d) + ", mass_per_length: " + num(m) + ", ea: " + num(ea) + ", cd: " +
      num(row_number(md, r, 6, "Cd")) + ", ca: " + num(row_number(md, r, 7, "Ca")) + ", cd_axial: " + num(row_number(md, r, 8, "CdAx")) +
      ", ca_axial: " + num(row_number(md, r, 9, "CaAx")) + "}" + src(md, r.first, "line type " + r.second[0]));
  }
  M("  internal_damping: " + num(zeta) + src(md, types.front().first, "BA/-zeta"));
  const std::string ptitle = has_section(md, "POINTS") ? "POINTS" : "CONNECTION PROPERTIES";
  std::map<std::string, Point> pts;
  for (const auto& r : md.section(ptitle, 2)) {
    if (r.second.size() < 5) md.fail(r.first, ptitle, "expected ID Attachment X Y Z M V ...");
    Point p{lower(r.second[1]), row_number(md, r, 2, "X"), row_number(md, r, 3, "Y"), row_number(md, r, 4, "Z"), r.first};
    if (r.second.size() >= 7 && (row_number(md, r, 5, "M") != 0.0 || row_number(md, r, 6, "V") != 0.0))
      c.refuse(DeckValue{{r.second[5]}, md.name(), "M/V", r.first}, "point masses and volumes on a line's end are not supported");
    pts[r.second[0]] = p;
  }
  const auto lines = md.section("LINES", 2);
  if (lines.empty()) md.fail(0, "LINES", "no line");
  M("  lines:");
  long nseg = -1;
  bool same = true;
  std::vector<std::string> out;
  for (const auto& r : lines) {
    if (r.second.size() < 6) md.fail(r.first, "LINES", "expected ID LineType AttachA AttachB UnstrLen NumSegs");
    if (!type_line.count(r.second[1])) md.fail(r.first, "LineType", "no line type '" + r.second[1] + "' in LINE TYPES");
    for (int e : {2, 3})
      if (!pts.count(r.second[static_cast<std::size_t>(e)]))
        md.fail(r.first, e == 2 ? "AttachA" : "AttachB", "no point '" + r.second[static_cast<std::size_t>(e)] + "' in " + ptitle);
    const Point& a = pts[r.second[2]];
    const Point& b = pts[r.second[3]];
    const Point* anchor = nullptr;
    const Point* fair = nullptr;
    for (const Point* p : {&a, &b}) {
      if (p->att == "fixed" || p->att == "anchor") anchor = p;
      else if (p->att == "vessel" || p->att == "coupled") fair = p;
    }
    if (!anchor || !fair) {
      c.refuse(DeckValue{{r.second[0]}, md.name(), "line", r.first}, "only lines from a Fixed point to a Vessel point are supported (no free points yet)");
      continue;
    }
    const double len = row_number(md, r, 4, "UnstrLen");
    if (!(len > 0)) md.fail(r.first, "UnstrLen", "expected > 0 m");
    double segs = row_number(md, r, 5, "NumSegs");
    if (segs < 1 || segs != static_cast<long>(segs)) md.fail(r.first, "NumSegs", "expected a whole number >= 1");
    if (nseg < 0) nseg = static_cast<long>(segs);
    else if (nseg != static_cast<long>(segs)) same = false;
    out.push_back("    - {name: line" + r.second[0] + ", anchor: [" + num(anchor->x) + ", " + num(anchor->y) + ", " + num(anchor->z) + "], fairlead: [" +
                  num(fair->x) + ", " + num(fair->y) + ", " + num(fair->z) + "], segments: [{type: " + r.second[1] + ", length: " + num(len) +
                  ", n_elements: " + std::to_string(static_cast<long>(segs)) + "}]}" +
                  src(md, r.first, "line " + r.second[0] + " (points :" + std::to_string(anchor->line) + ", :" + std::to_string(fair->line) + ")"));
  }
  (void)same;
  for (const std::string& l : out) M(l);
  for (const char* k : {"kBot", "cBot"})
    if (md.has(k)) M(std::string("  ") + (lower(k) == "kbot" ? "seabed_stiffness: " : "seabed_damping: ") + num(md.number(k)) + src(md.get(k)));
  if (md.has("TmaxIC")) M("  relaxation_time: " + num(md.number("TmaxIC")) + src(md.get("TmaxIC")));
  if (md.has("WtrDpth") && md.text("WtrDpth") != "default" && md.number("WtrDpth") != fst.number("WtrDpth"))
    md.fail(md.get("WtrDpth").line, "WtrDpth", "differs from the .fst's WtrDpth (" + fst.text("WtrDpth") + ")");
  for (const auto& r : md.section("OUTPUTS", 0))
    for (const std::string& n : r.second) c.out.add("channels", n + "|" + md.name());
}

}  // namespace fowt::io::deck
