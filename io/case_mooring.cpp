#include <cmath>
#include <limits>
#include <map>

#include "core/rotation.hpp"
#include "io/case_sections.hpp"
#include "coupling/system_definition.hpp"
#include "mooring/mooring_definition.hpp"

namespace fowt::io {

namespace {

/// The make-up of a line, shared by `lines` entries and `spread`: one type and a length, or
/// segments in series (anchor first) with their connection nodes; breaking strength; friction.
struct LineReader {
  const std::map<std::string, mooring::LineType>& types;
  const std::vector<std::string>& type_names;
  bool dynamic;
  double friction;

  void lookup(const Node& at, const std::string& type, mooring::LineType& out) const {
    if (!type.empty() && !types.count(type)) {
      const std::string near = closest(type, type_names);
      at.error_at("type", "unknown line type '" + type + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    } else if (!type.empty()) {
      out = types.at(type);
    }
  }

  void makeup(const Node& l, mooring::MooringLine& line) const {
    if (l.has("segments")) {
      // Multi-segment line: segments in series, anchor first (docs/case_format.md).
      if (l.has("type")) l.error_at("type", "give either type + length or segments, not both");
      if (l.has("length")) l.error_at("length", "give either type + length or segments, not both");
      const Node segs = l.child("segments");
      for (const Node& sg : segs.sequence()) {
        sg.allow_only({"type", "length", "n_elements"});
        mooring::LineSegment seg;
        lookup(sg, sg.text("type"), seg.type);
        seg.length_m = sg.positive("length");
        if (sg.has("n_elements")) {
          if (!dynamic) {
            sg.error_at("n_elements", "applies to `model: lumped_mass` only");
          } else {
            const long ne = sg.integer("n_elements", 1);
            if (ne < 1) sg.error_at("n_elements", "expected an integer >= 1 (lumped-mass elements over this segment)");
            else seg.n_elements = static_cast<int>(ne);
          }
        }
        line.segments.push_back(seg);
      }
      if (segs.is_sequence() && segs.raw().size() == 0) segs.error("needs at least one segment (anchor first)");
      if (l.has("connections")) {
        const Node cons = l.child("connections");
        for (const Node& c : cons.sequence()) {
          c.allow_only({"mass", "volume"});
          mooring::ConnectionNode cn;
          cn.mass_kg = c.non_negative("mass", 0.0);
          cn.volume_m3 = c.non_negative("volume", 0.0);
          line.connections.push_back(cn);
        }
        if (cons.is_sequence() && cons.raw().size() + 1 != segs.raw().size())
          cons.error("expected " + std::to_string(segs.raw().size() > 0 ? segs.raw().size() - 1 : 0) +
                     " connection nodes (one between each pair of consecutive segments), got " +
                     std::to_string(cons.raw().size()));
      }
    } else {
      if (l.has("connections")) l.error_at("connections", "connections need segments");
      lookup(l, l.text("type"), line.type);
      line.unstretched_length_m = l.positive("length");
    }
    line.failure.breaking_strength_N = l.positive("breaking_strength", std::numeric_limits<double>::infinity());
    line.seabed_friction = l.non_negative("seabed_friction", friction);
  }
};

/// Whether `platform.semi`'s fairleads can be used at `at.key`; reports why not.
bool semi_fairleads(const Node& at, const std::string& key, const CaseContext& ctx) {
  if (!ctx.semi) {
    at.error_at(key, "refers to the fairleads of platform.semi, but the platform is not a `semi`");
    return false;
  }
  if (!ctx.semi_ok) return false;  // the semi's own errors are reported
  if (ctx.semi_fairleads.empty()) {
    at.error_at(key, "platform.semi has no fairleads: add `fairleads: {z: ...}` (and optionally radius) to platform.semi");
    return false;
  }
  return true;
}

/// `model: linear`: a 6 x 6 stiffness and preload.
void read_linear_mooring(const Node& n, coupling::SystemDefinition& sys) {
  n.allow_only({"model", "stiffness", "preload"});
  const Mat6 K = n.mat6("stiffness");
  Vec6 f0 = Vec6::Zero();
  if (n.has("preload")) {
    const auto p = n.numbers("preload");
    if (p.size() != 6) n.error_at("preload", "expected 6 numbers [Fx, Fy, Fz, Mx, My, Mz] in N, N m");
    else for (int i = 0; i < 6; ++i) f0(i) = p[static_cast<std::size_t>(i)];
  }
  sys.mooring = mooring::LinearMooringDefinition{K, f0};
}

/// The lumped-mass model's options (its keys are errors for quasi-static lines).
mooring::LumpedMassOptions read_lumped_options(const Node& n, bool dynamic) {
  mooring::LumpedMassOptions lm;
  if (dynamic) {
    lm.n_segments = static_cast<int>(n.integer("n_segments", lm.n_segments));
    if (lm.n_segments < 1) n.error_at("n_segments", "must be >= 1");
    lm.element_length_m = n.non_negative("element_length", 0.0);
    lm.waves = n.boolean("waves", false);
    lm.internal_damping = n.number("internal_damping", lm.internal_damping);
    lm.seabed.stiffness_Pam = n.non_negative("seabed_stiffness", lm.seabed.stiffness_Pam);
    lm.seabed.damping_Pasm = n.non_negative("seabed_damping", lm.seabed.damping_Pasm);
    lm.relaxation_time_s = n.non_negative("relaxation_time", lm.relaxation_time_s);
  } else {
    for (const char* k : {"n_segments", "element_length", "internal_damping", "seabed_stiffness", "seabed_damping",
                          "relaxation_time", "waves"})
      if (n.has(k)) n.error_at(k, "applies to `model: lumped_mass` only");
  }
  return lm;
}

/// `line_types`: by name.
std::map<std::string, mooring::LineType> read_line_types(const Node& n) {
  std::map<std::string, mooring::LineType> types;
  for (const Node& t : n.child("line_types").sequence()) {
    t.allow_only({"name", "diameter", "mass_per_length", "ea", "cd", "cd_axial", "ca", "ca_axial"});
    mooring::LineType lt;
    lt.name = t.text("name");
    lt.diameter_m = t.positive("diameter");
    lt.mass_per_length_kgm = t.positive("mass_per_length");
    lt.ea_N = t.positive("ea");
    lt.cd_normal = t.non_negative("cd", 0.0);
    lt.cd_axial = t.non_negative("cd_axial", 0.0);
    lt.ca_normal = t.non_negative("ca", 0.0);
    lt.ca_axial = t.non_negative("ca_axial", 0.0);
    if (types.count(lt.name)) t.error_at("name", "line type '" + lt.name + "' defined twice");
    types[lt.name] = lt;
  }
  return types;
}

/// Checks a line's anchor against the seabed and its fairlead. Whether it reaches its anchor shows
/// only once its catenary is solved: that is the mooring builder's (coupling/assembly.cpp), whose
/// message names the line by its key path ("mooring.lines[2] (line3): ... cannot reach its anchor"),
/// which io::located_error turns into the line's FILE:LINE.
struct LineCheck {
  const coupling::SystemDefinition& sys;

  void operator()(const Node& at, const std::string& anchor_key, const mooring::MooringLine& line) const {
    if (line.anchor_m.allFinite() && line.anchor_m.z() < -sys.sea.depth_m - 1e-6)
      at.error_at(anchor_key, "is below the seabed (z = " + std::to_string(-sys.sea.depth_m) + " m)");
    if (line.anchor_m.allFinite() && line.fairlead_body_m.allFinite() && line.anchor_m.z() >= line.fairlead_body_m.z())
      at.error_at(anchor_key, "must be below its fairlead");
  }
};

/// The fairleads of `spread`: the semi's generated ones, or a list of body-frame points.
std::vector<Vec3> read_spread_fairleads(const Node& sp, const CaseContext& ctx) {
  std::vector<Vec3> fairleads;
  const bool from_semi = sp.raw()["fairleads"] && sp.raw()["fairleads"].IsScalar();
  if (!sp.has("fairleads")) {
    sp.error_at("fairleads", "missing: `semi` (the fairleads of platform.semi) or a list of body-frame points [[x, y, z], ...]");
  } else if (from_semi) {
    if (sp.text("fairleads") != "semi")
      sp.error_at("fairleads", "expected `semi` (the fairleads of platform.semi) or a list of body-frame points [[x, y, z], ...]");
    else if (semi_fairleads(sp, "fairleads", ctx)) fairleads = ctx.semi_fairleads;
  } else {
    for (const Node& f : sp.child("fairleads").sequence()) {
      if (!f.raw().IsSequence() || f.raw().size() != 3) {
        f.error("expected a body-frame point [x, y, z] in m");
        continue;
      }
      Vec3 p;
      bool ok = true;
      for (std::size_t c = 0; c < 3; ++c) {
        try {
          p(static_cast<int>(c)) = f.raw()[c].as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) f.error("expected 3 numbers [x, y, z] in m");
      else fairleads.push_back(p);
    }
  }
  return fairleads;
}

/// `spread`: one line per fairlead (the semi's generated ones or a list), anchors on a circle.
void read_spread(const Node& sp, const LineReader& reader, const LineCheck& check, const CaseContext& ctx,
                 double depth_m, std::vector<mooring::MooringLine>& lines) {
  sp.allow_only({"fairleads", "anchor_radius", "anchor_z", "headings_deg", "type", "length", "segments",
                 "connections", "seabed_friction", "breaking_strength", "name"});
  const std::vector<Vec3> fairleads = read_spread_fairleads(sp, ctx);
  const double radius = sp.positive("anchor_radius");
  const double anchor_z = sp.number("anchor_z", -depth_m);
  std::vector<double> headings;
  if (sp.has("headings_deg")) {
    headings = sp.numbers("headings_deg");
    if (!fairleads.empty() && headings.size() != fairleads.size())
      sp.error_at("headings_deg", "expected one anchor heading per fairlead (" + std::to_string(fairleads.size()) +
                                      "), got " + std::to_string(headings.size()));
  }
  mooring::MooringLine makeup;
  reader.makeup(sp, makeup);
  const std::string base = sp.text("name", "line");
  for (std::size_t k = 0; k < fairleads.size(); ++k) {
    mooring::MooringLine line = makeup;
    const std::string nm = base + std::to_string(k + 1);
    line.name = sp.path() + " (" + nm + ")";
    line.fairlead_body_m = fairleads[k];
    double h = std::atan2(fairleads[k].y(), fairleads[k].x());  // default: the fairlead's own heading
    if (sp.has("headings_deg")) {
      if (headings.size() == fairleads.size()) h = headings[k] * kDegToRad;
    } else if (std::hypot(fairleads[k].x(), fairleads[k].y()) < 1e-9) {
      sp.error_at("fairleads", "fairlead " + std::to_string(k + 1) + " is on the platform's axis: give headings_deg");
    }
    line.anchor_m = Vec3(radius * std::cos(h), radius * std::sin(h), anchor_z);
    for (int c = 0; c < 2; ++c)
      if (std::abs(line.anchor_m(c)) < 1e-9 * radius) line.anchor_m(c) = 0.0;  // cos 90 deg = 6e-17
    check(sp, sp.has("anchor_z") ? "anchor_z" : "anchor_radius", line);
    lines.push_back(line);
  }
}

/// One entry of `lines`, on its own.
mooring::MooringLine read_line(const Node& l, const LineReader& reader, const LineCheck& check, const CaseContext& ctx) {
  l.allow_only({"name", "type", "anchor", "fairlead", "length", "seabed_friction", "segments", "connections",
                "break_time", "breaking_strength"});
  mooring::MooringLine line;
  const std::string nm = l.text("name", "");
  line.name = l.path() + (nm.empty() ? "" : " (" + nm + ")");
  reader.makeup(l, line);
  line.failure.break_time_s = l.number("break_time", std::numeric_limits<double>::infinity());
  line.anchor_m = l.vec3("anchor");
  if (l.raw()["fairlead"] && l.raw()["fairlead"].IsMap()) {
    // `fairlead: {semi: k}`: the k-th generated fairlead of platform.semi (column order, from 1).
    const Node f = l.child("fairlead");
    f.allow_only({"semi"});
    line.fairlead_body_m = Vec3::Constant(std::nan(""));
    const long k = f.integer("semi", 0);
    if (!f.has("semi")) {
      f.error_at("semi", "missing: `fairlead: {semi: k}` takes the k-th fairlead of platform.semi (1, 2, 3)");
    } else if (semi_fairleads(f, "semi", ctx)) {
      if (k < 1 || static_cast<std::size_t>(k) > ctx.semi_fairleads.size())
        f.error_at("semi", "expected 1 .. " + std::to_string(ctx.semi_fairleads.size()) +
                               " (platform.semi's fairleads, column order), got " + std::to_string(k));
      else
        line.fairlead_body_m = ctx.semi_fairleads[static_cast<std::size_t>(k - 1)];
    }
  } else {
    line.fairlead_body_m = l.vec3("fairlead");
  }
  check(l, "anchor", line);
  return line;
}

}  // namespace

void read_mooring(const Node& n, coupling::SystemDefinition& sys, const CaseContext& ctx) {
  const std::string model = n.choice("model", {"none", "quasi_static", "lumped_mass", "linear"}, "");
  if (model == "none") {
    n.allow_only({"model"});
    return;
  }
  if (model == "linear") return read_linear_mooring(n, sys);
  // Catenary lines, quasi-static or lumped-mass (the same line description; the lumped-mass model
  // starts from the quasi-static shape).
  n.allow_only({"model", "line_types", "lines", "spread", "seabed_friction", "n_segments", "element_length", "internal_damping",
                "seabed_stiffness", "seabed_damping", "relaxation_time", "waves"});
  const bool dynamic = model == "lumped_mass";
  const mooring::LumpedMassOptions lm = read_lumped_options(n, dynamic);
  const double friction = n.non_negative("seabed_friction", 0.0);
  const std::map<std::string, mooring::LineType> types = read_line_types(n);
  std::vector<std::string> type_names;
  for (const auto& kv : types) type_names.push_back(kv.first);
  const LineReader reader{types, type_names, dynamic, friction};
  const LineCheck check{sys};
  std::vector<mooring::MooringLine> lines;
  if (auto sp = n.optional_child("spread")) read_spread(*sp, reader, check, ctx, sys.sea.depth_m, lines);
  // `lines`: each line on its own (required without `spread`).
  const bool has_lines = n.has("lines") || !n.has("spread");
  const Node ln = has_lines ? n.child("lines") : n;
  if (has_lines) {
    std::map<std::string, Node> named;  // a line's name is its messages' (unique)
    for (const Node& l : ln.sequence()) {
      lines.push_back(read_line(l, reader, check, ctx));
      if (!l.has("name") || !l.raw()["name"].IsScalar()) continue;
      const std::string nm = l.raw()["name"].Scalar();
      if (const auto it = named.find(nm); it != named.end())
        l.error_at("name", "'" + nm + "' is also the name of " + it->second.path() + " (" + it->second.location("name") +
                               "); line names must be unique");
      else
        named.emplace(nm, l);
    }
  }
  if (has_lines && ln.is_sequence() && ln.raw().size() == 0) ln.error("needs at least one line");
  // Lumped-mass lines feel the current on their relative velocity, with `waves: true` the waves
  // too: the builder wires both (coupling/assembly.cpp).
  if (dynamic) sys.mooring = mooring::LumpedMassMooringDefinition{lines, lm};
  else sys.mooring = mooring::QuasiStaticMooringDefinition{lines};
}

}  // namespace fowt::io
