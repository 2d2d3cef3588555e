#pragma once
/// \file Frequency-domain response of the linear model to regular waves of unit amplitude:
///   X(omega, beta) = [-omega^2 M + i omega B + K]^-1 F(omega, beta)
/// with the wave elevation at the global origin Re{e^{i omega t}} (RAO phase: lead of the response
/// over that elevation, docs/conventions.md travel direction beta).
///
/// Excitation F = F_inertia + F_drag on the platform rows (the tower and rotor see no wave load):
/// - F_inertia: Hull::evaluate itself, with the platform held at the equilibrium pose in a wave of
///   small amplitude a (1 mm) and no current, at t = 0 and a quarter period later:
///   F = (F(0) - F_calm) - i (F(T/4) - F_calm), divided by a, drag removed. So the Froude-Krylov,
///   diffraction (Ca, MacCamy-Fuchs where the member asks for it), end pressure and end added-mass
///   terms are exactly the time domain's, linearised.
/// - F_drag and B_drag: each drag axis of the hull (Hull::drag_axes), F = c |u| u with u the
///   relative velocity along the axis, replaced by b u, b = c E[d(|u| u)/du] = 2 c E|u|:
///   stochastic linearisation (Borgman 1967; Wolfram, Appl. Ocean Res. 21 (1999)) for a Gaussian u
///   of mean mu (current) and rms sigma (waves and motion, from the response itself):
///     E|u| = sigma sqrt(2/pi) exp(-mu^2 / (2 sigma^2)) + mu erf(mu / (sigma sqrt 2))
///   (sigma = 0: |mu|, mu = 0: sqrt(2/pi) sigma, i.e. b = sqrt(8/pi) c sigma). For a regular sea
///   (no spectrum) the harmonic (energy-equivalent) form b = 8/(3 pi) c |u_amp| (mu = 0).
///   sigma^2 = sum over the wave systems of the integral of S(omega) |u_r(omega, beta)|^2, so B and
///   the response are iterated to consistency (fixed point, under-relaxed).
#include "analysis/coupling_types.hpp"
#include <complex>
#include <vector>

#include "coupling/floating_platform.hpp"
#include "analysis/linear_model.hpp"
#include "hydro/sea_state.hpp"

namespace fowt::analysis {

using VecXc = Eigen::VectorXcd;

struct DragLinearisationOptions {
  int max_iterations = 30;
  double tolerance = 1e-3;    ///< on the largest relative change of an axis coefficient
  double relaxation = 0.5;    ///< new = r * computed + (1 - r) * old
  int n_frequencies = 200;    ///< integration grid over the spectra's band
};

struct DragLinearisationResult {
  int iterations = 0;
  bool converged = false;
  double change = 0.0;        ///< last largest relative change
};

class FrequencyResponse {
 public:
  /// Takes the hull, current and wave settings from `p` and the equilibrium from `lm`.
  FrequencyResponse(FloatingPlatform& p, LinearModel& lm);

  /// Excitation per unit wave amplitude on the retained DOFs [N/m, N m/m].
  VecXc excitation(double omega_rads, double heading_rad) const;
  /// Response per unit wave amplitude (RAO) on the retained DOFs [m/m, rad/m].
  VecXc response(double omega_rads, double heading_rad) const;

  /// Iterates the drag linearisation for the sea (its spectral and regular systems) and stores the
  /// resulting damping in the linear model. Without drag axes or sea, B_drag is the current's alone.
  DragLinearisationResult linearise_drag(const std::vector<hydro::WaveSystem>& sea,
                                         const DragLinearisationOptions& opt = {});

  /// Response spectrum of every retained DOF on `omega` [unit^2 s/rad], summed over the systems.
  std::vector<VecX> response_spectra(const std::vector<hydro::WaveSystem>& sea, const std::vector<double>& omega) const;

  const LinearModel& model() const { return lm_; }
  /// Linearised coefficient b of every drag axis [N s/m].
  const std::vector<double>& drag_coefficients() const { return b_; }

 private:
  struct WaveAtAxes {
    std::vector<std::complex<double>> u;  ///< incident velocity along each axis per unit amplitude
  };
  hydro::WaveField unit_wave(double omega, double heading, double amplitude) const;
  WaveAtAxes wave_at_axes(double omega, double heading) const;
  VecXc inertial_excitation(double omega, double heading) const;
  VecXc solve(double omega, const VecXc& F) const;
  /// Relative velocity along each axis for the response X (retained DOFs) to the wave w.
  void relative_velocity(double omega, const VecXc& X, const WaveAtAxes& w, std::vector<std::complex<double>>& ur) const;
  Mat6 drag_damping() const;
  VecXc drag_excitation(const WaveAtAxes& w) const;

  FloatingPlatform& p_;
  LinearModel& lm_;
  RigidMotion pose_;
  std::vector<hydro::DragAxis> axes_;
  std::vector<double> mu_;  ///< mean current along each axis [m/s]
  std::vector<double> b_;   ///< linearised coefficient per axis [N s/m]
  double wave_depth_m_ = 0.0;
};

}  // namespace fowt::analysis
