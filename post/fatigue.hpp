#pragma once
/// \file Fatigue of one channel from its rainflow cycles (post/rainflow.hpp): damage-equivalent
/// loads, Miner damage on a Wöhler (S-N) curve, and their lifetime sums over load cases, with
/// MLife's definitions (Hayman, "MLife Theory Manual", NREL/TP-5000-66507, 2012, sections 5-7):
///
///   short-term DEL of a record:   DEL = ( sum_i n_i S_i^m / N_eq )^(1/m)
///     n_i the count (1, or 0.5 for a half cycle), S_i the range, m the Wöhler exponent,
///     N_eq the equivalent cycles (MLife: f_eq T, 1 Hz over the record's duration T);
///   lifetime DEL over records j, each standing for a fraction w_j of the design life T_life:
///     DEL_life = ( sum_j w_j (T_life/T_j) sum_i n_ij S_ij^m / N_eq,life )^(1/m),
///     N_eq,life = f_eq T_life, which with every DEL_j at f_eq T_j is (sum_j w_j DEL_j^m)^(1/m);
///   Miner damage on N(S) = N_ref (S_ref/S)^m:  D = sum_i n_i / N(S_i)
///     (= N_eq (DEL/S_ref)^m / N_ref for the same cycles).
/// No mean-load (Goodman) correction: ranges are used as counted.
#include <span>

#include "post/rainflow.hpp"

namespace fowt::post {

/// sum_i n_i S_i^m of `cycles`. Throws InputError unless m > 0.
double range_moment(std::span<const Cycle> cycles, double m);

/// The damage-equivalent load of `cycles` for Wöhler exponent m over n_eq equivalent cycles
/// [channel unit]. Throws InputError unless m > 0 and n_eq > 0.
double damage_equivalent_load(std::span<const Cycle> cycles, double m, double n_eq);

/// A Wöhler curve N(S) = n_ref (s_ref/S)^m: n_ref cycles to failure at range s_ref.
struct SnCurve {
  double m = 3.0;
  double s_ref = 1.0;   ///< [channel unit]
  double n_ref = 1e6;   ///< [-]
};

/// Palmgren-Miner damage of `cycles` on `sn`. Throws InputError unless m, s_ref and n_ref are > 0.
double miner_damage(std::span<const Cycle> cycles, const SnCurve& sn);

/// One record's part of a lifetime: its range moment sum_i n_i S_i^m (range_moment, for the m of
/// the sum), its duration [s], and the fraction of the design life it stands for (a wind bin's
/// probability divided by its number of seeds, times the availability).
struct LifetimeShare {
  double moment = 0.0;
  double duration_s = 0.0;
  double weight = 0.0;
};

/// The lifetime DEL over `shares` for exponent m, referred to n_eq_life equivalent cycles
/// (MLife: f_eq T_life). Throws InputError for m <= 0, n_eq_life <= 0, life <= 0, an empty list,
/// or a share with duration <= 0 or weight < 0.
double lifetime_del(std::span<const LifetimeShare> shares, double m, double life_s, double n_eq_life);

/// Lifetime Miner damage over `shares` (each moment for sn.m) on `sn`.
double lifetime_damage(std::span<const LifetimeShare> shares, const SnCurve& sn, double life_s);

}  // namespace fowt::post
