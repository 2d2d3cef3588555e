#pragma once
/// \file The linear dispersion relation of water of depth h and its evanescent roots: the
/// propagating wavenumber k0 of omega^2 / g = nu = k0 tanh(k0 h), and the evanescent ones k_n of
/// k_n tan(k_n h) = -nu, (n - 1/2) pi < k_n h < n pi (Wehausen & Laitone 1960, §13; John 1950).
/// Solved by Newton's method safeguarded by bisection, in x = k h, for any nu h > 0 (from the
/// shallow-water x ~ sqrt(nu h) to the deep-water x ~ nu h).

namespace fowt::panel {

/// k0 [1/m] of nu = omega^2 / g [1/m] and depth h [m] (both finite and > 0: InputError otherwise);
/// relative error below 1e-14.
double propagating_wavenumber(double nu, double depth);

/// The n-th (n >= 1) evanescent wavenumber k_n [1/m]: k_n tan(k_n h) = -nu.
double evanescent_wavenumber(double nu, double depth, int n);

/// The group velocity d omega / dk of waves of wavenumber k in depth h [m/s]:
/// (omega / 2k) (1 + 2kh / sinh 2kh); h = infinity gives omega / 2k.
double group_velocity(double k, double depth, double gravity);

}  // namespace fowt::panel
