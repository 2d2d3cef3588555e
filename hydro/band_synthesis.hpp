#pragma once
/// \file A block of samples of a band-limited periodic series, by Bluestein's chirp-z transform.
#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/FFT>

namespace fowt::hydro {

/// Samples s0 .. s0 + M - 1 of the N-periodic complex series
///   x[s] = sum_{n=-h}^{h} Y[n] e^{2 pi i n s / N}
/// (2h + 1 coefficients about frequency 0), for any block start s0, without the length-N inverse
/// DFT: with w = e^{2 pi i / N} and the chirp c[n] = e^{i pi n^2 / N}, w^{dr} = c[d] c[r] conj c[r-d],
/// so the block is a linear convolution of the chirped coefficients with conj c (Bluestein 1970),
/// done by one forward and one inverse FFT of length L >= 2h + M (the smallest 2^a 3^b 5^c). Every
/// phase is taken from an integer reduced modulo 2N (exact, whatever s0). Rounding: a few 1e-16 of
/// sum |Y[n]| per sample, as the full inverse DFT.
class BandSynthesis {
 public:
  /// The phases of one block start (shared by every series synthesised at that start).
  struct Phases {
    std::size_t s0 = 0;
    std::vector<std::complex<double>> in, out;  ///< w^{d s0} c[d] (d < 2h+1), w^{-h (s0 + r)} c[r] (r < M)
  };
  /// Buffers and FFT plans of one thread.
  struct Work {
    Eigen::FFT<double> fft;
    Eigen::VectorXcd a, spectrum, u;
  };

  BandSynthesis() = default;
  /// period_n = N >= 1, half_band = h (2h + 1 <= N), block = M >= 1.
  BandSynthesis(std::size_t period_n, std::size_t half_band, std::size_t block);

  void phases(std::size_t s0, Phases& p) const;
  /// y: the 2h+1 coefficients Y[-h] .. Y[h]; out: the M samples x[s0] .. x[s0 + M - 1].
  void synthesise(const std::complex<double>* y, const Phases& p, Work& w, std::complex<double>* out) const;

  std::size_t fft_length() const { return l_; }
  std::size_t block() const { return m_; }
  std::size_t band() const { return 2 * h_ + 1; }

 private:
  /// e^{i pi k / N} for an integer k (reduced modulo 2N here).
  std::complex<double> unit(long long k) const;

  std::size_t n_ = 1, h_ = 0, m_ = 1, l_ = 1;
  Eigen::VectorXcd kernel_;  ///< FFT of conj c laid out circularly, divided by L
};

/// The smallest 2^a 3^b 5^c >= need (and >= at_least).
std::size_t smooth_fft_length(double need, std::size_t at_least = 1);

}  // namespace fowt::hydro
