#pragma once
/// \file Second-order slow-drift loads from panel-code data: the mean-drift coefficients (the
/// diagonal of the difference-frequency QTF, e.g. WAMIT's .12d) and Newman's approximation of the
/// off-diagonal terms (J. N. Newman, "Second-order, slowly-varying forces on vessels in irregular
/// waves", Int. Symp. Dynamics of Marine Vehicles and Structures in Waves, London, 1974):
///   F(t) = sum_i sum_j a_i a_j (T_ii + T_jj)/2 cos((w_i - w_j) t + e_i - e_j) = Re[conj(Z) W],
///   Z(t) = sum_i a_i exp(i(w_i t + e_i)),  W(t) = sum_j a_j T_jj exp(i(w_j t + e_j)),
/// with a_i, w_i, e_i the components' amplitude, frequency and phase at the origin (a regular wave
/// of amplitude a: the mean drift T(w) a^2, the convention of WAMIT's QTF: F = Re sum A_i A_j* F_ij).
/// The loads act in the global frame about the reference point at the mean pose (the body's motion
/// is small on the drift's length scale); components of other headings than the tabulated ones
/// are an input error. `method: full` (the off-diagonal terms from the file instead of Newman's
/// approximation): the QTF constructor below, hydro/drift_qtf.hpp.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "hydro/wave_component.hpp"

namespace fowt::hydro {

struct DriftQtf;  // hydro/drift_qtf.hpp

/// Mean-drift coefficients T_kk(w) [N/m^2 for forces, N m/m^2 for moments] per wave heading.
struct DriftCoefficients {
  struct Heading {
    double direction_rad = 0.0;
    std::vector<double> omega_rads;  ///< ascending
    std::vector<Vec6> coefficient;   ///< surge, sway, heave, roll, pitch, yaw
    bool operator==(const Heading&) const = default;
  };
  std::vector<Heading> headings;
  std::string source;  ///< for messages: the file it came from
  bool operator==(const DriftCoefficients&) const = default;
};

class WaveDrift {
 public:
  /// Tabulates the slow-drift loads of the sea `components` on [0, t_end + dt] every `dt_s` (the
  /// loads vary at difference frequencies; `dt_s` a tenth of the shortest wave period is ample).
  /// Throws InputError if a component's direction is not among the tabulated headings (1 deg).
  WaveDrift(const DriftCoefficients& c, const std::vector<WaveComponent>& components, double t_end_s, double dt_s);
  /// `method: full`: the loads of the full difference-frequency QTF `q` (convention in
  /// hydro/drift_qtf.hpp) on [0, t_end], tabulated every `dt_s` or finer (hydro/wave_drift_full.cpp).
  /// Throws InputError if a component's direction, or a pair of them, has no block in `q`.
  WaveDrift(const DriftQtf& q, const std::vector<WaveComponent>& components, double t_end_s, double dt_s);
  /// The loads at t (linear interpolation of the table; constant beyond its end).
  Vec6 loads(double t_s) const;
  /// T_kk at a frequency (linear in w between the tabulated values, 0 at w = 0, constant beyond).
  static Vec6 coefficient(const DriftCoefficients::Heading& h, double omega_rads);
  /// The table's time step [s] (the QTF constructor may refine the requested one).
  double step_s() const { return dt_; }

 private:
  double dt_ = 1.0;
  std::vector<Vec6> table_;
};

}  // namespace fowt::hydro
