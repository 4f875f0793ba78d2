#include "checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "atomic_file.hpp"
#include "provenance.hpp"

namespace drycell {
namespace {

// Version 2 adds the checksum and the neighbour-list build count; version 3
// drops the finished states' folder names (state_folder_name gives them);
// version 4 adds each cell's adaptive-ramp wait.
constexpr char kMagic[8] = {'D', 'R', 'Y', 'C', 'K', 'P', 'T', '4'};

// Saving and loading go through the same field lists below (state_fields,
// checkpoint_fields), once with Out and once with In: a field added there is
// saved and loaded, and the two can never disagree on the layout.
class Out {
 public:
  static constexpr bool loading = false;
  template <class T>
  void pod(const T& v) { buf_.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
  // Stored as S (a fixed width), held as T.
  template <class S, class T>
  void as(const T& v) { pod(static_cast<S>(v)); }
  void str(const std::string& s) { pod<std::uint64_t>(s.size()), buf_.append(s); }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  template <class M>
  void mat(const M& m, const char*) {
    pod<std::uint64_t>(m.size());
    buf_.append(reinterpret_cast<const char*>(m.data()), m.size() * sizeof(double));
  }
  // A count the set-up fixes (particles, cells): written; checked on loading.
  void count(std::int64_t n, const char*) { pod(n); }
  // A list whose length the checkpoint decides (the finished states).
  template <class T>
  void list_size(const std::vector<T>& v) { pod<std::uint64_t>(v.size()); }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class In {
 public:
  static constexpr bool loading = true;
  In(std::string bytes, std::string path) : buf_(std::move(bytes)), path_(std::move(path)) {}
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
    a.pod(c.wait);
    a.vec(c.L0), a.vec(c.L_turgid), a.vec(c.theta0), a.pod(c.wall_mass_fresh), a.vec(c.fluid_mass_fresh);
    a.pod(c.area), a.pod(c.perimeter), a.pod(c.lambda_mean);
  }
  a.pod(s.h), a.pod(s.D_setup), a.pod(s.time), a.pod(s.step), a.pod(s.mass_transferred);
}

// Everything after the case name, digest and revision (read first, to refuse
// a foreign checkpoint before anything else). C is SweepCheckpoint or const.
// `base`: the set-up state a loaded State starts from.
template <class A, class C>
void checkpoint_fields(A& a, C& ck, const State* base) {
  auto& sw = ck.sweep;
  a.template as<std::int32_t>(sw.state_index), a.pod(sw.x_prev), a.str(ck.sweep_csv);
  a.list_size(sw.done);
  for (auto& b : sw.done) {
    a.pod(b.x_nominal), a.pod(b.x_measured), a.pod(b.A), a.pod(b.P), a.pod(b.steps), a.pod(b.sim_time);
    a.pod(b.wall_time), a.template as<std::uint8_t>(b.equilibrium), a.template as<std::uint8_t>(b.unstable);
    a.str(b.stop_reason), a.str(b.diagnostic);
  }
  a.template as<std::uint8_t>(sw.have_fresh);
  if constexpr (A::loading) sw.fresh = *base, sw.state = *base;
  if (sw.have_fresh) state_fields(a, sw.fresh);
  state_fields(a, sw.state);
  auto& g = sw.progress;
  a.pod(g.start), a.pod(g.step0), a.pod(g.M_start), a.pod(g.moved_start), a.pod(g.dt), a.pod(g.dt_first);
  a.pod(g.dt_min), a.pod(g.dt_max), a.pod(g.wall_before), a.vec(g.detector);
  a.str(ck.series_csv);
  a.template as<std::int64_t>(sw.neighbour_builds);
}

}  // namespace

std::string scene_digest(const Scene& sc) { return files_digest({sc.case_file, sc.material_file}); }

void write_checkpoint(const std::string& path, const SweepCheckpoint& ck) {
  Out o;
  o.str(ck.case_name), o.str(ck.case_digest), o.str(ck.revision);
  checkpoint_fields(o, ck, nullptr);
  Out head;
  for (char ch : kMagic) head.pod(ch);
  head.pod<std::uint64_t>(fnv1a64(o.bytes()));
  atomic_write(path, head.bytes() + o.bytes());
}

SweepCheckpoint read_checkpoint(const std::string& path, const Scene& sc, const State& base, bool any_revision) {
  const std::string bytes = read_file(path);
  constexpr size_t kHead = sizeof kMagic + sizeof(std::uint64_t);
  if (bytes.size() < kHead || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a DryCell checkpoint (of this version)");
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + sizeof kMagic, sizeof sum);
  if (fnv1a64(std::string_view(bytes).substr(kHead)) != sum)
    throw std::runtime_error(path + ": checksum mismatch: the checkpoint is damaged; run without --resume to start over");
  In in(bytes.substr(kHead), path);
  SweepCheckpoint ck;
  in.str(ck.case_name), in.str(ck.case_digest), in.str(ck.revision);
  if (ck.case_name != sc.name || ck.case_digest != scene_digest(sc))
    throw std::runtime_error(path + ": written for case " + ck.case_name + " (digest " + ck.case_digest +
                             "), not for the case file as it is now; run without --resume to start over");
  if (ck.revision != program_identity() && !any_revision)
    throw std::runtime_error(path + ": written by program " + ck.revision + ", this is " + program_identity() +
                             "; a resumed run would not match an uninterrupted one");
  checkpoint_fields(in, ck, &base);
  const int k = ck.sweep.state_index;
  if (k < 0 || k >= static_cast<int>(sc.states.size()) || !in.at_end())
    throw std::runtime_error(path + ": inconsistent checkpoint (state index or trailing bytes)");
  return ck;
}

}  // namespace drycell
