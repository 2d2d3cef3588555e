#pragma once
/// \file The long-term distribution of the 10-min mean wind speed at hub height, for the
/// probabilities of a load-case table's wind bins: IEC 61400-1 ed. 3, 6.3.1.1, the Rayleigh
/// distribution of annual average V_ave (class I/II/III: V_ave = 0.2 V_ref = 10 / 8.5 / 7.5 m/s):
///   P_R(V_hub < V0) = 1 - exp(-pi (V0 / (2 V_ave))^2),
/// so a bin [V1, V2] has P = exp(-pi (V1/(2 V_ave))^2) - exp(-pi (V2/(2 V_ave))^2).
#include <vector>

namespace fowt::post {

/// P_R(V < v) of IEC 61400-1 6.3.1.1 (0 for v <= 0). Throws InputError unless v_ave > 0.
double rayleigh_cdf(double v, double v_ave);

/// P(v1 < V < v2) = rayleigh_cdf(v2) - rayleigh_cdf(v1). Throws InputError unless v1 <= v2.
double rayleigh_bin_probability(double v1, double v2, double v_ave);

/// The edges of bins centred on `speeds` (strictly increasing): the midpoints between neighbours,
/// `first` below the first and `last` above the last (e.g. the cut-in and cut-out speeds).
std::vector<double> bin_edges(const std::vector<double>& speeds, double first, double last);

}  // namespace fowt::post
