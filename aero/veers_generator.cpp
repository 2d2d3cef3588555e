/// \file The Veers (Sandia) full-field generator (TurbSim's IECKAI model); see the header.
#include "aero/veers_generator.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <sstream>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "aero/turbulence_coherence.hpp"
#include "aero/turbulence_spectrum.hpp"
#include "core/types.hpp"
#include "core/error.hpp"

namespace fowt::aero {

namespace {

bool smooth(long n) {  // only the factors 2, 3, 5, 7 (fast radices of Eigen's kissfft)
  for (long p : {2L, 3L, 5L, 7L})
    while (n % p == 0) n /= p;
  return n == 1;
}

/// The geometry of a grid spec: the grid rows and columns, the tower line.
struct Layout {
  int ny = 0, nz = 0, n_tower = 0;
  double dy = 0.0, dz = 0.0, z_bottom = 0.0;
  bool tower_top_on_grid = false;  ///< odd ny: tower point 0 is the grid's bottom-centre point
  int n_grid() const { return ny * nz; }
  int first_extra_tower() const { return tower_top_on_grid ? 1 : 0; }
  int n_points() const { return n_grid() + (n_tower - first_extra_tower()); }
  double y(int iy) const { return -0.5 * (ny - 1) * dy + iy * dy; }
};

Layout layout(const TurbulenceGridSpec& g) {
  Layout l;
  l.ny = g.ny;
  l.nz = g.nz;
  l.dy = g.width_m / (g.ny - 1);
  l.dz = g.height_m / (g.nz - 1);
  l.z_bottom = g.hub_height_m - 0.5 * g.height_m;
  if (g.tower_points) {
    l.n_tower = 1;
    while (l.z_bottom - l.n_tower * l.dz > 0.0) ++l.n_tower;
    l.tower_top_on_grid = g.ny % 2 == 1;
  }
  return l;
}

/// Uniform [0, 1) from the top 53 bits of a 64-bit draw (documented, implementation-independent).
inline double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

double mean_speed_at(const TurbulenceSpec& s, double z_m) {
  if (!(z_m > 0.0)) return 0.0;
  if (s.profile == MeanProfileKind::log)
    return z_m <= s.roughness_m ? 0.0
                                : s.reference_speed_ms * std::log(z_m / s.roughness_m) /
                                      std::log(s.reference_height_m / s.roughness_m);
  return s.reference_speed_ms * std::pow(z_m / s.reference_height_m, s.shear_exponent);
}

int turbulence_steps(const TurbulenceGridSpec& g) {
  long n = static_cast<long>(std::ceil(g.duration_s / g.dt_s - 1e-9));
  n = std::max(n, 4L);
  n = (n + 3) / 4 * 4;
  while (!smooth(n / 4)) n += 4;
  return static_cast<int>(n);
}

void validate(const TurbulenceSpec& s) {
  const std::string w = s.source + ": ";
  const TurbulenceGridSpec& g = s.grid;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(w + what);
  };
  need(g.ny >= 2 && g.nz >= 2, "the grid needs at least 2 x 2 points, got ny = " + std::to_string(g.ny) +
                                   ", nz = " + std::to_string(g.nz));
  need(static_cast<double>(g.ny) * g.nz <= 10000.0, "grid of " + std::to_string(g.ny) + " x " + std::to_string(g.nz) +
                                                        " points; at most 10000 points");
  need(g.width_m > 0.0 && std::isfinite(g.width_m), "grid width must be > 0 m");
  need(g.height_m > 0.0 && std::isfinite(g.height_m), "grid height must be > 0 m");
  need(g.hub_height_m > 0.0 && std::isfinite(g.hub_height_m), "hub height must be > 0 m");
  need(g.hub_height_m - 0.5 * g.height_m > 0.0,
       "the grid's bottom row (hub height - height/2 = " + std::to_string(g.hub_height_m - 0.5 * g.height_m) +
           " m) must be above the surface: hub height > height / 2");
  need(g.dt_s > 0.0 && std::isfinite(g.dt_s), "time step must be > 0 s");
  need(g.duration_s >= 2.0 * g.dt_s && std::isfinite(g.duration_s), "duration must be at least 2 time steps");
  need(g.duration_s / g.dt_s <= 1e7, "duration / dt above 1e7 steps");
  need(s.reference_speed_ms > 0.0 && std::isfinite(s.reference_speed_ms), "mean speed must be > 0 m/s");
  need(s.reference_height_m > 0.0 && std::isfinite(s.reference_height_m), "reference height must be > 0 m");
  need(std::isfinite(s.shear_exponent) && s.shear_exponent >= 0.0 && s.shear_exponent <= 1.0,
       "shear exponent must be in [0, 1]");
  if (s.profile == MeanProfileKind::log)
    need(s.roughness_m > 0.0 && s.roughness_m < std::min(s.reference_height_m, g.hub_height_m - 0.5 * g.height_m),
         "roughness length must be > 0 and below the grid's bottom row");
  need(s.sigma_u_ms >= 0.0 && std::isfinite(s.sigma_u_ms), "turbulence standard deviation must be >= 0");
  need(s.coherence_decrement > 0.0 && std::isfinite(s.coherence_decrement), "coherence decrement must be > 0");
  need(s.coherence_cutoff > 0.0 && s.coherence_cutoff < 0.1, "coherence cutoff must be in (0, 0.1)");
}

FullFieldData generate_turbulence(const TurbulenceSpec& s) {
  validate(s);
  const Layout g = layout(s.grid);
  const int N = turbulence_steps(s.grid), nh = N / 2;
  const int np = g.n_points();
  const double T = N * s.grid.dt_s, df = 1.0 / T;
  const double u_hub = mean_speed_at(s, s.grid.hub_height_m);
  const IecKaimalScales sc = iec_kaimal_scales(s.sigma_u_ms, s.grid.hub_height_m);

  // Canonical point order (that of the random draws): grid (iz, iy), then the extra tower points.
  std::vector<double> py(np), pz(np);
  for (int iz = 0; iz < g.nz; ++iz)
    for (int iy = 0; iy < g.ny; ++iy) {
      py[iz * g.ny + iy] = g.y(iy);
      pz[iz * g.ny + iy] = g.z_bottom + iz * g.dz;
    }
  for (int k = g.first_extra_tower(), p = g.n_grid(); k < g.n_tower; ++k, ++p) {
    py[p] = 0.0;
    pz[p] = g.z_bottom - k * g.dz;
  }
  // Coherence order: ascending height (the lowest tower point first, then the grid rows).
  CoherencePoints cp;
  std::vector<int> canon;  // coherence index -> canonical index
  for (int p = np - 1; p >= g.n_grid(); --p) {
    cp.level_start.push_back(static_cast<int>(canon.size()));
    canon.push_back(p);
  }
  for (int iz = 0; iz < g.nz; ++iz) {
    cp.level_start.push_back(static_cast<int>(canon.size()));
    for (int iy = 0; iy < g.ny; ++iy) canon.push_back(iz * g.ny + iy);
  }
  cp.level_start.push_back(np);
  for (int c : canon) {
    cp.y_m.push_back(py[c]);
    cp.z_m.push_back(pz[c]);
  }
  CoherenceFactor coh(cp);

  FullFieldData f;
  f.ny = g.ny;
  f.nz = g.nz;
  f.nt = N;
  f.n_tower = g.n_tower;
  f.dy_m = g.dy;
  f.dz_m = g.dz;
  f.dt_s = s.grid.dt_s;
  f.z_bottom_m = g.z_bottom;
  f.hub_height_m = s.grid.hub_height_m;
  f.mean_speed_ms = u_hub;
  f.periodic = true;
  f.source = s.source;
  f.grid.assign(static_cast<std::size_t>(g.n_grid()) * 3 * N, 0.0f);
  f.tower.assign(static_cast<std::size_t>(g.n_tower) * 3 * N, 0.0f);

  std::mt19937_64 rng(s.seed);
  std::vector<std::complex<float>> spec(static_cast<std::size_t>(np) * (nh + 1));
  Eigen::MatrixX2d x(np, 2), y(np, 2);
  std::vector<double> phase(np);
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  std::vector<std::complex<double>> half(nh + 1);
  std::vector<double> series(N);

  for (int c = 0; c < 3; ++c) {
    std::fill(spec.begin(), spec.end(), std::complex<float>(0.0f, 0.0f));
    for (int k = 1; k < nh; ++k) {
      const double fk = k * df;
      // Unscaled inverse FFT: x_n = sum over the whole Hermitian spectrum, so X_k = a_k / 2.
      const double amp = 0.5 * std::sqrt(2.0 * iec_kaimal_psd(fk, sc.sigma_ms[c], sc.length_m[c], u_hub) * df);
      for (int p = 0; p < np; ++p) phase[p] = 2.0 * kPi * unit(rng);
      if (c == 0) {
        coh.factor(iec_coherence_decay(fk, u_hub, sc.coherence_scale_m, s.coherence_decrement), s.coherence_cutoff);
        for (int i = 0; i < np; ++i) {
          x(i, 0) = std::cos(phase[canon[i]]);
          x(i, 1) = std::sin(phase[canon[i]]);
        }
        coh.apply(x, y);
        for (int i = 0; i < np; ++i)
          spec[static_cast<std::size_t>(canon[i]) * (nh + 1) + k] =
              std::complex<float>(static_cast<float>(amp * y(i, 0)), static_cast<float>(amp * y(i, 1)));
      } else {  // v, w: no coherence between points (TurbSim's IEC models: SCMod2, SCMod3 = NONE)
        for (int p = 0; p < np; ++p)
          spec[static_cast<std::size_t>(p) * (nh + 1) + k] =
              std::complex<float>(static_cast<float>(amp * std::cos(phase[p])), static_cast<float>(amp * std::sin(phase[p])));
      }
    }
    for (int p = 0; p < np; ++p) {
      const std::complex<float>* sp = spec.data() + static_cast<std::size_t>(p) * (nh + 1);
      for (int k = 0; k <= nh; ++k) half[k] = std::complex<double>(sp[k].real(), sp[k].imag());
      fft.inv(series.data(), half.data(), N);
      const double mean = c == 0 ? mean_speed_at(s, pz[p]) : 0.0;
      if (p < g.n_grid()) {
        const int iz = p / g.ny, iy = p % g.ny;
        for (int it = 0; it < N; ++it) f.grid[f.grid_index(it, iz, iy) + c] = static_cast<float>(mean + series[it]);
      } else {
        const int kt = g.first_extra_tower() + (p - g.n_grid());
        for (int it = 0; it < N; ++it) f.tower[f.tower_index(it, kt) + c] = static_cast<float>(mean + series[it]);
      }
    }
  }
  if (g.tower_top_on_grid)  // tower point 0 is the grid's bottom-centre point
    for (int it = 0; it < N; ++it)
      for (int c = 0; c < 3; ++c) f.tower[f.tower_index(it, 0) + c] = f.grid[f.grid_index(it, 0, g.ny / 2) + c];
  return f;
}

}  // namespace fowt::aero
