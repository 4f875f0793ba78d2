#include "neighbours.hpp"

#include "kernel.hpp"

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

bool Neighbours::needs_rebuild(const State& s) const {
  if (x_built_.cols() != s.p.size()) return true;
  // A pair can close in by twice the largest displacement; a growing h eats
  // into the same skin. Lists stay exact while the sum fits in the skin.
  double max2 = 0;
  const int n = s.p.size();
#pragma omp parallel for schedule(static) reduction(max : max2) if (n > 2000)
  for (int i = 0; i < n; ++i)
    max2 = std::max(max2, (s.p.x.col(i) - x_built_.col(i)).squaredNorm());
  double used = 2.0 * std::sqrt(max2);
  if (req_.wanted[fi(Family::FluidFluid)]) used += std::max(0.0, 2.0 * (s.h - built_h_));
  return used > skin_;
}

bool Neighbours::accepts(const State& s, Family f, int i, int j) const {
  if (i == j) return false;
  const bool same = s.p.cell[i] == s.p.cell[j];
  const bool fi_ = s.p.kind[i] == Kind::Fluid, fj = s.p.kind[j] == Kind::Fluid;
  switch (f) {
    case Family::FluidFluid: return same && fi_ && fj;
    case Family::FluidWall: return same && fi_ && !fj;
    case Family::WallFluid: return same && !fi_ && fj;
    case Family::WallWall: {
      if (!same || fi_ || fj) return false;
      const Cell& c = s.cells[s.p.cell[i]];
      int d = std::abs(i - j);
      d = std::min(d, c.wall_count - d);
      return d >= 2;
    }
    case Family::CellCell: return !same && !fi_ && !fj;
    default: return false;
  }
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

  // Two passes per family: count, then fill, both parallel over particles.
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
  for (int f = 0; f < kFamilies; ++f) {
    auto& off = off_[f];
    auto& idx = idx_[f];
    if (!req_.wanted[f]) { off.clear(); idx.clear(); continue; }
    const Family fam = static_cast<Family>(f);
    off.assign(n + 1, 0);
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int i = 0; i < n; ++i) {
      int cnt = 0;
      visit(i, [&](int j) {
        if ((s.p.x.col(i) - s.p.x.col(j)).squaredNorm() < cut2[f] && accepts(s, fam, i, j)) ++cnt;
      });
      off[i + 1] = cnt;
    }
    for (int i = 0; i < n; ++i) off[i + 1] += off[i];
    idx.resize(off[n]);
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int i = 0; i < n; ++i) {
      int w = off[i];
      visit(i, [&](int j) {
        if ((s.p.x.col(i) - s.p.x.col(j)).squaredNorm() < cut2[f] && accepts(s, fam, i, j)) idx[w++] = j;
      });
      std::sort(idx.begin() + off[i], idx.begin() + off[i + 1]);
    }
  }
  x_built_ = s.p.x;
  built_h_ = s.h;
  ++builds_;
  update_sph_pairs(s);
}

void Neighbours::update_sph_pairs(const State& s) {
  const int f = fi(Family::FluidFluid);
  if (!req_.wanted[f]) return;
  const auto& off = off_[f];
  const auto& idx = idx_[f];
  const int n = s.p.size();
  sph_len_.resize(n);
  sph_j_.resize(idx.size());
  sph_F_.resize(idx.size());
  const double h = s.h, cut2 = 4.0 * h * h;
  const kernel::GradOverR grad(h);
#pragma omp parallel for schedule(static) if (n > 2000)
  for (int i = 0; i < n; ++i) {
    int w = off[i];
    for (int q = off[i]; q < off[i + 1]; ++q) {
      const int j = idx[q];
      const double r2 = (s.p.x.col(i) - s.p.x.col(j)).squaredNorm();
      if (r2 >= cut2) continue;
      sph_j_[w] = j;
      sph_F_[w] = grad(std::sqrt(r2));
      ++w;
    }
    sph_len_[i] = w - off[i];
  }
}

}  // namespace drycell
