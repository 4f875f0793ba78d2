#pragma once
// Cell-linked-list neighbour search. Builds, per particle, the lists of
// candidate partners of each interaction family within its cut-off plus a
// skin, so the lists stay valid for many steps while particles barely move.
// Cost is linear in the particle count; lists are full (i sees j and j sees i)
// so every force loop gathers into its own particle: no races, and sums run in
// the same order whatever the thread count.
#include <array>
#include <vector>

#include "state.hpp"

namespace drycell {

enum class Family : int {
  FluidFluid = 0,   // fluid i -> fluid j of the same cell
  FluidWall,        // fluid i -> wall k of the same cell
  WallFluid,        // wall k -> fluid i of the same cell
  WallWall,         // wall k -> non-bonded wall l of the same cell (ring gap >= 2)
  CellCell,         // wall k -> wall m of another cell
  Count
};
constexpr int kFamilies = static_cast<int>(Family::Count);

struct NeighbourRequest {
  std::array<bool, kFamilies> wanted{};
  std::array<double, kFamilies> cutoff{};  // interaction range (m)
  void want(Family f, double range);
};

class Neighbours {
 public:
  // Rebuild when a particle moved more than half the skin, or the smoothing
  // length grew past what the lists cover.
  void configure(const NeighbourRequest& req, double skin);
  bool needs_rebuild(const State& s) const;
  void build(const State& s);

  // Partners of particle i in a family: [begin, end) into index().
  // data() + offset, not &v[offset]: a family with no pairs has an empty
  // list, and indexing it is undefined (UBSan, make sanitize).
  const int* begin(Family f, int i) const { return idx_[fi(f)].data() + off_[fi(f)][i]; }
  const int* end(Family f, int i) const { return idx_[fi(f)].data() + off_[fi(f)][i + 1]; }
  bool has(Family f) const { return req_.wanted[fi(f)]; }
  // The particles with at least one partner in a family, ascending: force
  // loops of the sparse families (walls, fluid next to a wall) run over these
  // instead of over every particle.
  const std::vector<int>& owners(Family f) const { return own_[fi(f)]; }
  double cutoff(Family f) const { return req_.cutoff[fi(f)]; }
  long builds() const { return builds_; }
  long pair_count(Family f) const { return has(f) ? static_cast<long>(idx_[fi(f)].size()) : 0; }
  // Entries of every family's lists (each pair twice: the lists are full).
  long entries() const;

  // SPH pairs of this step: the FluidFluid partners of i that lie within 2h
  // now, with their distance r and F = (1/r) dW/dr. The SPH effects and the
  // fluid cohesion need the same values; they are evaluated once per step
  // here instead of once per effect. Simulation refreshes them after the
  // geometry stage (h is final then).
  void update_sph_pairs(const State& s);
  int sph_count(int i) const { return sph_len_[i]; }
  const int* sph_j(int i) const { return sph_j_.data() + off_[fi(Family::FluidFluid)][i]; }
  const double* sph_F(int i) const { return sph_F_.data() + off_[fi(Family::FluidFluid)][i]; }
  const double* sph_r(int i) const { return sph_r_.data() + off_[fi(Family::FluidFluid)][i]; }

 private:
  template <class Grad>
  void fill_sph_pairs(const State& s, const Grad& grad);
  static int fi(Family f) { return static_cast<int>(f); }
  int family_of(const State& s, int i, int j) const;
  NeighbourRequest req_;
  double skin_ = 0;
  double built_h_ = 0;
  Eigen::Matrix2Xd x_built_;
  std::array<std::vector<int>, kFamilies> off_, idx_, own_;
  // Cell-linked list scratch, kept between builds to avoid reallocation.
  std::vector<int> bin_start_, bin_items_, bin_of_;
  // SPH pair table, laid out like the FluidFluid lists (same offsets).
  std::vector<int> sph_len_, sph_j_;
  std::vector<double> sph_F_, sph_r_;
  long builds_ = 0;
};

}  // namespace drycell
