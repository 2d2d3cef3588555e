#include "apps/load_case_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_row.hpp"
#include "io/output_file.hpp"
#include "post/extreme_value.hpp"
#include "post/fatigue.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

constexpr double kYear_s = 365.25 * 86400.0;  // as `fowtsim fatigue --life-years`

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string fmt_m(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", m);
  return b;
}

/// One ok time-domain row of the table: its label columns and metrics.
struct Record {
  std::size_t design = 0;
  std::map<std::string, std::string> label;
  std::map<std::string, double> metric;
  std::string group;  ///< the condition: every label but seed, rng_seed, probability
};

double value(const Record& r, const std::string& m) {
  auto it = r.metric.find(m);
  return it == r.metric.end() ? NAN : it->second;
}

/// A channel's metric of one kind (`_del_m3_`, `_max_`) in the summary: channel -> (metric, unit).
std::vector<std::pair<std::string, std::string>> find_metrics(const SweepSummary& sum, const std::vector<std::string>& channels,
                                                               const std::string& infix, std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& m : sum.metrics) {
    const std::size_t k = m.find(infix);
    if (k == std::string::npos || k == 0) continue;
    const std::string ch = m.substr(0, k);
    if (!channels.empty() && std::find(channels.begin(), channels.end(), ch) == channels.end()) continue;
    out.push_back({m, m.substr(k + infix.size())});
    names.push_back(ch);
  }
  return out;
}

void write_whole(const fs::path& p, const std::string& text) {
  io::write_staged(p.string(), [&](std::ostream& f) { f << text; }, "sweep");
}

const LoadCaseDlc* dlc_info(const StudyDefinition& st, const std::string& id) {
  for (const auto& d : st.load_cases.dlcs)
    if (d.id == id) return &d;
  return nullptr;
}

std::string fatigue_table(const StudyDefinition& st, const SweepSummary& sum, const std::vector<Record>& recs, int n_missing) {
  const double life_s = st.load_cases.design_life_years * kYear_s, feq = st.fatigue.f_eq_hz;
  std::ostringstream o;
  o << "# fowtsim load-case fatigue (" << st.path << "): rainflow ASTM E1049 with half cycles, short-term DEL_j = (sum n S^m / (f_eq T_j))^(1/m), "
    << "f_eq " << num(feq) << " Hz; bin: (sum_j DEL_j^m T_j / sum_j T_j)^(1/m) over its seeds; lifetime (MLife): DEL_life = (sum_j w_j (T_life/T_j) "
    << "DEL_j^m f_eq T_j / (f_eq T_life))^(1/m), w_j = availability x bin probability / the bin's records, T_life "
    << num(st.load_cases.design_life_years) << " years of 365.25 days, availability " << num(st.load_cases.availability)
    << "; damage = N_eq,life (DEL_life/S_ref)^m / N_ref (Miner); " << n_missing << " fatigue design(s) not ok left out\n";
  o << "kind,dlc,wind_mps,probability,records,channel,unit,m,n_eq,del,damage\n";
  for (double m : st.fatigue.m) {
    std::vector<std::string> chs;
    const auto cols = find_metrics(sum, st.fatigue.channels, "_del_m" + fmt_m(m) + "_", chs);
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const std::string& metric = cols[c].first;
      const StudySnCurve* sn = nullptr;
      for (const auto& s : st.fatigue.sn)
        if (s.channel == chs[c] && s.m == m) sn = &s;
      // The bins, in the order they first appear.
      std::vector<std::string> order;
      std::map<std::string, std::vector<const Record*>> bins;
      for (const Record& r : recs) {
        if (!bins.count(r.group)) order.push_back(r.group);
        bins[r.group].push_back(&r);
      }
      std::vector<post::LifetimeShare> shares;
      double p_total = 0.0;
      for (const auto& g : order) {
        const auto& b = bins[g];
        double num_sum = 0.0, t_sum = 0.0;
        for (const Record* r : b) {
          const double del = value(*r, metric), t = value(*r, "fatigue_duration_s");
          num_sum += std::pow(del, m) * t;
          t_sum += t;
          shares.push_back({std::pow(del, m) * feq * t, t,
                            st.load_cases.availability * std::strtod(r->label.at("probability").c_str(), nullptr) / static_cast<double>(b.size())});
        }
        const double p = std::strtod(b[0]->label.at("probability").c_str(), nullptr);
        p_total += p;
        o << "bin," << io::csv_field(b[0]->label.at("dlc")) << "," << b[0]->label.at("wind_mps") << "," << num(p) << "," << b.size() << ","
          << chs[c] << "," << cols[c].second << "," << fmt_m(m) << "," << num(feq * t_sum / static_cast<double>(b.size())) << ","
          << num(std::pow(num_sum / t_sum, 1.0 / m)) << ",\n";
      }
      if (shares.empty()) continue;
      const double del_life = post::lifetime_del(shares, m, life_s, feq * life_s);
      std::string damage;
      if (sn) damage = num(post::lifetime_damage(shares, post::SnCurve{sn->m, sn->s_ref, sn->n_ref}, life_s));
      o << "lifetime,,," << num(p_total) << "," << shares.size() << "," << chs[c] << "," << cols[c].second << "," << fmt_m(m) << ","
        << num(feq * life_s) << "," << num(del_life) << "," << damage << "\n";
    }
  }
  return o.str();
}

/// The partial safety factor makes an extreme more severe in its own direction: a maximum, and a
/// negative minimum, times the factor; a positive minimum (a line's least tension) divided by it.
double design_value(double characteristic, double factor, bool is_max) {
  return is_max || characteristic < 0.0 ? characteristic * factor : characteristic / factor;
}

std::string extremes_table(const StudyDefinition& st, const SweepSummary& sum, const std::vector<Record>& all, int n_missing) {
  std::vector<std::string> want = st.extremes.channels;
  if (want.empty()) want = st.fatigue.channels;
  if (want.empty()) want = st.td_channels;
  std::ostringstream o;
  o << "# fowtsim load-case extremes (" << st.path << "): per DLC and channel, per condition (the DLC's designs but for their seed) the mean "
    << "of the seeds' maxima (minima); the governing condition's (the largest mean maximum, the smallest mean minimum)";
  if (st.extremes.gumbel)
    o << "; Gumbel by the method of moments (beta = s sqrt(6)/pi, mu = mean - 0.5772 beta) and its " << num(st.extremes.quantile)
      << " quantile as the characteristic value (the mean with one seed)";
  o << "; design value = characteristic x partial safety factor (a positive minimum divided by it); " << n_missing << " design(s) not ok left out\n";
  o << "dlc,channel,unit,extreme,safety_factor,seeds,wind_mps,hs_m,tp_s,condition,mean,std,gumbel_mu,gumbel_beta,gumbel_value,characteristic,design_value\n";
  for (const auto& d : st.load_cases.dlcs) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<const Record*>> groups;
    for (const Record& r : all)
      if (r.label.at("dlc") == d.id) {
        if (!groups.count(r.group)) order.push_back(r.group);
        groups[r.group].push_back(&r);
      }
    if (order.empty()) continue;
    for (const char* ext : {"max", "min"}) {
      const bool is_max = std::string(ext) == "max";
      std::vector<std::string> chs;
      const auto cols = find_metrics(sum, want, std::string("_") + ext + "_", chs);
      for (std::size_t c = 0; c < cols.size(); ++c) {
        // The governing condition: the largest mean of the seeds' maxima (smallest of the minima).
        const std::string* best = nullptr;
        double best_mean = NAN;
        for (const auto& g : order) {
          double s = 0.0;
          for (const Record* r : groups[g]) s += value(*r, cols[c].first);
          const double mean = s / static_cast<double>(groups[g].size());
          if (!std::isfinite(mean)) continue;
          if (!best || (is_max ? mean > best_mean : mean < best_mean)) {
            best = &g;
            best_mean = mean;
          }
        }
        if (!best) continue;
        const auto& gr = groups[*best];
        std::vector<double> x;
        for (const Record* r : gr) x.push_back((is_max ? 1.0 : -1.0) * value(*r, cols[c].first));
        double sd = NAN, mu = NAN, beta = NAN, gv = NAN;
        if (x.size() >= 2) {
          double ss = 0.0;
          for (double v : x) ss += (v + (is_max ? -best_mean : best_mean)) * (v + (is_max ? -best_mean : best_mean));
          sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
          const post::GumbelFit g = post::gumbel_moments(x);  // of the maxima, or of the minima negated
          mu = is_max ? g.mu : -g.mu;
          beta = g.beta;
          gv = (is_max ? 1.0 : -1.0) * g.quantile(st.extremes.quantile);
        }
        // The Gumbel quantile when asked for and fitted (two seeds or more), else the seeds' mean.
        const double ch = st.extremes.gumbel && std::isfinite(gv) ? gv : best_mean;
        const Record& r0 = *gr[0];
        std::string cond;
        for (const char* k : {"yaw_deg", "event_time_s", "broken_line"})
          if (r0.label.count(k) && !r0.label.at(k).empty()) cond += (cond.empty() ? "" : " ") + std::string(k) + "=" + r0.label.at(k);
        o << io::csv_field(d.id) << "," << chs[c] << "," << cols[c].second << "," << ext << "," << num(d.safety_factor) << "," << gr.size() << ","
          << r0.label.at("wind_mps") << "," << r0.label.at("hs_m") << "," << r0.label.at("tp_s") << "," << io::csv_field(cond) << "," << num(best_mean) << ","
          << num(sd) << "," << (st.extremes.gumbel ? num(mu) : "") << "," << (st.extremes.gumbel ? num(beta) : "") << ","
          << (st.extremes.gumbel ? num(gv) : "") << "," << num(ch) << "," << num(design_value(ch, d.safety_factor, is_max)) << "\n";
      }
    }
  }
  return o.str();
}

}  // namespace

std::vector<std::string> write_load_case_report(const fs::path& out, const StudyDefinition& st, const SweepSummary& sum) {
  std::size_t td = sum.stages.size();
  for (std::size_t s = 0; s < sum.stages.size(); ++s)
    if (sum.stages[s] == "time_domain") td = s;
  if (td == sum.stages.size()) return {};
  std::vector<Record> all, fatigue;
  int missing_all = 0, missing_fatigue = 0;
  for (std::size_t i = 0; i < sum.results.size(); ++i) {
    Record r;
    r.design = i + 1;
    for (std::size_t j = 0; j < st.parameters.size(); ++j) r.label[st.parameters[j].name] = st.design_values[i][j];
    for (std::size_t j = 0; j < st.parameters.size(); ++j) {
      const std::string& n = st.parameters[j].name;
      if (n != "seed" && n != "rng_seed" && n != "probability") r.group += n + "=" + st.design_values[i][j] + ";";
    }
    const StageResult& res = sum.results[i][td];
    const LoadCaseDlc* d = dlc_info(st, r.label["dlc"]);
    const bool in_fatigue = d && d->fatigue && !r.label["probability"].empty();
    if (res.status != "ok") {
      ++missing_all;
      if (in_fatigue) ++missing_fatigue;
      continue;
    }
    for (const auto& [k, v] : res.metrics) r.metric[k] = v;
    all.push_back(r);
    if (in_fatigue) fatigue.push_back(r);
  }
  std::vector<std::string> files;
  if (st.fatigue.enabled && !fatigue.empty()) {
    const fs::path p = out / "fatigue.csv";
    write_whole(p, fatigue_table(st, sum, fatigue, missing_fatigue));
    files.push_back(p.string());
  }
  const fs::path p = out / "extremes.csv";
  write_whole(p, extremes_table(st, sum, all, missing_all));
  files.push_back(p.string());
  return files;
}

}  // namespace fowt::apps
