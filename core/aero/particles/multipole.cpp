#include "core/aero/particles/multipole.hpp"

namespace flapsim {

void add_charge(Multipole& m, const double d[3], const double alpha[3], const double h[3]) {
  constexpr int kI[6] = {0, 0, 0, 1, 1, 2}, kJ[6] = {0, 1, 2, 1, 2, 2};
  for (int a = 0; a < 3; ++a) {
    m.m0[a] += alpha[a];
    for (int i = 0; i < 3; ++i) m.m1[a][i] += alpha[a] * d[i];
    for (int k = 0; k < 6; ++k) m.q[a][k] += alpha[a] * (d[kI[k]] * d[kJ[k]] + h[kI[k]] * h[kJ[k]] / 3);
  }
}

void remove_trace(Multipole& m) {
  for (auto& q : m.q) {
    const double third = (q[0] + q[3] + q[5]) / 3;
    q[0] -= third;
    q[3] -= third;
    q[5] -= third;
  }
}

}  // namespace flapsim
