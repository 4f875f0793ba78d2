#include "neighbours.hpp"

#include "kernel.hpp"
#include "omp_defs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drycell {

void NeighbourRequest::want(Family f, double range) {
  const int k = static_cast<int>(f);
  wanted[k] = true;
  cutoff[k] = std::max(cutoff[k], range);
}

void Neighbours::configure(const NeighbourRequest& req, double skin) {
  req_ = req;
  skin_ = skin;
  x_built_.resize(2, 0);
}

long Neighbours::entries() const {
  long n = 0;
  for (int f = 0; f < kFamilies; ++f) n += pair_count(static_cast<Family>(f));
  return n;
}

bool Neighbours::needs_rebuild(const State& s) const {
  if (x_built_.cols() != s.p.size()) return true;
  // A pair can close in by twice the largest displacement; a growing h eats
  // into the same skin. Lists stay exact while the sum fits in the skin.
  double max2 = 0;
  const int n = s.p.size();
#pragma omp parallel for schedule(static) reduction(max : max2) if (n > kOmpParticles)
  for (int i = 0; i < n; ++i)
    max2 = std::max(max2, (s.p.x.col(i) - x_built_.col(i)).squaredNorm());
  double used = 2.0 * std::sqrt(max2);
  if (req_.wanted[fi(Family::FluidFluid)]) used += std::max(0.0, 2.0 * (s.h - built_h_));
  return used > skin_;
}

// The one family a pair (i, j) belongs to, or -1: families are disjoint, so
// one sweep over the candidates fills every list.
int Neighbours::family_of(const State& s, int i, int j) const {
  if (i == j) return -1;
  const bool same = s.p.cell[i] == s.p.cell[j];
  const bool fi_ = s.p.kind[i] == Kind::Fluid, fj = s.p.kind[j] == Kind::Fluid;
  if (!same) return (!fi_ && !fj) ? fi(Family::CellCell) : -1;
  if (fi_) return fj ? fi(Family::FluidFluid) : fi(Family::FluidWall);
  if (fj) return fi(Family::WallFluid);
  const Cell& c = s.cells[s.p.cell[i]];
  int d = std::abs(i - j);
  d = std::min(d, c.wall_count - d);
  return d >= 2 ? fi(Family::WallWall) : -1;
}

void Neighbours::build(const State& s) {
  const int n = s.p.size();
  std::array<double, kFamilies> cut{};
  double cmax = 0;
  for (int f = 0; f < kFamilies; ++f) {
    if (!req_.wanted[f]) continue;
    cut[f] = req_.cutoff[f];
    if (f == fi(Family::FluidFluid)) cut[f] = std::max(cut[f], 2.0 * s.h);
    cut[f] += skin_;
    cmax = std::max(cmax, cut[f]);
  }
  // Bins of size cmax over the bounding box. A blown-up state (NaN, or
  // particles flung far away) must not make the grid huge: the bin count is
  // capped (bins just get larger) and non-finite positions go to bin 0; the
  // stability guard reports such a state at its next check.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int i = 0; i < n; ++i)
    if (s.p.x.col(i).allFinite()) lo = lo.cwiseMin(s.p.x.col(i)), hi = hi.cwiseMax(s.p.x.col(i));
  if (!(hi.x() >= lo.x())) lo = hi = Eigen::Vector2d::Zero();
  const double max_bins = 4.0 * n + 64;
  // No family requested: one bin (the lists stay empty).
  double cell = cmax > 0 ? cmax : std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-12}) * 2;
  while (((hi.x() - lo.x()) / cell + 1) * ((hi.y() - lo.y()) / cell + 1) > max_bins) cell *= 2;
  const int nx = std::max(1, static_cast<int>((hi.x() - lo.x()) / cell) + 1);
  const int ny = std::max(1, static_cast<int>((hi.y() - lo.y()) / cell) + 1);
  bin_of_.resize(n);
  bin_start_.assign(static_cast<size_t>(nx) * ny + 1, 0);
  for (int i = 0; i < n; ++i) {
    int bx = 0, by = 0;
    if (s.p.x.col(i).allFinite()) {
      bx = std::clamp(static_cast<int>((s.p.x(0, i) - lo.x()) / cell), 0, nx - 1);
      by = std::clamp(static_cast<int>((s.p.x(1, i) - lo.y()) / cell), 0, ny - 1);
    }
    bin_of_[i] = by * nx + bx;
    ++bin_start_[bin_of_[i] + 1];
  }
  for (size_t b = 1; b < bin_start_.size(); ++b) bin_start_[b] += bin_start_[b - 1];
  bin_items_.resize(n);
  {
    std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
    for (int i = 0; i < n; ++i) bin_items_[fill[bin_of_[i]]++] = i;  // ascending i per bin
  }
  std::array<double, kFamilies> cut2{};
  for (int f = 0; f < kFamilies; ++f) cut2[f] = cut[f] * cut[f];

  // Candidates: the particles of the 3 x 3 bins around i.
  auto visit = [&](int i, auto&& fn) {
    const int b = bin_of_[i], bx = b % nx, by = b / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      const int yy = by + dy;
      if (yy < 0 || yy >= ny) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = bx + dx;
        if (xx < 0 || xx >= nx) continue;
        const int bb = yy * nx + xx;
        for (int q = bin_start_[bb]; q < bin_start_[bb + 1]; ++q) fn(bin_items_[q]);
      }
    }
  };
  // Two sweeps over the candidates, parallel over particles: count every
  // family's partners of i, then fill them. A family not wanted gets
  // cut2 = -1, so no pair is ever kept for it.
  for (int f = 0; f < kFamilies; ++f) {
    if (req_.wanted[f]) {
      off_[f].assign(n + 1, 0);
    } else {
      off_[f].clear();
      idx_[f].clear();
      own_[f].clear();
      cut2[f] = -1;
    }
  }
  const double cmax2 = cmax * cmax;  // beyond every family's cut-off
  auto partners = [&](int i, auto&& keep) {
    const double xi = s.p.x(0, i), yi = s.p.x(1, i);
    visit(i, [&](int j) {
      const double dx = xi - s.p.x(0, j), dy = yi - s.p.x(1, j);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= cmax2) return;
      const int f = family_of(s, i, j);
      if (f >= 0 && r2 < cut2[f]) keep(f, j);
    });
  };
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
  for (int i = 0; i < n; ++i) {
    std::array<int, kFamilies> cnt{};
    partners(i, [&](int f, int) { ++cnt[f]; });
    for (int f = 0; f < kFamilies; ++f)
      if (req_.wanted[f]) off_[f][i + 1] = cnt[f];
  }
  for (int f = 0; f < kFamilies; ++f) {
    if (!req_.wanted[f]) continue;
    auto& off = off_[f];
    auto& own = own_[f];
    own.clear();
    for (int i = 0; i < n; ++i) {
      if (off[i + 1] > 0) own.push_back(i);
      off[i + 1] += off[i];
    }
    idx_[f].resize(off[n]);
  }
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
  for (int i = 0; i < n; ++i) {
    std::array<int, kFamilies> w{};
    for (int f = 0; f < kFamilies; ++f)
      if (req_.wanted[f]) w[f] = off_[f][i];
    partners(i, [&](int f, int j) { idx_[f][w[f]++] = j; });
    for (int f = 0; f < kFamilies; ++f)
      if (req_.wanted[f]) std::sort(idx_[f].begin() + off_[f][i], idx_[f].begin() + off_[f][i + 1]);
  }
  x_built_ = s.p.x;
  built_h_ = s.h;
  ++builds_;
  update_sph_pairs(s);
}

// The pair table's kernel gradients, one loop per kernel so the pair loop
// has no branch (decision D34).
template <class Grad>
void Neighbours::fill_sph_pairs(const State& s, const Grad& grad) {
  const int f = fi(Family::FluidFluid);
  const auto& off = off_[f];
  const auto& idx = idx_[f];
  const int n = s.p.size();
  const double cut2 = 4.0 * s.h * s.h;
#pragma omp parallel for schedule(static) if (n > kOmpParticles)
  for (int i = 0; i < n; ++i) {
    int w = off[i];
    const double xi = s.p.x(0, i), yi = s.p.x(1, i);
    for (int q = off[i]; q < off[i + 1]; ++q) {
      const int j = idx[q];
      const double dx = xi - s.p.x(0, j), dy = yi - s.p.x(1, j);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= cut2) continue;
      const double r = std::sqrt(r2);
      sph_j_[w] = j;
      sph_r_[w] = r;
      sph_F_[w] = grad(r);
      ++w;
    }
    sph_len_[i] = w - off[i];
  }
}

void Neighbours::update_sph_pairs(const State& s) {
  const int f = fi(Family::FluidFluid);
  if (!req_.wanted[f]) return;
  const int n = s.p.size();
  sph_len_.resize(n);
  sph_j_.resize(idx_[f].size());
  sph_F_.resize(idx_[f].size());
  sph_r_.resize(idx_[f].size());
  if (s.c.kernel == kernel::Kind::Quartic)
    fill_sph_pairs(s, kernel::GradOverR(s.h));
  else
    fill_sph_pairs(s, kernel::GradOverRWendland(s.h));
}

}  // namespace drycell
