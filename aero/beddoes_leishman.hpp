#pragma once
/// \file The Beddoes-Leishman dynamic-stall model as AeroDyn's UnsteadyAero runs it with UA_Mod = 3
/// (the Minnema/Pierce variant, FLookup = True, the shed-wake effect on): a discrete-time model in
/// the normal- and chordwise-force coefficients Cn, Cc, one update per time step.
///
/// Sources (formulas; equation numbers of the first): R. Damiani and G. Hayman, "The Unsteady
/// Aerodynamics Module for FAST 8", NREL/TP-5000-66347 (2019); J. G. Leishman and T. S. Beddoes,
/// "A semi-empirical model for dynamic stall", J. Am. Helicopter Soc. 34 (1989) 3-17; the OpenFAST
/// AeroDyn documentation ("Unsteady Aerodynamics": the UACutout blend and the low-speed cut-out).
///
/// Per step of length dt at an element with chord c, relative speed U and angle of attack alpha
/// (M = U / a_s, beta^2 = 1 - M^2, ds = 2 U dt / c, C_na,circ = C_nalpha / beta):
///  - alpha low-pass filtered (cut-off max(1, U) filtCutOff / (pi c) Hz, 1.8), pitch rate
///    q = dalpha_f/dt c / U and its rate filtered the same way (1.7, 1.8);
///  - attached flow: the shed-wake deficiencies X1, X2 (Wagner's function as A1 e^{-b1 s} +
///    A2 e^{-b2 s}, 1.15) give alpha_e = alpha_f - alpha0 - X1 - X2 and the circulatory
///    Cn_circ = C_na,circ alpha_e (1.13, 1.14); the impulsive (non-circulatory) Cn from the
///    deficiencies K'_alpha, K'_q on the time constants 0.75 k_alpha c / a_s, 0.75 k_q c / a_s
///    (1.10, 1.11, 1.17-1.19); Cn_pot their sum (1.20);
///  - leading-edge pressure lag: Cn' = Cn_pot - Dp (T_p, 1.35); alpha_f = Cn' / C_na,circ + alpha0;
///  - trailing-edge separation: f' from the static polar at alpha_f (Kirchhoff,
///    Cn_st = C_na,circ (alpha - alpha0) ((1 + sqrt f) / 2)^2, 1.32), f'' = f' - Df (T_f0 / sigma1,
///    1.36); chordwise f'_c from Cc_st the same way with Gonzalez's 0.2 offset (1.40);
///    Cn_FS = Cn_nc + C_na,circ alpha_e f'' + Cn_fs(alpha_e + alpha0) (1 - f'') (Cn_fs the fully
///    separated normal force of the static polar); Cc_FS = Cc_pot (sqrt f''_c - 0.2),
///    Cc_pot = Cn_circ tan(alpha_e + alpha0) (1.21, 1.40);
///  - leading-edge vortex: C_V = Cn_circ (1 - ((1 + sqrt f'') / 2)^2) fed to Cn_v on
///    T_V0 / sigma3 (1.47-1.52); its clock tau_V starts when Cn' leaves [Cn2, Cn1] and a vortex is
///    shed after T_VL + T_sh, T_sh = 2 (1 - f'') / St_sh (1.51, 1.54); sigma1, sigma3 by the rules of
///    the report's section 1.9 (the Minnema/Pierce set);
///  - Cn = Cn_FS + Cn_v, Cc = Cc_FS + Cn_v alpha_e (1 - tau_V / T_VL) (1.53, 1.55);
///    Cl = Cn cos(alpha) + Cc sin(alpha), Cd = Cn sin(alpha) - Cc cos(alpha) + Cd0 (1.2);
///    Cm = Cm_st(alpha_f - Dalpha_f) + Cm_q,circ + Cm_alpha,nc + Cm_q,nc + Cm_v (1.25-1.31, 1.43,
///    1.44, 1.57, 1.58; Dalpha_f on 0.1 T_f).
/// The recursions are the report's: Y_n = Y_{n-1} e^{-dt/T} + (x_n - x_{n-1}) e^{-dt/(2T)} (the
/// midpoint rule of the Duhamel integrals).
/// Cut-outs (AeroDyn UA_BlendSteady): the outputs are blended into the static polar's over the 5 deg
/// below UACutout (1 - cosine weight in |alpha|) and as U falls from 1 m/s to 0.01 m/s; U is held at
/// least 0.01 m/s in the equations. An airfoil without UA data or with C_nalpha = 0 (a cylinder)
/// returns the static polar (AeroDyn turns UA off for its nodes). The first step of an element
/// (state.steps == 0) returns the static polar and starts the states there (AeroDyn's FirstPass).
#include <cstdint>

#include "aero/airfoil_polar.hpp"
#include "aero/ua_coefficients.hpp"

namespace fowt::aero {

/// One element's Beddoes-Leishman states after a step (AeroDyn's discrete and other states: the
/// "minus1" values of the next step). Plain data.
struct BeddoesLeishmanState {
  double alpha = 0, alpha_filt = 0, q = 0, q_f = 0, kalpha_f = 0, kq_f = 0;
  double x1 = 0, x2 = 0, kp_alpha = 0, kp_q = 0, k3p_q = 0, kpp_q = 0;
  double dp = 0, cn_pot = 0, cn_prime = 0;
  double fprime = 0, df = 0, fpp = 0, fprime_c = 0, df_c = 0, fpp_c = 0;
  double alpha_f = 0, dalpha_f = 0, cn_v = 0, c_v = 0;
  double tau_v = 0;                 ///< vortex clock [semi-chords]
  double sigma1 = 1, sigma3 = 1;    ///< time-constant modifiers of T_f, T_V
  double cl = 0, cd = 0, cm = 0;    ///< the coefficients this step returned (re-evaluation at the state's own time)
  std::int64_t steps = 0;           ///< steps taken (0: the first step is AeroDyn's first pass); an integer, not a
                                    ///< bool, so that the struct has no padding (checkpoints are its bytes)
  bool operator==(const BeddoesLeishmanState&) const = default;
};

/// What one step returns: the coefficients and a few intermediate values (tests, diagnostics).
struct BeddoesLeishmanResult {
  double cl = 0, cd = 0, cm = 0;  ///< [-]
  double cn = 0, cc = 0;          ///< normal and chordwise coefficients (with Cd0) [-]
  double cn_circ = 0;             ///< circulatory attached-flow normal force C_na,circ alpha_e [-]
  double cn_nc = 0;               ///< impulsive (non-circulatory) normal force [-]
  double fpp = 1;                 ///< separation point f'' [-]
  double weight = 0;              ///< share of the unsteady model in the outputs (cut-outs) [-]
};

/// The model for one airfoil (immutable).
class BeddoesLeishman {
 public:
  /// `speed_of_sound_mps` > 0 (AeroDyn SpdSound). Inactive (static polar) if the polar has no UA
  /// constants or C_nalpha = 0; else the constants are validated (UaCoefficients::validate, InputError
  /// naming the polar).
  BeddoesLeishman(const AirfoilPolar& polar, double speed_of_sound_mps);

  bool active() const { return active_; }

  /// One step from `prev` (the state after the previous step, dt_s earlier) with this step's angle
  /// of attack (any angle; wrapped) and relative speed; writes the state after it to `next`
  /// (which may not alias `prev`). With prev.steps == 0, dt_s is not used (the static polar).
  BeddoesLeishmanResult step(const BeddoesLeishmanState& prev, double alpha_rad, double u_ms, double chord_m,
                             double dt_s, BeddoesLeishmanState& next) const;

  const AirfoilPolar& polar() const { return polar_; }
  const UaCoefficients& coefficients() const { return ua_; }

 private:
  /// f' (Kirchhoff) and the fully separated Cn at alpha from the static polar (Get_f_from_Lookup).
  void f_lookup(double alpha, double cna_circ, double& f, double& cn_fs) const;
  /// f'_c from the static chordwise force at alpha, with Gonzalez's offset (Get_f_c_from_Lookup).
  double fc_lookup(double alpha, double cna_circ) const;
  /// The static outputs at alpha (no UA), with Cn, Cc without Cd0 as AeroDyn forms them.
  BeddoesLeishmanResult static_result(double alpha) const;

  /// A step's flow: relative speed (at least kUMin), Mach number and its compressibility factors,
  /// the circulatory lift slope, chord, step and the distance travelled in semi-chords.
  struct Flow {
    double u = 0, mach = 0, beta = 1, beta2 = 1, cna_circ = 0, chord = 0, dt = 0, ds = 0;
  };
  /// The attached-flow part of a step's outputs (the rest is in the next state).
  struct AttachedFlow {
    double dalpha0 = 0;      ///< filtered alpha from alpha0
    double cn_alpha_nc = 0;  ///< impulsive normal force of the angle's rate
    double cn_nc = 0;        ///< impulsive normal force
    double alpha_e = 0;      ///< effective angle from alpha0
    double cn_circ = 0;      ///< circulatory normal force
    double cm_common = 0;    ///< the pitching moment's attached-flow part
    double cc_pot = 0;       ///< the potential chordwise force
  };
  /// Filtered alpha and pitch rate, the impulsive and circulatory loads (1.7-1.31); writes their
  /// states to `n`.
  AttachedFlow attached_flow(const BeddoesLeishmanState& prev, double alpha, const Flow& fl, bool first,
                             BeddoesLeishmanState& n) const;
  /// Leading-edge pressure lag and trailing-edge separation (1.32-1.40); writes their states to `n`,
  /// returns the normal force of the separated flow (without the vortex).
  double separation(const BeddoesLeishmanState& prev, const Flow& fl, const AttachedFlow& at, bool first,
                    BeddoesLeishmanState& n) const;

  AirfoilPolar polar_;
  UaCoefficients ua_;
  double a_s_ = 335.0;
  bool active_ = false;
};

}  // namespace fowt::aero
