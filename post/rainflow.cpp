#include "post/rainflow.hpp"

#include <cmath>
#include <cstddef>

namespace fowt::post {

std::vector<double> turning_points(std::span<const double> x) {
  std::vector<double> tp;
  if (x.empty()) return tp;
  tp.push_back(x[0]);
  int slope = 0;  // sign of the current run (0: not known yet)
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double d = x[i] - tp.back();
    if (d == 0.0) continue;  // a plateau (or a repeat of the last reversal): nothing new
    const int s = d > 0.0 ? 1 : -1;
    if (s == slope) tp.back() = x[i];  // the run goes on: its end moves
    else tp.push_back(x[i]);           // the first move, or the slope turned at tp.back()
    slope = s;
  }
  return tp;
}

std::vector<Cycle> rainflow(std::span<const double> x) {
  const std::vector<double> tp = turning_points(x);
  std::vector<Cycle> cycles;
  std::vector<double> st;  // the stack of reversals not yet counted; st[0] is the starting point S
  st.reserve(tp.size());
  auto count = [&cycles](double a, double b, double n) {
    cycles.push_back({std::abs(a - b), 0.5 * (a + b), n});
  };
  for (double r : tp) {
    st.push_back(r);
    while (st.size() >= 3) {
      const std::size_t k = st.size();
      const double range_x = std::abs(st[k - 1] - st[k - 2]);
      const double range_y = std::abs(st[k - 2] - st[k - 3]);
      if (range_x < range_y) break;
      if (k == 3) {  // Y holds S: half a cycle, S moves on to Y's second point
        count(st[0], st[1], 0.5);
        st.erase(st.begin());
      } else {  // one closed cycle: Y's two points go, X's last point stays
        count(st[k - 3], st[k - 2], 1.0);
        st.erase(st.begin() + static_cast<std::ptrdiff_t>(k - 3), st.begin() + static_cast<std::ptrdiff_t>(k - 1));
      }
    }
  }
  for (std::size_t i = 0; i + 1 < st.size(); ++i) count(st[i], st[i + 1], 0.5);
  return cycles;
}

}  // namespace fowt::post
