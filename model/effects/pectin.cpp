// Pectin layer (paper eq. A.21): a linear spring between initially facing wall
// particles of neighbouring cells, F = -k_pectin (r - T_p) along the pair
// (decision D8: central spring on the gap length).
#include <cmath>
#include <vector>

#include "effects.hpp"

namespace drycell::effects {
namespace {

class Pectin final : public Effect {
 public:
  std::string_view name() const override { return "pectin"; }
  void apply(State& s, const Neighbours&, double) override {
    // Bonds cross cells; a serial scatter over them would pull every wall
    // cache line to one core. Instead each wall particle gathers its own
    // bonds, in bond order, with the pair force evaluated exactly as the
    // scatter did (same sums, any thread count).
    index_bonds(s);
    const double k = s.c.k_pectin;
    const int nb = static_cast<int>(bonded_.size());
#pragma omp parallel for schedule(static) if (nb > 1000)
    for (int t = 0; t < nb; ++t) {
      const int i = bonded_[t];
      for (int q = first_[i]; q < first_[i + 1]; ++q) {
        const PectinBond& b = s.pectin[bond_[q]];
        const Eigen::Vector2d d = s.p.x.col(b.k) - s.p.x.col(b.m);
        const double r = d.norm();
        const Eigen::Vector2d F = -k * (r - b.rest) / r * d;  // on k
        if (i == b.k) s.p.f.col(i) += F;
        else s.p.f.col(i) -= F;
      }
    }
  }
  std::optional<double> energy(const State& s, const Neighbours&) const override {
    double E = 0;
    for (const PectinBond& b : s.pectin)
      E += 0.5 * s.c.k_pectin * std::pow((s.p.x.col(b.k) - s.p.x.col(b.m)).norm() - b.rest, 2);
    return E;
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override {
    double lim = std::numeric_limits<double>::infinity();
    for (const PectinBond& b : s.pectin) {
      const double minv = 1.0 / s.p.mass[b.k] + 1.0 / s.p.mass[b.m];
      lim = std::min(lim, 1.0 / std::sqrt(s.c.k_pectin * minv));
    }
    return lim;
  }

 private:
  // Bonds of each particle, ascending: bond_[first_[i] .. first_[i+1]).
  // Built once; rebuilt if the state's bond set or particle count changes.
  void index_bonds(const State& s) {
    const int n = s.p.size();
    if (static_cast<int>(first_.size()) == n + 1 && bond_.size() == 2 * s.pectin.size()) return;
    first_.assign(n + 1, 0);
    for (const PectinBond& b : s.pectin) ++first_[b.k + 1], ++first_[b.m + 1];
    bonded_.clear();
    for (int i = 0; i < n; ++i) {
      if (first_[i + 1] > 0) bonded_.push_back(i);
      first_[i + 1] += first_[i];
    }
    bond_.resize(2 * s.pectin.size());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (int q = 0; q < static_cast<int>(s.pectin.size()); ++q) {
      bond_[fill[s.pectin[q].k]++] = q;
      bond_[fill[s.pectin[q].m]++] = q;
    }
  }
  std::vector<int> first_, bond_, bonded_;  // bonded_: particles with a bond, ascending
};

}  // namespace
std::unique_ptr<Effect> make_pectin() { return std::make_unique<Pectin>(); }
}  // namespace drycell::effects
