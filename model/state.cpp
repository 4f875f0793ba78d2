#include "state.hpp"

namespace drycell {

int State::n_fluid() const {
  int n = 0;
  for (const auto& c : cells) n += c.fluid_count;
  return n;
}

int State::n_wall() const {
  int n = 0;
  for (const auto& c : cells) n += c.wall_count;
  return n;
}

double State::mean_fluid_area() const {
  double v = 0;
  long n = 0;
  for (const Cell& c : cells)
    for (int i = c.fluid_begin; i < c.fluid_begin + c.fluid_count; ++i) v += p.mass[i] / p.rho2d[i], ++n;
  return n > 0 ? v / static_cast<double>(n) : 0.0;
}

}  // namespace drycell
