// HydroDyn -> platform.hull (members with OpenFAST's coefficient conventions, potential flow from
// WAMIT files), the ballast of filled members as rigid masses, platform.additional
// (docs/openfast_import.md, "HydroDyn"). Tables are read by their header's column names, so that
// the columns the versions added (MHstLMod, MSecGeom, MemberCb...) do not shift the others.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {

/// A table after the line of `key` (its count): header names, units, then the rows.
struct Table {
  const DeckFile* f = nullptr;
  std::string key;
  std::vector<std::string> cols;
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  int col(const std::string& name, bool required = true) const {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (lower(cols[i]) == lower(name)) return static_cast<int>(i);
    if (required) f->fail(f->get(key).line + 1, key, "the table's header has no column " + name);
    return -1;
  }
  double number(std::size_t r, const std::string& name) const {
    const auto& row = rows[r];
    const int c = col(name);
    double v = 0;
    if (static_cast<std::size_t>(c) >= row.second.size() || !openfast_text::parse_double(row.second[static_cast<std::size_t>(c)], v))
      f->fail(row.first, key, "column " + name + ": expected a finite number" +
                                  (static_cast<std::size_t>(c) < row.second.size() ? ", got '" + row.second[static_cast<std::size_t>(c)] + "'" : ", the row is short"));
    return v;
  }
  long id(std::size_t r, const std::string& name) const {
    const double v = number(r, name);
    if (v != std::floor(v)) f->fail(rows[r].first, key, "column " + name + ": expected a whole number");
    return static_cast<long>(v);
  }
  std::string text(std::size_t r, const std::string& name) const {
    const int c = col(name);
    if (static_cast<std::size_t>(c) >= rows[r].second.size()) f->fail(rows[r].first, key, "column " + name + ": the row is short");
    return rows[r].second[static_cast<std::size_t>(c)];
  }
};

Table table(const DeckFile& f, const std::string& key, long min_rows = 0) {
  Table t;
  t.f = &f;
  t.key = key;
  const long n = f.integer(key);
  if (n < min_rows) f.fail(f.get(key).line, key, "expected >= " + std::to_string(min_rows) + ", got " + std::to_string(n));
  const int hl = f.get(key).line;  // 1-based: the header is the next line
  if (static_cast<std::size_t>(hl) < f.lines().size()) {
    const std::string& h = f.lines()[static_cast<std::size_t>(hl)];
    std::string w;
    for (char ch : h + " ") {
      if (std::isspace(static_cast<unsigned char>(ch))) {
        if (!w.empty()) t.cols.push_back(w);
        w.clear();
      } else {
        w += ch;
      }
    }
  }
  t.rows = f.rows(key, n, 2);
  for (auto& r : t.rows) {  // a "!" starts a comment
    for (std::size_t i = 0; i < r.second.size(); ++i)
      if (!r.second[i].empty() && r.second[i][0] == '!') {
        r.second.resize(i);
        break;
      }
  }
  return t;
}

/// The comment after "!" on a row, trimmed ("" if none).
std::string row_comment(const DeckFile& f, int line) {
  const std::string& l = f.lines()[static_cast<std::size_t>(line - 1)];
  const std::size_t p = l.find('!');
  if (p == std::string::npos) return "";
  std::string s = l.substr(p + 1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) q += (ch == '"' ? '\'' : ch);
  return q + "\"";
}

struct Joint {
  double x, y, z;
  long ax;
  int line;
};

}  // namespace

/// HydroDyn's second-order platform loads: DiffQTF (a full difference-frequency QTF) and NewmanApp
/// (Newman's approximation) from WAMIT's .10d/.11d/.12d, as `platform.wave_drift` (method full /
/// newman); the mean drift alone (MnDrift), Newman or MnDrift from the .7/.8/.9 files, and the
/// sum-frequency loads (SumQTF) have no fowtsim model: approximations (`first_order_waves`).
void map_second_order(const DeckFile& hd, const std::filesystem::path& root, Context& c) {
  auto given = [&](const char* k) { return hd.has(k) && hd.integer(k) != 0; };
  for (const char* k : {"MnDrift", "NewmanApp", "DiffQTF", "SumQTF"})
    if (given(k)) {
      const long v = hd.integer(k);
      const bool sum = std::string(k) == "SumQTF";
      if (v < 7 || v > 12 || (sum && v < 10) || (std::string(k) == "DiffQTF" && v < 10))
        hd.fail(hd.get(k).line, k, std::string("expected 0 or ") + (sum || std::string(k) == "DiffQTF" ? "10, 11 or 12" : "7 to 12") + ", got " + std::to_string(v));
    }
  const char* method = given("DiffQTF") ? "DiffQTF" : (given("NewmanApp") && hd.integer("NewmanApp") >= 10 ? "NewmanApp" : nullptr);
  for (const char* k : {"MnDrift", "NewmanApp", "DiffQTF"})
    if (given(k) && (method == nullptr || std::string(k) != method))
      c.approximate("first_order_waves", hd.get(k),
                    std::string(k) == "MnDrift" ? "the mean drift alone (without its slow variation) has no fowtsim model: left out"
                                                : "Newman's approximation from the mean-drift files .7/.8/.9 is not read: left out");
  if (given("SumQTF")) c.approximate("first_order_waves", hd.get("SumQTF"), "the sum-frequency wave loads are left out");
  if (method == nullptr) return;
  if (c.diff_cutoff_rads < 0 && hd.has("WvHiCOffD")) {  // HydroDyn before SeaState (v3.5) holds the waves' keys
    c.diff_cutoff_rads = hd.number("WvHiCOffD");
    c.diff_cutoff_where = hd.get("WvHiCOffD").where();
  }
  const DeckValue v = hd.get(method);
  const std::string ext = std::to_string(hd.integer(method));
  const std::filesystem::path qtf = root.string() + "." + ext + "d";
  if (!std::filesystem::is_regular_file(qtf)) {
    c.approximate("first_order_waves", v, "needs " + qtf.string() + ", absent: the second-order wave loads are left out");
    return;
  }
  c.files.push_back(qtf.string());
  std::string l = "  wave_drift: {qtf: " + c.rel(qtf) + ", ulen: " + num(hd.number("WAMITULEN")) + ", method: " +
                  (std::string(method) == "DiffQTF" ? "full" : "newman");
  if (std::string(method) == "DiffQTF" && c.diff_cutoff_rads > 0) l += ", max_difference: " + num(c.diff_cutoff_rads);
  l += "}" + src(v);
  if (std::string(method) == "DiffQTF" && c.diff_cutoff_rads > 0) l += "; max_difference " + c.diff_cutoff_where;
  c.out.add("platform_additional", l);
}

namespace {

/// `hull.model`: potential flow from the WAMIT files (PotMod 1) or strip theory.
void map_hull_model(const DeckFile& hd, bool pf, Context& c) {
  auto H = [&](const std::string& l) { c.out.add("hull", l); };
  if (pf) {
    if (hd.integer("NBody") != 1) c.refuse(hd.get("NBody"), "only one WAMIT body is supported");
    for (const char* k : {"PtfmRefxt", "PtfmRefyt", "PtfmRefzt", "PtfmRefztRot", "PtfmCOBxt", "PtfmCOByt"})
      if (hd.has(k) && hd.number(k) != 0.0) c.refuse(hd.get(k), "a WAMIT reference point or buoyancy centre off the origin is not mapped yet");
    if (hd.has("ExctnDisp") && hd.integer("ExctnDisp") != 0) {
      // HydroDyn (WAMIT.f90): 0 the excitation of the undisplaced body; 1 that of the body at its
      // displaced (x, y) position (the excitation interpolated over SeaState's grid there); 2 the
      // same at the position low-pass filtered at ExctnCutOff. Used only with waves and ExctnMod > 0.
      const DeckValue v = hd.get("ExctnDisp");
      const long disp = hd.integer("ExctnDisp");
      if (disp < 0 || disp > 2) hd.fail(v.line, "ExctnDisp", "expected 0 (undisplaced), 1 (displaced) or 2 (filtered displaced position), got " + std::to_string(disp));
      if (c.wave_mod == 0 || hd.integer("ExctnMod") == 0)
        c.notes.push_back(v.where() + " = " + std::to_string(disp) + ": not used by HydroDyn without waves (WaveMod 0) or excitation (ExctnMod 0)");
      else
        c.approximate("undisplaced_excitation", v,
                      std::string("HydroDyn computes the wave excitation at the body's ") + (disp == 1 ? "displaced" : "low-pass filtered displaced") +
                          " (x, y) position; fowtsim's acts at the undisplaced position (ExctnDisp 0): the phase shift of the body's offset is left out");
    }
    const DeckValue pot = hd.get("PotFile");
    const std::filesystem::path root = c.resolve(hd, pot.values.front());
    auto has = [&](const char* ext) { return std::filesystem::is_regular_file(root.string() + ext); };
    for (const char* ext : {".1", ".hst"})
      if (!has(ext)) hd.fail(pot.line, "PotFile", "PotMod 1 needs the WAMIT file " + root.string() + ext + ", which does not exist (or run with --hydro strip)");
    const long ex = hd.integer("ExctnMod"), rd = hd.integer("RdtnMod");
    std::string excitation;
    if (ex == 1) {
      if (has(".3")) excitation = "coefficients";
      else if (has(".ssexctn")) {
        excitation = "state_space";
        c.approximate("excitation_state_space", hd.get("ExctnMod"),
                      "needs " + root.string() + ".3, absent: the state-space excitation fit " + root.filename().string() + ".ssexctn (ExctnMod 2) is used");
      } else {
        hd.fail(hd.get("ExctnMod").line, "ExctnMod", "ExctnMod 1 needs the WAMIT file " + root.string() + ".3, which does not exist");
      }
    } else if (ex == 2) {
      if (!has(".ssexctn")) hd.fail(hd.get("ExctnMod").line, "ExctnMod", "ExctnMod 2 needs " + root.string() + ".ssexctn, which does not exist");
      excitation = "state_space";
    } else if (ex == 0) {
      excitation = "none";
    } else {
      hd.fail(hd.get("ExctnMod").line, "ExctnMod", "expected 0, 1 or 2, got " + std::to_string(ex));
    }
    std::string radiation;
    if (rd == 1) radiation = "{method: convolution, memory: " + num(hd.number("RdtnTMax")) + "}";
    else if (rd == 2) {
      if (!has(".ss")) hd.fail(hd.get("RdtnMod").line, "RdtnMod", "RdtnMod 2 needs " + root.string() + ".ss, which does not exist");
      radiation = "{method: state_space}";
    } else if (rd == 0) radiation = "{method: none}";
    else hd.fail(hd.get("RdtnMod").line, "RdtnMod", "expected 0, 1 or 2, got " + std::to_string(rd));
    for (const char* ext : {".1", ".hst", ".3", ".ss", ".ssexctn"})
      if (has(ext)) c.files.push_back(root.string() + ext);
    H("    model: potential_flow" + src(hd.get("PotMod")));
    H("    wamit: " + c.rel(root) + src(pot));
    H("    ulen: " + num(hd.number("WAMITULEN")) + src(hd.get("WAMITULEN")));
    H("    displaced_volume: " + num(hd.number("PtfmVol0")) + src(hd.get("PtfmVol0")));
    H("    radiation: " + radiation + src(hd.get("RdtnMod")) + (rd == 1 ? ", RdtnTMax :" + std::to_string(hd.get("RdtnTMax").line) : ""));
    H("    excitation: {method: " + excitation + "}" + src(hd.get("ExctnMod")));
    map_second_order(hd, root, c);
  } else {
    H("    model: strip" + src(hd.get("PotMod")));
  }
}

/// Additional preload, stiffness and damping (rows of 6): `platform.additional`.
void map_additional(const DeckFile& hd, Context& c) {
  std::vector<std::string> add;
  auto matrix = [&](const char* key, const char* yk, int ncols) {
    if (!hd.has(key)) return;
    const DeckValue v = hd.get(key);
    std::vector<std::vector<std::string>> rows = {v.values};
    for (const auto& r : hd.rows(key, 5, 0)) rows.push_back(r.second);
    bool nonzero = false;
    std::string m = "[";
    for (std::size_t i = 0; i < 6; ++i) {
      if (static_cast<int>(rows[i].size()) < ncols) hd.fail(v.line + static_cast<int>(i), key, "expected " + std::to_string(ncols) + " numbers on the line");
      std::string r = ncols == 1 ? "" : "[";
      for (int j = 0; j < ncols; ++j) {
        double x = 0;
        if (!openfast_text::parse_double(rows[i][static_cast<std::size_t>(j)], x)) hd.fail(v.line + static_cast<int>(i), key, "expected a finite number, got '" + rows[i][static_cast<std::size_t>(j)] + "'");
        nonzero = nonzero || x != 0.0;
        r += (j ? ", " : "") + num(x);
      }
      m += (i ? ", " : "") + r + (ncols == 1 ? "" : "]");
    }
    if (nonzero) add.push_back("      " + std::string(yk) + ": " + m + "]" + src(v));
  };
  matrix("AddF0", "preload", 1);
  matrix("AddCLin", "stiffness", 6);
  matrix("AddBLin", "damping", 6);
  matrix("AddBQuad", "quadratic_damping", 6);
  if (!add.empty()) {
    c.out.add("platform_additional", "  additional:");
    for (const std::string& l : add) c.out.add("platform_additional", l);
  }
}

/// The member tables of a HydroDyn file: axial coefficients, joints, property sets, coefficients, members.
struct MemberTables {
  Table ax;
  std::map<long, std::size_t> axrow;
  Table jt;
  std::map<long, Joint> joints;
  bool v5 = false;
  Table ps;
  std::map<long, std::pair<double, double>> props;
  std::vector<std::pair<int, std::vector<std::string>>> simple;
  std::string coef_key;
  Table mc;
  std::map<long, std::size_t> mcrow;
  Table mt;
  std::map<long, std::size_t> mrow;
};

MemberTables read_member_tables(const DeckFile& hd, Context& c) {
  MemberTables t;
  t.ax = table(hd, "NAxCoef", 0);
  Table& ax = t.ax;
  std::map<long, std::size_t>& axrow = t.axrow;
  for (std::size_t r = 0; r < ax.rows.size(); ++r) axrow[ax.id(r, "AxCoefID")] = r;
  t.jt = table(hd, "NJoints", 0);
  const Table& jt = t.jt;
  std::map<long, Joint>& joints = t.joints;
  for (std::size_t r = 0; r < jt.rows.size(); ++r) {
    const long id = jt.id(r, "JointID");
    if (joints.count(id)) hd.fail(jt.rows[r].first, "NJoints", "JointID " + std::to_string(id) + " given twice");
    Joint j{jt.number(r, "Jointxi"), jt.number(r, "Jointyi"), jt.number(r, "Jointzi"), jt.id(r, "JointAxID"), jt.rows[r].first};
    if (!axrow.count(j.ax)) hd.fail(j.line, "JointAxID", "no axial coefficient set " + std::to_string(j.ax) + " in the NAxCoef table");
    if (jt.col("JointOvrlp", false) >= 0 && jt.id(r, "JointOvrlp") != 0) c.refuse(hd.get("NJoints"), "JointOvrlp 1 (joint " + std::to_string(id) + ") is not supported");
    joints[id] = j;
  }
  // v5.0 splits the property sets and coefficient tables into cylindrical and rectangular ones
  // (NPropSetsCyl / NPropSetsRec, "SIMPLE CYLINDRICAL-MEMBER ...", NCoefMembersCyl); v3.5-v4 have one.
  t.v5 = hd.has("NPropSetsCyl");
  const bool v5 = t.v5;
  if (v5 && hd.has("NPropSetsRec") && hd.integer("NPropSetsRec") != 0) c.refuse(hd.get("NPropSetsRec"), "rectangular members are not mapped yet");
  t.ps = table(hd, v5 ? "NPropSetsCyl" : "NPropSets", 0);
  const Table& ps = t.ps;
  std::map<long, std::pair<double, double>>& props = t.props;
  for (std::size_t r = 0; r < ps.rows.size(); ++r) {
    const double d = ps.number(r, "PropD"), t = ps.number(r, "PropThck");
    if (!(d > 0)) hd.fail(ps.rows[r].first, "PropD", "expected > 0 m");
    props[ps.id(r, "PropSetID")] = {d, t};
  }
  t.simple = hd.section(v5 ? "SIMPLE CYLINDRICAL-MEMBER" : "SIMPLE HYDRODYNAMIC", 2);
  if (t.simple.empty()) hd.fail(0, v5 ? "SIMPLE CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS" : "SIMPLE HYDRODYNAMIC COEFFICIENTS", "no row of coefficients");
  t.coef_key = v5 ? "NCoefMembersCyl" : "NCoefMembers";
  t.mc = table(hd, t.coef_key, 0);
  const Table& mc = t.mc;
  std::map<long, std::size_t>& mcrow = t.mcrow;
  for (std::size_t r = 0; r < mc.rows.size(); ++r) mcrow[mc.id(r, "MemberID")] = r;
  if (hd.has("NMGDepths") && hd.integer("NMGDepths") != 0) c.refuse(hd.get("NMGDepths"), "marine growth is not supported");
  t.mt = table(hd, "NMembers", 0);
  return t;
}

/// `hull.members`: one per member of the NMembers table (a tapered one in pieces), with its joints'
/// axial coefficients.
void map_members(const DeckFile& hd, MemberTables& t, bool pf, Context& c) {
  auto H = [&](const std::string& l) { c.out.add("hull", l); };
  const Table& mt = t.mt;
  std::map<long, std::size_t>& mrow = t.mrow;
  std::map<long, std::size_t>& axrow = t.axrow;
  std::map<long, Joint>& joints = t.joints;
  std::map<long, std::pair<double, double>>& props = t.props;
  std::map<long, std::size_t>& mcrow = t.mcrow;
  const Table& ax = t.ax;
  const Table& mc = t.mc;
  const auto& simple = t.simple;
  const std::string& coef_key = t.coef_key;
  const bool v5 = t.v5;
  std::set<std::string> names;
  std::map<long, int> joint_uses;
  for (std::size_t r = 0; r < mt.rows.size(); ++r) {
    joint_uses[mt.id(r, "MJointID1")]++;
    joint_uses[mt.id(r, "MJointID2")]++;
  }
  if (!mt.rows.empty()) H("    members:" + src(hd.get("NMembers")));
  for (std::size_t r = 0; r < mt.rows.size(); ++r) {
    const int line = mt.rows[r].first;
    const long id = mt.id(r, "MemberID");
    mrow[id] = r;
    const long j1 = mt.id(r, "MJointID1"), j2 = mt.id(r, "MJointID2");
    for (long j : {j1, j2})
      if (!joints.count(j)) hd.fail(line, "MJointID", "member " + std::to_string(id) + " names joint " + std::to_string(j) + ", which the NJoints table does not have");
    if (j1 == j2) hd.fail(line, "MJointID2", "member " + std::to_string(id) + " starts and ends at joint " + std::to_string(j1));
    const long p1 = mt.id(r, "MPropSetID1"), p2 = mt.id(r, "MPropSetID2");
    for (long p : {p1, p2})
      if (!props.count(p)) hd.fail(line, "MPropSetID", "member " + std::to_string(id) + " names property set " + std::to_string(p) + ", which " + std::string(v5 ? "NPropSetsCyl" : "NPropSets") + " does not have");
    if (mt.col("MSecGeom", false) >= 0 && mt.id(r, "MSecGeom") != 1) c.refuse(hd.get("NMembers"), "member " + std::to_string(id) + ": rectangular members (MSecGeom 2) are not mapped yet");
    const long mod = mt.id(r, "MCoefMod");
    double cd = 0, ca = 0, cp = 0;
    if (mod == 1) {
      const auto& s = simple.front().second;
      if (s.size() < 6) hd.fail(simple.front().first, "SimplCd", "expected the simple coefficients row");
      openfast_text::parse_double(s[0], cd);
      openfast_text::parse_double(s[2], ca);
      openfast_text::parse_double(s[4], cp);
    } else if (mod == 3) {
      if (!mcrow.count(id)) hd.fail(line, "MCoefMod", "member " + std::to_string(id) + " uses member-based coefficients, but " + coef_key + " has no row for it");
      const std::size_t k = mcrow[id];
      cd = mc.number(k, "MemberCd1");
      ca = mc.number(k, "MemberCa1");
      cp = mc.number(k, "MemberCp1");
      if (cd != mc.number(k, "MemberCd2") || ca != mc.number(k, "MemberCa2") || cp != mc.number(k, "MemberCp2"))
        c.refuse(hd.get(coef_key), "member " + std::to_string(id) + ": coefficients that differ at its two ends are not supported");
      for (const char* axk : {"MemberAxCd1", "MemberAxCd2", "MemberAxCa1", "MemberAxCa2"})
        if (mc.col(axk, false) >= 0 && mc.number(k, axk) != 0.0) c.refuse(hd.get(coef_key), "member " + std::to_string(id) + ": member-end axial coefficients are not mapped yet");
    } else if (mod == 2) {
      c.refuse(hd.get("NMembers"), "member " + std::to_string(id) + ": depth-based coefficients (MCoefMod 2) are not mapped yet");
    } else {
      hd.fail(line, "MCoefMod", "expected 1, 2 or 3, got " + std::to_string(mod));
    }
    const std::string pp = lower(mt.text(r, "PropPot"));
    if (pp != "true" && pp != "false" && pp != "t" && pp != "f") hd.fail(line, "PropPot", "expected TRUE or FALSE, got '" + mt.text(r, "PropPot") + "'");
    const bool proppot = pp == "true" || pp == "t";
    std::string name = row_comment(hd, line);
    if (name.empty() || names.count(name)) name = (name.empty() ? "Member" : name) + " " + std::to_string(id);
    names.insert(name);
    const Joint& a = joints[j1];
    const Joint& b = joints[j2];
    const double div = mt.number(r, "MDivSize");
    if (!(div > 0)) hd.fail(line, "MDivSize", "expected > 0 m");
    // A tapered member (PropD differs at its ends) becomes pieces of at most MDivSize, HydroDyn's own
    // element length, each at its mid-length diameter of the linear taper.
    const double d1 = props[p1].first, d2 = props[p2].first;
    const double len = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
    const int pieces = d1 == d2 ? 1 : std::max(1, static_cast<int>(std::ceil(len / div - 1e-9)));
    if (pieces > 1)
      c.notes.push_back(hd.name() + ":" + std::to_string(line) + " member " + std::to_string(id) + " is tapered (" + num(d1) + " to " + num(d2) +
                        " m): " + std::to_string(pieces) + " pieces of MDivSize " + num(div) + " m at their mid-length diameters");
    const bool drag_only = pf && proppot;
    for (int q = 0; q < pieces; ++q) {
      const double s0 = static_cast<double>(q) / pieces, s1 = static_cast<double>(q + 1) / pieces, sm = (s0 + s1) / 2.0;
      auto at = [&](double t, double u, double v) { return num(u + t * (v - u)); };
      const std::string piece = pieces > 1 ? " piece " + std::to_string(q + 1) : "";
      std::string m = "      - {name: " + quote(name + piece) + ", end_a: [" + at(s0, a.x, b.x) + ", " + at(s0, a.y, b.y) + ", " + at(s0, a.z, b.z) +
                      "], end_b: [" + at(s1, a.x, b.x) + ", " + at(s1, a.y, b.y) + ", " + at(s1, a.z, b.z) + "], diameter: " +
                      (pieces > 1 ? numc(d1 + sm * (d2 - d1)) : num(d1)) + ", cd: " + num(cd);
      if (!drag_only) m += ", ca: " + num(ca) + ", cp: " + num(cp);
      if (pf && !proppot) m += ", potential_flow: false";
      // Joint end effects: HydroDyn's axial drag is 1/4 rho AxCd A |w| w (Morison.f90), fowtsim's 1/2 rho cd A |w| w.
      for (int e = 0; e < 2; ++e) {
        if ((e == 0 && q != 0) || (e == 1 && q != pieces - 1)) continue;  // the member's own ends only
        const Joint& j = e == 0 ? a : b;
        const std::size_t k = axrow[j.ax];
        const double axcd = ax.number(k, "AxCd"), axca = ax.number(k, "AxCa");
        if (axcd == 0.0 && axca == 0.0) continue;
        if (joint_uses[e == 0 ? j1 : j2] > 1)
          c.refuse(hd.get("NJoints"), "joint " + std::to_string(e == 0 ? j1 : j2) + " (line " + std::to_string(j.line) +
                                          ") has axial coefficients and joins several members: not mapped yet");
        m += std::string(", axial_") + (e == 0 ? "a" : "b") + ": {cd: " + numc(axcd / 2.0) + (drag_only ? "" : ", ca: " + num(axca)) + "}";
      }
      m += ", strip_length: " + num(div) + "}";
      H(m + src(hd, line, "member " + std::to_string(id) + piece + " (joints :" + std::to_string(a.line) + ", :" + std::to_string(b.line) +
                              "; coefficients MCoefMod " + std::to_string(mod) + (mod == 3 ? " :" + std::to_string(mc.rows[mcrow[id]].first) : "") +
                              "; axial cd = AxCd / 2" + (pieces > 1 ? "; tapered: mid-length diameter" : "") + ")"));
    }
  }
}

/// Filled members: their water as rigid masses (a cylinder of the inner diameter from the lower
/// end up to FillFSLoc), as HydroDyn's ballast.
void map_fill_groups(const DeckFile& hd, MemberTables& t, double rho, Context& c) {
  const Table& mt = t.mt;
  std::map<long, std::size_t>& mrow = t.mrow;
  std::map<long, Joint>& joints = t.joints;
  std::map<long, std::pair<double, double>>& props = t.props;
  const Table fg = table(hd, "NFillGroups", 0);
  for (std::size_t r = 0; r < fg.rows.size(); ++r) {
    const auto& row = fg.rows[r];
    long n = 0;
    if (row.second.empty() || !openfast_text::parse_integer(row.second[0], 1, 1000, n) || static_cast<long>(row.second.size()) < n + 3)
      hd.fail(row.first, "NFillGroups", "expected FillNumM, FillNumM member IDs, FillFSLoc, FillDens");
    double fs = 0, dens = rho;
    if (!openfast_text::parse_double(row.second[static_cast<std::size_t>(n + 1)], fs)) hd.fail(row.first, "FillFSLoc", "expected a number");
    const std::string ds = lower(row.second[static_cast<std::size_t>(n + 2)]);
    if (ds != "default" && !openfast_text::parse_double(row.second[static_cast<std::size_t>(n + 2)], dens)) hd.fail(row.first, "FillDens", "expected a number or DEFAULT");
    for (long q = 1; q <= n; ++q) {
      long mid = 0;
      if (!openfast_text::parse_integer(row.second[static_cast<std::size_t>(q)], 0, 1000000, mid) || !mrow.count(mid))
        hd.fail(row.first, "FillMList", "member '" + row.second[static_cast<std::size_t>(q)] + "' is not in the NMembers table");
      const std::size_t k = mrow[mid];
      const Joint& a = joints[mt.id(k, "MJointID1")];
      const Joint& b = joints[mt.id(k, "MJointID2")];
      if (a.x != b.x || a.y != b.y) {
        c.refuse(hd.get("NFillGroups"), "filled member " + std::to_string(mid) + " is not vertical: not mapped yet");
        continue;
      }
      const double zlo = std::min(a.z, b.z), zhi = std::min(std::max(a.z, b.z), fs);
      if (zhi <= zlo) continue;
      const auto pr = props[mt.id(k, "MPropSetID1")];
      const double ri = pr.first / 2.0 - pr.second, h = zhi - zlo;
      const double mass = dens * 3.14159265358979323846 * ri * ri * h;
      const double ixx = mass * (3 * ri * ri + h * h) / 12.0, izz = mass * ri * ri / 2.0;
      c.out.add("platform_masses", "    - {name: " + quote("ballast in member " + std::to_string(mid)) + ", mass: " + numc(mass) + ", cog: [" + num(a.x) +
                                       ", " + num(a.y) + ", " + numc((zlo + zhi) / 2) + "], inertia: [" + numc(ixx) + ", " + numc(ixx) + ", " + numc(izz) +
                                       "]}" + src(hd, row.first, "filled group " + std::to_string(r + 1) + ": rho " + num(dens) + " x pi (D/2 - t)^2 x (" +
                                                                      num(zhi) + " - " + num(zlo) + "), member :" + std::to_string(mt.rows[k].first)));
    }
  }
}

}  // namespace

void map_hydrodyn(const DeckFile& fst, const DeckFile& hd, Context& c) {
  const double rho = fst.number("WtrDens");
  const long potmod = hd.integer("PotMod");
  if (potmod < 0 || potmod > 2) hd.fail(hd.get("PotMod").line, "PotMod", "expected 0, 1 or 2, got " + std::to_string(potmod));
  if (potmod == 2) c.refuse(hd.get("PotMod"), "FIT (PotMod 2) is not supported");
  const bool pf = potmod == 1 && !c.opt.hydro_strip;
  if (potmod == 1 && c.opt.hydro_strip)
    c.notes.push_back(hd.get("PotMod").where() + " = 1: --hydro strip: strip theory on the members with the deck's coefficients, no WAMIT data");

  map_hull_model(hd, pf, c);
  if (hd.has("WaveDisp") && hd.integer("WaveDisp") != 0) {
    // WaveDisp 1: the members' wave kinematics at their displaced positions. fowtsim's table
    // (simulation.wave_kinematics: cached) holds them at the undisplaced ones; `exact` sums them
    // where the strips are (the same as HydroDyn's, at a cost).
    const DeckValue v = hd.get("WaveDisp");
    if (c.wave_mod == 0)
      c.notes.push_back(v.where() + " = " + v.values.front() + ": not used in still water (WaveMod 0)");
    else
      c.approximate("undisplaced_wave_kinematics", v,
                    "HydroDyn takes the members' wave kinematics at their displaced positions; fowtsim's table holds them at the undisplaced "
                    "ones (--set simulation.wave_kinematics=exact sums them at the displaced positions, slowly)");
  }
  map_additional(hd, c);
  MemberTables t = read_member_tables(hd, c);
  map_members(hd, t, pf, c);
  map_fill_groups(hd, t, rho, c);
  for (const auto& row : hd.section("OUTPUT CHANNELS", 0))
    for (const std::string& n : row.second) c.out.add("channels", n + "|" + hd.name());
}

}  // namespace fowt::io::deck
