#pragma once
/// \file The full difference-frequency QTF of a panel code (WAMIT .12d) for the slow-drift loads of
/// `platform.wave_drift` with `method: full` (the load table: WaveDrift's QTF constructor,
/// hydro/wave_drift.hpp). The convention is WAMIT's (User Manual v7, ch. 11 "second-order
/// output"; HydroDyn's DiffQTF_InitCalc, OpenFAST modules/hydrodyn/src/WAMIT2.f90, the same):
///   F_k(t) = Re sum_i sum_j A_i conj(A_j) Q_k(w_i, w_j, b_i, b_j) exp(i (w_i - w_j) t)
/// over ALL ordered pairs (i, j) of wave components, A_i = a_i exp(i e_i) the complex amplitude at
/// the origin (eta = Re sum_i A_i exp(i w_i t)), b the travel directions. Q is Hermitian,
/// Q(w_j, w_i, b_j, b_i) = conj Q(w_i, w_j, b_i, b_j), so
///   F_k(t) = sum_i a_i^2 Re Q_k(w_i, w_i) + 2 Re sum_{w_i > w_j} A_i conj(A_j) Q_k(w_i, w_j) exp(i (w_i - w_j) t),
/// a regular wave gives the mean drift a^2 Q(w, w), and a bichromatic sea
/// a1^2 Q11 + a2^2 Q22 + 2 Re[A1 conj(A2) Q12 exp(i (w1 - w2) t)].
#include <array>
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace fowt::hydro {

struct DriftQtf {
  /// Q of the six DOFs at one (w1, w2) [N/m^2 for forces, N m/m^2 for moments], global frame
  /// about the reference point.
  using Entry = std::array<std::complex<double>, 6>;
  /// Q for one ordered pair of headings on the whole grid (both triangles filled):
  /// q[a * n + b] = Q(omega_rads[a], omega_rads[b], beta1, beta2), n = omega_rads.size().
  struct Block {
    double beta1_rad = 0.0;
    double beta2_rad = 0.0;
    std::vector<Entry> q;
    bool operator==(const Block&) const = default;
  };
  /// Where a frequency lies on the grid: cell [omega[i], omega[i+1]] at fraction s; inside = within
  /// the tabulated range (1e-4 relative slack: the file's periods have 5 significant digits).
  struct GridPoint {
    std::size_t i = 0;
    double s = 0.0;
    bool inside = false;
    bool operator==(const GridPoint&) const = default;
  };

  std::vector<double> omega_rads;  ///< ascending, >= 2 values, shared by all blocks
  std::vector<Block> blocks;       ///< every ordered heading pair the file (or its mirror) holds
  /// Pairs with w_i - w_j above it are left out of the loads [rad/s]; 0 = none left out (the
  /// widest difference the table covers: pairs beyond it have a frequency outside the table).
  double max_difference_rads = 0.0;
  std::string source;  ///< for messages: the file it came from

  /// The block of headings (beta1, beta2) within 1 deg; null if the file has none.
  const Block* block(double beta1_rad, double beta2_rad) const;
  GridPoint locate(double omega_rads) const;
  /// Q(w1, w2): linear on the two triangles of each grid cell split along its diagonal from
  /// (omega[i], omega[j]) to (omega[i+1], omega[j+1]); continuous, exact at the nodes, Hermitian,
  /// and on the diagonal w1 = w2 the linear interpolation of the mean-drift curve Q(w, w) (the one
  /// `method: newman` uses). Zero if either frequency is outside the tabulated range.
  Entry value(const Block& b, const GridPoint& w1, const GridPoint& w2) const;
  Entry value(const Block& b, double w1_rads, double w2_rads) const { return value(b, locate(w1_rads), locate(w2_rads)); }
  bool operator==(const DriftQtf&) const = default;
};

}  // namespace fowt::hydro
