// Cell-cell LJ repulsion against the neighbour's wall line (not in the paper;
// decision D35). Eq. A.22's law (f0_rc, r0 = T_p) acts between a wall
// particle and the nearest point of each other cell's wall polyline, not its
// particles, half from each side: walls spaced wider than T_p cannot
// interlock. With particle pairs (`cell_cell_repulsion`) two walls slid by
// half a spacing s close to sqrt(T_p^2 - s^2/4) at no contact or pectin cost
// (the tilted bond keeps its length T_p): 0.6 T_p at 6 wall particles a side
// (docs/stability.md).
#include "lj_contact.hpp"

#include <array>

namespace drycell::effects {
namespace {

// The nearest point of one other cell's wall to a wall particle.
struct Touch {
  int cell = -1, a = -1, b = -1;  // the segment a -> b (ring order)
  double d2 = 0, t = 0;           // squared distance, position along a -> b
  Eigen::Vector2d cp = Eigen::Vector2d::Zero();
};
// A wall particle faces at most three other cells (a honeycomb vertex);
// four leaves room for a folded junction.
constexpr int kMaxTouches = 4;
using Touches = std::array<Touch, kMaxTouches>;

int next_in_ring(const State& s, int j) {
  const Cell& c = s.cells[s.p.cell[j]];
  return j + 1 < c.wall_begin + c.wall_count ? j + 1 : c.wall_begin;
}

// Nearest segment of each other cell within r0 of particle i. Every segment
// that comes within r0 has both ends within the list's cut-off, so it is found
// from its first end a.
int nearest_segments(const State& s, const Neighbours& nb, int i, double r02, Touches& out) {
  int n = 0;
  const Eigen::Vector2d xi = s.p.x.col(i);
  for (const int* q = nb.begin(Family::CellCell, i); q != nb.end(Family::CellCell, i); ++q) {
    const int a = *q, b = next_in_ring(s, a), cell = s.p.cell[a];
    const Eigen::Vector2d xa = s.p.x.col(a), ab = s.p.x.col(b) - xa;
    const double L2 = ab.squaredNorm();
    const double t = L2 > 0 ? std::clamp((xi - xa).dot(ab) / L2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d cp = xa + t * ab;
    const double d2 = (xi - cp).squaredNorm();
    if (d2 >= r02) continue;
    int k = 0;
    while (k < n && out[k].cell != cell) ++k;
    if (k == n) {
      if (n == kMaxTouches) continue;
      out[n++] = Touch{cell, a, b, d2, t, cp};
    } else if (d2 < out[k].d2) {
      out[k] = Touch{cell, a, b, d2, t, cp};
    }
  }
  return n;
}

class CellCellRepulsionSegment final : public Effect {
 public:
  std::string_view name() const override { return "cell_cell_repulsion_segment"; }
  // A segment end lies within sqrt(r0^2 + L^2) of a particle the segment
  // touches; 1.5 x0 covers a wall element stretched by half.
  void request(NeighbourRequest& req, const State& s) const override {
    req.want(Family::CellCell, std::sqrt(s.c.r0_cc * s.c.r0_cc + 2.25 * s.c.x0 * s.c.x0));
  }
  // Both walls touch each other's line, so a facing pair is met twice (once
  // from each side): each touch carries half of A.22's f0, and facing walls
  // feel A.22's force.
  LjBand band(const State& s) const { return {0.5 * s.c.f0_rc, s.c.r0_cc, 0.0, s.c.r0_cc}; }

  // Two passes over the wall particles that have a neighbour (the owners):
  // each one's touches, then its force: its own push plus its lever-rule
  // share of the pushes on segments it ends (force and moment are conserved).
  // The list is symmetric, so every partner is an owner and has a slot this
  // step. Each particle writes only its own force, in list order: the same
  // bits at any thread count.
  void apply(State& s, const Neighbours& nb, double) override {
    const LjBand bd = band(s);
    const double r02 = bd.r0 * bd.r0;
    const std::vector<int>& own = nb.owners(Family::CellCell);
    const int m = static_cast<int>(own.size());
    slot_.resize(s.p.size());
    touches_.resize(m);
    count_.resize(m);
#pragma omp parallel for schedule(static) if (m > kOmpContactOwnersSerial)
    for (int q = 0; q < m; ++q) {
      slot_[own[q]] = q;
      count_[q] = nearest_segments(s, nb, own[q], r02, touches_[q]);
    }
#pragma omp parallel for schedule(static) if (m > kOmpContactOwnersSerial)
    for (int q = 0; q < m; ++q) {
      const int i = own[q];
      Eigen::Vector2d f = Eigen::Vector2d::Zero();
      for (int k = 0; k < count_[q]; ++k) f += push(s, i, touches_[q][k], bd);
      for (const int* r = nb.begin(Family::CellCell, i); r != nb.end(Family::CellCell, i); ++r) {
        const int o = slot_[*r];
        for (int k = 0; k < count_[o]; ++k) {
          const Touch& t = touches_[o][k];
          const double w = t.a == i ? 1 - t.t : t.b == i ? t.t : 0.0;
          if (w > 0) f -= w * push(s, *r, t, bd);
        }
      }
      s.p.f.col(i) += f;
    }
  }
  std::optional<double> energy(const State& s, const Neighbours& nb) const override {
    const LjBand bd = band(s);
    double E = 0;
    for (const int i : nb.owners(Family::CellCell)) {
      Touches t;
      const int n = nearest_segments(s, nb, i, bd.r0 * bd.r0, t);
      for (int k = 0; k < n; ++k) E += band_energy(std::sqrt(t[k].d2), bd);
    }
    return E;
  }
  bool wall_spring() const override { return true; }
  double dt_limit(const State& s) const override { return lj_dt_limit(s.c.f0_rc, s.c.r0_cc, min_wall_mass(s)); }

 private:
  static Eigen::Vector2d push(const State& s, int i, const Touch& t, const LjBand& bd) {
    return band_f_over_r(t.d2, bd) * (s.p.x.col(i) - t.cp);
  }
  std::vector<int> slot_;         // particle -> owner slot, valid for this step's owners
  std::vector<Touches> touches_;  // by owner slot
  std::vector<int> count_;
};

}  // namespace
std::unique_ptr<Effect> make_cell_cell_repulsion_segment() { return std::make_unique<CellCellRepulsionSegment>(); }
}  // namespace drycell::effects
