#include "checkpoint.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "atomic_file.hpp"
#include "provenance.hpp"

namespace drycell {
namespace {

// Version 2 adds the checksum and the neighbour-list build count; version 3
// drops the finished states' folder names (state_folder_name gives them);
// version 4 adds each cell's adaptive-ramp wait; version 5 the checkpoint at
// a state's start (a sweep cut short by --lowest-state); version 6 the
// density each cell's wait began at.
constexpr char kMagic[8] = {'D', 'R', 'Y', 'C', 'K', 'P', 'T', '6'};

// Saving and loading go through the same field lists below (state_fields,
// checkpoint_fields), once with Out and once with In: a field added there is
// saved and loaded, and the two can never disagree on the layout.
class Out {
 public:
  static constexpr bool loading = false;
  // count_only: add up the bytes, store none (the sizing pass, so the one
  // buffer is allocated once at its final size: a growing string would hold
  // its old and new copy at once, and a paper tissue's payload is some 6 MB).
  explicit Out(bool count_only = false) : count_only_(count_only) {}
  void reserve(size_t n) { buf_.reserve(n); }
  size_t size() const { return count_only_ ? n_ : buf_.size(); }
  template <class T>
  void pod(const T& v) { append(&v, sizeof(T)); }
  // Stored as S (a fixed width), held as T.
  template <class S, class T>
  void as(const T& v) { pod(static_cast<S>(v)); }
  void str(const std::string& s) { pod<std::uint64_t>(s.size()), append(s.data(), s.size()); }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  template <class M>
  void mat(const M& m, const char*) {
    pod<std::uint64_t>(m.size());
    append(m.data(), m.size() * sizeof(double));
  }
  // A count the set-up fixes (particles, cells): written; checked on loading.
  void count(std::int64_t n, const char*) { pod(n); }
  // A list whose length the checkpoint decides (the finished states).
  template <class T>
  void list_size(const std::vector<T>& v) { pod<std::uint64_t>(v.size()); }
  std::string& bytes() { return buf_; }

 private:
  void append(const void* p, size_t n) {
    if (count_only_)
      n_ += n;
    else if (n)
      buf_.append(static_cast<const char*>(p), n);
  }
  bool count_only_;
  size_t n_ = 0;
  std::string buf_;
};

class In {
 public:
  static constexpr bool loading = true;
  // Reads `bytes` from offset `at` on (the payload after the file's head).
  In(std::string bytes, std::string path, size_t at) : buf_(std::move(bytes)), path_(std::move(path)), at_(at) {}
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(&v, buf_.data() + at_, sizeof(T));
    at_ += sizeof(T);
  }
  template <class S, class T>
  void as(T& v) {
    S s;
    pod(s);
    v = static_cast<T>(s);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s = buf_.substr(at_, n);
    at_ += n;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    need(n * sizeof(T));
    v.resize(n);
    if (n) std::memcpy(v.data(), buf_.data() + at_, n * sizeof(T));  // an empty vector's data() may be null
    at_ += n * sizeof(T);
  }
  // Into an Eigen object of the size the set-up state already has.
  template <class M>
  void mat(M& m, const char* what) {
    std::uint64_t n = 0;
    pod(n);
    if (n != static_cast<std::uint64_t>(m.size()))
      throw std::runtime_error(path_ + ": " + what + ": " + std::to_string(n) + " values, the case has " +
                               std::to_string(m.size()));
    need(n * sizeof(double));
    if (n) std::memcpy(m.data(), buf_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
  }
  void count(std::int64_t expected, const char* what) {
    std::int64_t n = 0;
    pod(n);
    if (n != expected)
      throw std::runtime_error(path_ + ": " + what + ": " + std::to_string(n) + " in the checkpoint, the case sets up " +
                               std::to_string(expected));
  }
  template <class T>
  void list_size(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > buf_.size()) throw std::runtime_error(path_ + ": truncated checkpoint");  // each entry takes bytes
    v.resize(n);
  }
  bool at_end() const { return at_ == buf_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (at_ + n > buf_.size()) throw std::runtime_error(path_ + ": truncated checkpoint");
  }
  std::string buf_, path_;
  size_t at_ = 0;
};

// The fields of a State that change while a sweep runs; the rest (material,
// constants, bonds, pores) comes from the set-up. S is State or const State.
template <class A, class S>
void state_fields(A& a, S& s) {
  auto& p = s.p;
  a.count(p.size(), "particles");
  a.mat(p.x, "x"), a.mat(p.v, "v"), a.mat(p.f, "f"), a.mat(p.mass, "mass"), a.mat(p.rho2d, "rho2d");
  a.mat(p.rho, "rho"), a.mat(p.pressure, "pressure"), a.mat(p.drho2d, "drho2d"), a.mat(p.dmass, "dmass");
  a.count(static_cast<std::int64_t>(s.cells.size()), "cells");
  for (auto& c : s.cells) {
    a.pod(c.Z), a.pod(c.Z_prev), a.pod(c.dZdt), a.pod(c.P_T), a.pod(c.Pi), a.pod(c.x_over_x0), a.pod(c.dx_dt);
    a.pod(c.wait), a.pod(c.wait_density_start);
    a.vec(c.L0), a.vec(c.L_turgid), a.vec(c.theta0), a.pod(c.wall_mass_fresh), a.vec(c.fluid_mass_fresh);
    a.pod(c.area), a.pod(c.perimeter), a.pod(c.lambda_mean);
  }
  a.pod(s.h), a.pod(s.D_setup), a.pod(s.time), a.pod(s.step), a.pod(s.mass_transferred);
}

// Everything after the case name, digest and revision (read first, to refuse
// a foreign checkpoint before anything else). P is SweepPosition or const,
// S std::string or const: writing reads the sweep's own position and texts,
// copying nothing. `base`: the set-up state a loaded State starts from.
template <class A, class P, class S>
void checkpoint_fields(A& a, P& sw, S& sweep_csv, S& series_csv, const State* base) {
  a.template as<std::int32_t>(sw.state_index), a.pod(sw.x_prev), a.str(sweep_csv);
  a.list_size(sw.done);
  for (auto& b : sw.done) {
    a.pod(b.x_nominal), a.pod(b.x_measured), a.pod(b.A), a.pod(b.P), a.pod(b.steps), a.pod(b.sim_time);
    a.pod(b.wall_time), a.template as<std::uint8_t>(b.equilibrium), a.template as<std::uint8_t>(b.unstable);
    a.str(b.stop_reason), a.str(b.diagnostic);
  }
  a.template as<std::uint8_t>(sw.have_fresh);
  if constexpr (A::loading) {
    if (sw.have_fresh) {
      auto fresh = std::make_shared<State>(*base);
      state_fields(a, *fresh);
      sw.fresh = std::move(fresh);
    }
    sw.state = *base;
  } else if (sw.have_fresh) {
    state_fields(a, *sw.fresh);
  }
  state_fields(a, sw.state);
  auto& g = sw.progress;
  a.pod(g.start), a.pod(g.step0), a.pod(g.M_start), a.pod(g.moved_start), a.pod(g.dt), a.pod(g.dt_first);
  a.pod(g.dt_min), a.pod(g.dt_max), a.pod(g.wall_before), a.vec(g.detector);
  a.str(series_csv);
  a.template as<std::int64_t>(sw.neighbour_builds);
  a.template as<std::uint8_t>(sw.at_state_start);
}

}  // namespace

std::string scene_digest(const Scene& sc) { return files_digest({sc.case_file, sc.material_file}); }

void write_checkpoint(const std::string& path, const CheckpointHead& head, const SweepPosition& at,
                      const std::string& sweep_csv, const std::string& series_csv) {
  // The magic, a checksum slot, then the payload; the checksum (of the
  // payload) goes into its slot last. One buffer of the final size.
  constexpr size_t kSum = sizeof kMagic, kHead = sizeof kMagic + sizeof(std::uint64_t);
  auto fill = [&](Out& o) {
    for (char ch : kMagic) o.pod(ch);
    o.pod<std::uint64_t>(0);
    o.str(head.case_name), o.str(head.case_digest), o.str(head.revision);
    checkpoint_fields(o, at, sweep_csv, series_csv, nullptr);
  };
  Out sizer(true);
  fill(sizer);
  Out o;
  o.reserve(sizer.size());
  fill(o);
  std::string& bytes = o.bytes();
  const std::uint64_t sum = fnv1a64(std::string_view(bytes).substr(kHead));
  std::memcpy(bytes.data() + kSum, &sum, sizeof sum);
  atomic_write(path, bytes);
}

SweepCheckpoint read_checkpoint(const std::string& path, const Scene& sc, const State& base, bool any_revision) {
  std::string bytes = read_file(path);
  constexpr size_t kHead = sizeof kMagic + sizeof(std::uint64_t);
  if (bytes.size() < kHead || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a DryCell checkpoint (of this version)");
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + sizeof kMagic, sizeof sum);
  if (fnv1a64(std::string_view(bytes).substr(kHead)) != sum)
    throw std::runtime_error(path + ": checksum mismatch: the checkpoint is damaged; run without --resume to start over");
  In in(std::move(bytes), path, kHead);
  SweepCheckpoint ck;
  in.str(ck.case_name), in.str(ck.case_digest), in.str(ck.revision);
  if (ck.case_name != sc.name || ck.case_digest != scene_digest(sc))
    throw std::runtime_error(path + ": written for case " + ck.case_name + " (digest " + ck.case_digest +
                             "), not for the case file as it is now; run without --resume to start over");
  if (ck.revision != program_identity() && !any_revision)
    throw std::runtime_error(path + ": written by program " + ck.revision + ", this is " + program_identity() +
                             "; a resumed run would not match an uninterrupted one");
  checkpoint_fields(in, ck.sweep, ck.sweep_csv, ck.series_csv, &base);
  const int k = ck.sweep.state_index;
  if (!in.at_end()) throw std::runtime_error(path + ": inconsistent checkpoint (trailing bytes)");
  if (ck.sweep.at_state_start && k >= static_cast<int>(sc.states.size())) {
    char last[32];
    std::snprintf(last, sizeof last, "%.3g", ck.sweep.x_prev);
    throw std::runtime_error(path + ": the sweep has run every state this run lists (the last, X/X0 " + last +
                             "); a lower --lowest-state continues it");
  }
  if (k < 0 || k >= static_cast<int>(sc.states.size()))
    throw std::runtime_error(path + ": inconsistent checkpoint (state index " + std::to_string(k) + " of " +
                             std::to_string(sc.states.size()) + " states)");
  return ck;
}

}  // namespace drycell
