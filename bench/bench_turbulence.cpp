// CPU (and wall) time of the turbulence generator (aero/veers_generator.hpp) on one core: a 10 min, 31 x 31
// field, dt 0.05 s (12000 steps), IEC class B NTM at 12 m/s, 90 m hub, 145 m grid (the NREL 5 MW
// TurbSim deck's grid), with the tower line. Usage: bench_turbulence [ny=nz] [duration_s] [repeats] [cutoff]
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>

#include "aero/turbulence_spectrum.hpp"
#include "aero/veers_generator.hpp"

int main(int argc, char** argv) {
  using namespace fowt::aero;
  const int n = argc > 1 ? std::atoi(argv[1]) : 31;
  const double duration = argc > 2 ? std::atof(argv[2]) : 600.0;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  TurbulenceSpec s;
  s.grid = {n, n, 145.0, 145.0, 90.0, 0.05, duration, true};
  s.reference_speed_ms = 12.0;
  s.reference_height_m = 90.0;
  s.shear_exponent = 0.2;
  if (argc > 4) s.coherence_cutoff = std::atof(argv[4]);
  s.sigma_u_ms = iec_sigma1(IecTurbulenceModel::ntm, 12.0, IecClass{50.0, 0.14});
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    s.seed = static_cast<std::uint64_t>(r + 1);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const FullFieldData f = generate_turbulence(s);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, cpu);
    std::printf("seed %d: %d x %d grid + %d tower points, %d steps: %.3f s CPU, %.3f s wall (%.0f MB as float)\n", r + 1,
                f.ny, f.nz, f.n_tower, f.nt, cpu, sec, (f.grid.size() + f.tower.size()) * 4.0 / 1e6);
  }
  std::printf("best of %d: %.3f s CPU (one thread)\n", repeats, best);
  return 0;
}
