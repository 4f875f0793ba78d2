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

}  // namespace drycell
