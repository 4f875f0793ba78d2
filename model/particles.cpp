#include "particles.hpp"

namespace drycell {

void Particles::resize(int n) {
  x.setZero(2, n);
  v.setZero(2, n);
  f.setZero(2, n);
  mass.setZero(n);
  rho2d.setZero(n);
  rho.setZero(n);
  pressure.setZero(n);
  drho2d.setZero(n);
  dmass.setZero(n);
  cell.assign(n, -1);
  kind.assign(n, Kind::Fluid);
}

}  // namespace drycell
