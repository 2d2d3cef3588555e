/// \file Bluestein's chirp-z transform for blocks of a band-limited periodic series.
#include "hydro/band_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace fowt::hydro {

std::size_t smooth_fft_length(double need, std::size_t at_least) {
  const auto smooth = [](std::size_t n) {
    for (std::size_t p : {2u, 3u, 5u})
      while (n % p == 0) n /= p;
    return n == 1;
  };
  std::size_t n = std::max<std::size_t>(at_least, static_cast<std::size_t>(std::ceil(need)));
  while (!smooth(n)) ++n;
  return n;
}

BandSynthesis::BandSynthesis(std::size_t period_n, std::size_t half_band, std::size_t block)
    : n_(period_n), h_(half_band), m_(block) {
  if (n_ < 1 || m_ < 1 || 2 * h_ + 1 > n_) {
    throw Error("BandSynthesis: period " + std::to_string(n_) + ", half band " + std::to_string(h_) + ", block " +
                std::to_string(m_) + ": expected 2h + 1 <= N and a block >= 1");
  }
  const std::size_t k = band();
  l_ = smooth_fft_length(static_cast<double>(k + m_ - 1));
  // conj c[n] for n = -(k-1) .. m-1, circularly: n >= 0 at n, n < 0 at L + n.
  Eigen::VectorXcd h = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(l_));
  for (std::size_t r = 0; r < m_; ++r) h(static_cast<Eigen::Index>(r)) = std::conj(unit(static_cast<long long>(r * r % (2 * n_))));
  for (std::size_t d = 1; d < k; ++d)
    h(static_cast<Eigen::Index>(l_ - d)) = std::conj(unit(static_cast<long long>(d * d % (2 * n_))));
  Eigen::FFT<double> fft;
  fft.fwd(kernel_, h);
  kernel_ /= static_cast<double>(l_);
}

std::complex<double> BandSynthesis::unit(long long k) const {
  const long long two_n = 2 * static_cast<long long>(n_);
  k %= two_n;
  if (k < 0) k += two_n;
  return std::polar(1.0, 3.14159265358979323846 * static_cast<double>(k) / static_cast<double>(n_));
}

void BandSynthesis::phases(std::size_t s0, Phases& p) const {
  const long long two_n = 2 * static_cast<long long>(n_);
  const auto s = static_cast<long long>(s0 % n_);  // w^{d s0} is N-periodic in s0
  const std::size_t k = band();
  p.s0 = s0;
  p.in.resize(k);
  p.out.resize(m_);
  // in[d] = e^{i pi (2 d s0 + d^2) / N}; out[r] = e^{i pi (r^2 - 2 h (s0 + r)) / N}; every product
  // below 2 (2N)^2 < 2^63 for N < 1e9.
  for (std::size_t d = 0; d < k; ++d) {
    const auto dd = static_cast<long long>(d);
    p.in[d] = unit((2 * dd % two_n * s + dd * dd) % two_n);
  }
  const auto hh = static_cast<long long>(h_);
  for (std::size_t r = 0; r < m_; ++r) {
    const auto rr = static_cast<long long>(r);
    p.out[r] = unit((rr * rr - 2 * hh * ((s + rr) % two_n)) % two_n);
  }
}

void BandSynthesis::synthesise(const std::complex<double>* y, const Phases& p, Work& w, std::complex<double>* out) const {
  const auto L = static_cast<Eigen::Index>(l_);
  const std::size_t k = band();
  w.a.setZero(L);
  for (std::size_t d = 0; d < k; ++d) w.a(static_cast<Eigen::Index>(d)) = y[d] * p.in[d];
  w.fft.SetFlag(Eigen::FFT<double>::Unscaled);
  w.fft.fwd(w.spectrum, w.a);
  w.spectrum.array() *= kernel_.array();
  w.fft.inv(w.u, w.spectrum);
  for (std::size_t r = 0; r < m_; ++r) out[r] = w.u(static_cast<Eigen::Index>(r)) * p.out[r];
}

}  // namespace fowt::hydro
