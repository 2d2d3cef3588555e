#include "io/elastodyn_blade.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "io/openfast_text.hpp"

namespace fowt::io {

using openfast_text::parse_double;
using openfast_text::tokens;

namespace {

std::vector<double> scaled(const std::vector<double>& v, double f) {
  std::vector<double> r(v);
  for (double& x : r) x *= f;
  return r;
}

/// The modal parameters, by their name in the file without brackets: "BldFlDmp(1)" and
/// "BldFlDmp1" are both "BldFlDmp1"; the shapes "BldFl1Sh(2)" -> "BldFl1Sh2".
std::string modal_key(const std::string& name) {
  std::string k;
  for (char c : name)
    if (c != '(' && c != ')') k += c;
  static const char* known[] = {"BldFlDmp1", "BldFlDmp2", "BldEdDmp1", "FlStTunr1", "FlStTunr2", "AdjFlSt", "AdjEdSt"};
  for (const char* n : known)
    if (k == n) return k;
  for (const char* stem : {"BldFl1Sh", "BldFl2Sh", "BldEdgSh"})
    for (char p = '2'; p <= '6'; ++p)
      if (k == std::string(stem) + p) return k;
  return "";
}

}  // namespace

std::vector<double> ElastoDynBlade::adjusted_mass_per_length_kgm() const { return scaled(mass_per_length_kgm, adj_mass); }
std::vector<double> ElastoDynBlade::adjusted_flap_stiffness_Nm2() const {
  return scaled(flap_stiffness_Nm2, adj_flap_stiffness);
}
std::vector<double> ElastoDynBlade::adjusted_edge_stiffness_Nm2() const {
  return scaled(edge_stiffness_Nm2, adj_edge_stiffness);
}

namespace {

/// The table's columns by name from its header row (ElastoDyn files differ: the NREL 5 MW file has
/// BlFract StrcTwst BMassDen FlpStff EdgStff, the DTU 10 MW file BlFract PitchAxis StrcTwst BMassDen
/// FlpStff EdgStff GJStff ...); without a recognisable header row, the first five columns in that order.
void table_columns(const std::vector<std::string>& lines, std::size_t table, const std::string& path, ErrorList& errs,
                   std::size_t (&col)[5]) {
  const char* names[5] = {"BlFract", "StrcTwst", "BMassDen", "FlpStff", "EdgStff"};
  if (table + 1 < lines.size()) {
    const auto head = tokens(lines[table + 1]);
    int found = 0;
    std::size_t idx[5] = {0, 0, 0, 0, 0};
    for (int c = 0; c < 5; ++c)
      for (std::size_t k = 0; k < head.size(); ++k)
        if (head[k] == names[c]) {
          idx[c] = k;
          ++found;
          break;
        }
    if (found == 5) {
      for (int c = 0; c < 5; ++c) col[c] = idx[c];
    } else if (found > 0) {
      errs.add(path + ":" + std::to_string(table + 2) + ": the header row names only some of BlFract StrcTwst BMassDen FlpStff EdgStff: '" +
               lines[table + 1] + "'");
      errs.throw_if_any();
    }
  }
}

/// The modal parameters, before and after the table (the mode shapes follow it); the missing ones
/// listed in b.missing_modal.
void read_modal_parameters(const std::vector<std::string>& lines, std::size_t table, int rows, const std::string& path,
                           ErrorList& errs, ElastoDynBlade& b) {
  std::map<std::string, double> modal;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > table && i < table + 3 + static_cast<std::size_t>(std::max(rows, 0))) continue;  // the table
    const auto t = tokens(lines[i]);
    if (t.size() < 2) continue;
    const std::string k = modal_key(t[1]);
    if (k.empty()) continue;
    double v = 0.0;
    if (!parse_double(t[0], v))
      errs.add(path + ":" + std::to_string(i + 1) + ": " + t[1] + ": '" + t[0] + "' is not a number");
    else
      modal[k] = v;
  }
  auto take = [&](const std::string& key, double& out) {
    const auto it = modal.find(key);
    if (it == modal.end())
      b.missing_modal.push_back(key);
    else
      out = it->second;
  };
  take("BldFlDmp1", b.flap_damping_pct[0]);
  take("BldFlDmp2", b.flap_damping_pct[1]);
  take("BldEdDmp1", b.edge_damping_pct);
  take("FlStTunr1", b.flap_stiffness_tuner[0]);
  take("FlStTunr2", b.flap_stiffness_tuner[1]);
  take("AdjFlSt", b.adj_flap_stiffness);
  take("AdjEdSt", b.adj_edge_stiffness);
  for (int p = 2; p <= 6; ++p) {
    take("BldFl1Sh" + std::to_string(p), b.flap1_shape[static_cast<std::size_t>(p - 2)]);
    take("BldFl2Sh" + std::to_string(p), b.flap2_shape[static_cast<std::size_t>(p - 2)]);
    take("BldEdgSh" + std::to_string(p), b.edge1_shape[static_cast<std::size_t>(p - 2)]);
  }
}

}  // namespace

ElastoDynBlade read_elastodyn_blade(const std::string& path) {
  const std::vector<std::string> lines = openfast_text::read_lines(path, "ElastoDyn blade file");
  ErrorList errs;
  auto at = [&](std::size_t i) { return path + ":" + std::to_string(i + 1) + ": "; };
  ElastoDynBlade b;
  b.path = path;
  long n = -1;
  bool have_adj = false;
  std::size_t table = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("DISTRIBUTED BLADE PROPERTIES") != std::string::npos) {
      table = i;
      break;
    }
    const auto t = tokens(lines[i]);
    if (t.size() < 2 || (t[1] != "NBlInpSt" && t[1] != "AdjBlMs")) continue;
    double v = 0.0;
    if (!parse_double(t[0], v)) {
      errs.add(at(i) + t[1] + ": '" + t[0] + "' is not a number");
      continue;
    }
    if (t[1] == "NBlInpSt" && !openfast_text::parse_integer(t[0], 2, std::numeric_limits<int>::max(), n)) {
      errs.add(at(i) + "NBlInpSt = " + t[0] + " must be an integer in 2 .. " + std::to_string(std::numeric_limits<int>::max()));
      n = 0;
    }
    if (t[1] == "AdjBlMs") {
      b.adj_mass = v;
      have_adj = true;
    }
  }
  if (n < 0) errs.add(path + ": parameter NBlInpSt not found");
  if (!have_adj) errs.add(path + ": parameter AdjBlMs not found");
  else if (!(b.adj_mass > 0.0)) errs.add(path + ": AdjBlMs must be > 0");
  if (table == lines.size()) errs.add(path + ": no DISTRIBUTED BLADE PROPERTIES table");
  errs.throw_if_any();

  std::size_t col[5] = {0, 1, 2, 3, 4};
  table_columns(lines, table, path, errs, col);
  std::size_t n_needed = 0;
  for (std::size_t c : col) n_needed = std::max(n_needed, c + 1);

  const int rows = static_cast<int>(n);
  for (int r = 0; r < rows; ++r) {
    const std::size_t i = table + 3 + static_cast<std::size_t>(r);  // header, names, units, rows
    if (i >= lines.size()) {
      errs.add(path + ": the table ends after " + std::to_string(r) + " rows, NBlInpSt = " + std::to_string(rows) +
               " expected");
      break;
    }
    const auto t = tokens(lines[i]);
    double v[5];
    bool ok = t.size() >= n_needed;
    for (int c = 0; ok && c < 5; ++c) ok = parse_double(t[col[c]], v[c]);
    if (!ok) {
      errs.add(at(i) + "table row " + std::to_string(r + 1) + ": expected " + std::to_string(n_needed) +
               " numbers (with BlFract StrcTwst BMassDen FlpStff EdgStff), got '" + lines[i] + "'");
      continue;
    }
    if (!b.span_fraction.empty() && !(v[0] > b.span_fraction.back()))
      errs.add(at(i) + "BlFract = " + t[col[0]] + " is not above the previous station's");
    if (!(v[2] > 0.0)) errs.add(at(i) + "BMassDen = " + t[col[2]] + " must be > 0");
    b.span_fraction.push_back(v[0]);
    b.twist_deg.push_back(v[1]);
    b.mass_per_length_kgm.push_back(v[2]);
    b.flap_stiffness_Nm2.push_back(v[3]);
    b.edge_stiffness_Nm2.push_back(v[4]);
  }
  if (errs.empty() && (b.span_fraction.front() != 0.0 || b.span_fraction.back() != 1.0))
    errs.add(path + ": BlFract must run from 0 to 1 (ElastoDyn's requirement)");

  read_modal_parameters(lines, table, rows, path, errs, b);
  errs.throw_if_any();
  return b;
}

}  // namespace fowt::io
