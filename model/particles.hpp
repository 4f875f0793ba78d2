#pragma once
// Particle storage as structure of arrays. Particles are stored cell by cell:
// each cell owns a contiguous block of wall particles (its ring, in order)
// followed by a contiguous block of fluid particles.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace drycell {

enum class Kind : std::uint8_t { Fluid = 0, Wall = 1 };

struct Particles {
  Eigen::Matrix2Xd x;      // position (m)
  Eigen::Matrix2Xd v;      // velocity (m/s)
  Eigen::Matrix2Xd f;      // force accumulated this step (N)
  Eigen::VectorXd mass;    // particle mass (kg)
  Eigen::VectorXd rho2d;   // 2-D density rho* = Z rho (kg/m^2), fluid only
  Eigen::VectorXd rho;     // 3-D density rho = rho*/Z (kg/m^3), fluid only
  Eigen::VectorXd pressure;// fluid pressure (Pa)
  Eigen::VectorXd drho2d;  // d rho*/dt accumulated this step
  Eigen::VectorXd dmass;   // dm/dt accumulated this step
  std::vector<int> cell;   // owner cell index
  std::vector<Kind> kind;

  int size() const { return static_cast<int>(mass.size()); }
  void resize(int n);
  bool is_fluid(int i) const { return kind[i] == Kind::Fluid; }
};

}  // namespace drycell
