#pragma once
/// \file Adaptive explicit Runge-Kutta integration of the same SecondOrderSystem through SUNDIALS
/// ARKODE (ERKStep), for cross-checks of the HHT-alpha results.
#include <memory>

#include "coupling/hht_integrator.hpp"
#include "coupling/second_order_system.hpp"

namespace fowt::coupling {

struct ArkodeOptions {
  double rtol = 1e-6;   ///< relative tolerance, (0, 1)
  double atol = 1e-8;   ///< absolute tolerance on q and v, > 0
  int order = 5;        ///< ERK method order (ARKODE default tables), 2..8
  long max_steps = 100000000;  ///< internal steps allowed per output interval
  void validate() const;
  bool operator==(const ArkodeOptions&) const = default;
};

/// First-order form y = [q; v], dy/dt = [qdot(q, v); M(q)^-1 F(t, q, v)]; frozen DOFs get a = 0.
class ArkodeIntegrator {
 public:
  ArkodeIntegrator(SecondOrderSystem& sys, ArkodeOptions opt);
  ~ArkodeIntegrator();
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  void initialise(DynamicState& s);
  /// Advance to s.t_s + h (ARKODE picks its own internal steps). Throws NumericalError on failure.
  void step(DynamicState& s, double h);
  const IntegratorStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  IntegratorStats stats_;
};

}  // namespace fowt::coupling
