/// \file Full-field turbulent wind with Taylor's frozen turbulence, trilinear in (y', z', time).
#include "aero/full_field_wind.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace fowt::aero {

namespace {
/// Points within this fraction of a cell outside the grid are on its edge (InflowWind's GridTol).
constexpr double kGridTol = 1e-3;
}  // namespace

void FullFieldData::validate() const {
  const std::string w = (source.empty() ? std::string("full-field wind") : source) + ": ";
  if (ny < 2 || nz < 2) throw InputError(w + "grid of " + std::to_string(ny) + " x " + std::to_string(nz) +
                                         " points (y x z); expected at least 2 x 2");
  if (nt < 2) throw InputError(w + std::to_string(nt) + " time steps; expected at least 2");
  if (n_tower < 0) throw InputError(w + "negative number of tower points");
  if (!(dy_m > 0.0 && dz_m > 0.0 && dt_s > 0.0) || !std::isfinite(dy_m) || !std::isfinite(dz_m) || !std::isfinite(dt_s))
    throw InputError(w + "grid spacings dy, dz and the time step dt must be finite and > 0");
  if (!(mean_speed_ms > 0.0) || !std::isfinite(mean_speed_ms))
    throw InputError(w + "mean hub-height speed " + std::to_string(mean_speed_ms) +
                     " m/s; expected > 0 (Taylor's frozen turbulence convects the grid at it)");
  if (!std::isfinite(z_bottom_m) || !std::isfinite(hub_height_m))
    throw InputError(w + "grid bottom and hub height must be finite");
  const std::size_t ng = static_cast<std::size_t>(nt) * nz * ny * 3;
  const std::size_t ntw = static_cast<std::size_t>(nt) * n_tower * 3;
  if (grid.size() != ng || tower.size() != ntw)
    throw InputError(w + "data arrays have " + std::to_string(grid.size()) + " grid and " +
                     std::to_string(tower.size()) + " tower values; expected " + std::to_string(ng) + " and " +
                     std::to_string(ntw));
}

FullFieldWind::FullFieldWind(FullFieldData data, const FullFieldOptions& options)
    : FullFieldWind(std::make_shared<const FullFieldData>(std::move(data)), options) {}

FullFieldWind::FullFieldWind(std::shared_ptr<const FullFieldData> data, const FullFieldOptions& options)
    : data_(std::move(data)), d_(*data_), o_(options) {
  d_.validate();
  if (!std::isfinite(o_.direction_rad) || !(std::abs(o_.upflow_rad) < 0.5 * kPi) || !std::isfinite(o_.surface_level_m))
    throw InputError(d_.source + ": direction must be finite, upflow within (-90, 90) deg, surface level finite");
  rot_ = (Eigen::AngleAxisd(o_.direction_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(-o_.upflow_rad, Vec3::UnitY()))
             .toRotationMatrix();
  pivot_ = Vec3(0.0, 0.0, o_.surface_level_m + d_.hub_height_m);
  y_half_m_ = 0.5 * (d_.ny - 1) * d_.dy_m;
  x0_m_ = d_.periodic ? 0.0 : y_half_m_;
  z_top_m_ = d_.z_bottom_m + (d_.nz - 1) * d_.dz_m;
}

double FullFieldWind::t_begin_s() const { return d_.periodic ? 0.0 : -x0_m_ / d_.mean_speed_ms; }
double FullFieldWind::t_end_s() const {
  return d_.periodic ? d_.nt * d_.dt_s : (d_.nt - 1) * d_.dt_s - x0_m_ / d_.mean_speed_ms;
}

void FullFieldWind::fail(const char* what, double t_s, const Vec3& x_m) const {
  std::ostringstream os;
  os << d_.source << ": wind at t = " << t_s << " s, point (" << x_m.x() << ", " << x_m.y() << ", " << x_m.z()
     << ") m: " << what << ". The grid spans y' in [" << -y_half_m_ << ", " << y_half_m_ << "] m, heights ["
     << d_.z_bottom_m << ", " << z_top_m_ << "] m above the surface (" << d_.n_tower << " tower points below)";
  if (!d_.periodic) os << ", times [" << t_begin_s() << ", " << t_end_s() << "] s at x' = 0";
  os << ". Enlarge the TurbSim grid or duration, or set wind.out_of_grid: clamp";
  throw NumericalError(os.str());
}

Vec3 FullFieldWind::velocity(double t_s, const Vec3& x_m) const {
  if (!std::isfinite(t_s) || !x_m.allFinite()) fail("time or position is not finite", t_s, x_m);
  if (!(x_m.z() - o_.surface_level_m > 0.0)) return Vec3::Zero();
  const Vec3 pw = rot_.transpose() * (x_m - pivot_);  // wind frame, relative to the hub point
  const double h = pw.z() + d_.hub_height_m;         // height above the surface in the wind frame
  if (!(h > 0.0)) return Vec3::Zero();
  const bool strict = o_.out_of_grid == OutOfGrid::error;

  // Time: Taylor's frozen turbulence, tau = t + (x0 - x')/U.
  double s = (t_s + (x0_m_ - pw.x()) / d_.mean_speed_ms) / d_.dt_s;
  int it0 = 0, it1 = 1;
  if (d_.periodic) {
    const double n = d_.nt;
    s = std::fmod(s, n);
    if (s < 0.0) s += n;
    if (!(s < n)) s = 0.0;  // rounding of a tiny negative value
    it0 = std::min(static_cast<int>(s), d_.nt - 1);
    it1 = it0 + 1 == d_.nt ? 0 : it0 + 1;
  } else {
    const double smax = d_.nt - 1;
    if (strict && (s < -kGridTol || s > smax + kGridTol)) fail("outside the time span of the file", t_s, x_m);
    s = std::clamp(s, 0.0, smax);
    it0 = std::min(static_cast<int>(s), d_.nt - 2);
    it1 = it0 + 1;
  }
  const double ft = std::clamp(s - it0, 0.0, 1.0);

  const float* g = d_.grid.data();
  const auto lerp_t = [ft](const float* a, const float* b) {
    return Vec3((1.0 - ft) * a[0] + ft * b[0], (1.0 - ft) * a[1] + ft * b[1], (1.0 - ft) * a[2] + ft * b[2]);
  };
  // Bilinear in (y', z') on the time slice `it`, at cell (iy0, iz0) with fractions (fy, fz).
  const auto bilinear = [&](int it, int iy0, int iz0, double fy, double fz) {
    const float* a = g + d_.grid_index(it, iz0, iy0);
    const float* b = g + d_.grid_index(it, iz0, iy0 + 1);
    const float* c = g + d_.grid_index(it, iz0 + 1, iy0);
    const float* e = g + d_.grid_index(it, iz0 + 1, iy0 + 1);
    Vec3 v;
    for (int k = 0; k < 3; ++k)
      v[k] = (1.0 - fz) * ((1.0 - fy) * a[k] + fy * b[k]) + fz * ((1.0 - fy) * c[k] + fy * e[k]);
    return v;
  };
  const auto y_cell = [&](int& iy0, double& fy) {
    double gy = (pw.y() + y_half_m_) / d_.dy_m;
    if (strict && (gy < -kGridTol || gy > d_.ny - 1 + kGridTol)) fail("beside the grid (|y'| too large)", t_s, x_m);
    gy = std::clamp(gy, 0.0, static_cast<double>(d_.ny - 1));
    iy0 = std::min(static_cast<int>(gy), d_.ny - 2);
    fy = gy - iy0;
  };

  double gz = (h - d_.z_bottom_m) / d_.dz_m;
  if (strict && gz > d_.nz - 1 + kGridTol) fail("above the grid", t_s, x_m);
  Vec3 u;
  if (gz >= -kGridTol) {  // in the grid (or on its edge)
    gz = std::clamp(gz, 0.0, static_cast<double>(d_.nz - 1));
    const int iz0 = std::min(static_cast<int>(gz), d_.nz - 2);
    const double fz = gz - iz0;
    int iy0 = 0;
    double fy = 0.0;
    y_cell(iy0, fy);
    const Vec3 v0 = bilinear(it0, iy0, iz0, fy, fz);
    const Vec3 v1 = bilinear(it1, iy0, iz0, fy, fz);
    u = (1.0 - ft) * v0 + ft * v1;
  } else if (d_.n_tower > 0) {  // below the grid, along the tower line (y' ignored)
    const float* tw = d_.tower.data();
    const double k = (d_.z_bottom_m - h) / d_.dz_m;  // > 0: tower point index, 0 at the grid bottom
    const int klast = d_.n_tower - 1;
    if (k <= klast) {
      const int k0 = std::min(static_cast<int>(k), klast - 1);  // klast >= 1 here since k > 0
      const double fk = k - k0;
      const Vec3 a = lerp_t(tw + d_.tower_index(it0, k0), tw + d_.tower_index(it1, k0));
      const Vec3 b = lerp_t(tw + d_.tower_index(it0, k0 + 1), tw + d_.tower_index(it1, k0 + 1));
      u = (1.0 - fk) * a + fk * b;
    } else {  // below the last tower point: linearly to zero at the surface
      const double z_last = d_.z_bottom_m - klast * d_.dz_m;  // > h > 0
      u = (h / z_last) * lerp_t(tw + d_.tower_index(it0, klast), tw + d_.tower_index(it1, klast));
    }
  } else {  // below a grid without tower points
    if (strict) fail("below the grid, and the file has no tower points", t_s, x_m);
    int iy0 = 0;
    double fy = 0.0;
    y_cell(iy0, fy);
    const Vec3 v0 = bilinear(it0, iy0, 0, fy, 0.0);
    const Vec3 v1 = bilinear(it1, iy0, 0, fy, 0.0);
    u = (h / d_.z_bottom_m) * ((1.0 - ft) * v0 + ft * v1);  // z_bottom > h > 0
  }
  return rot_ * u;
}

}  // namespace fowt::aero
