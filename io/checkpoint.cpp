#include "checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"
#include "provenance.hpp"

namespace drycell {
namespace {

// Version 2 adds the checksum and the neighbour-list build count; version 3
// drops the finished states' folder names (state_folder_name gives them).
constexpr char kMagic[8] = {'D', 'R', 'Y', 'C', 'K', 'P', 'T', '3'};

class Out {
 public:
  template <class T>
  void pod(const T& v) { buf_.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
  void str(const std::string& s) { pod<std::uint64_t>(s.size()), buf_.append(s); }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  template <class M>
  void mat(const M& m) {
    pod<std::uint64_t>(m.size());
    buf_.append(reinterpret_cast<const char*>(m.data()), m.size() * sizeof(double));
  }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class In {
 public:
  In(std::string bytes, std::string path) : buf_(std::move(bytes)), path_(std::move(path)) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = buf_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    need(n * sizeof(T));
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), buf_.data() + at_, n * sizeof(T));  // an empty vector's data() may be null
    at_ += n * sizeof(T);
    return v;
  }
  // Into an Eigen object of the size the set-up state already has.
  template <class M>
  void mat(M& m, const char* what) {
    const auto n = pod<std::uint64_t>();
    if (n != static_cast<std::uint64_t>(m.size()))
      throw std::runtime_error(path_ + ": " + what + ": " + std::to_string(n) + " values, the case has " +
                               std::to_string(m.size()));
    need(n * sizeof(double));
    if (n) std::memcpy(m.data(), buf_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
  }
  bool at_end() const { return at_ == buf_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (at_ + n > buf_.size()) throw std::runtime_error(path_ + ": truncated checkpoint");
  }
  std::string buf_, path_;
  size_t at_ = 0;
};

// The fields that change while a sweep runs; the rest comes from the set-up.
void put_state(Out& o, const State& s) {
  const Particles& p = s.p;
  o.pod<std::int64_t>(p.size());
  o.mat(p.x), o.mat(p.v), o.mat(p.f), o.mat(p.mass), o.mat(p.rho2d), o.mat(p.rho), o.mat(p.pressure);
  o.mat(p.drho2d), o.mat(p.dmass);
  o.pod<std::int64_t>(static_cast<std::int64_t>(s.cells.size()));
  for (const Cell& c : s.cells) {
    o.pod(c.Z), o.pod(c.Z_prev), o.pod(c.dZdt), o.pod(c.P_T), o.pod(c.Pi), o.pod(c.x_over_x0), o.pod(c.dx_dt);
    o.vec(c.L0), o.vec(c.L_turgid), o.vec(c.theta0), o.pod(c.wall_mass_fresh), o.vec(c.fluid_mass_fresh);
    o.pod(c.area), o.pod(c.perimeter), o.pod(c.lambda_mean);
  }
  o.pod(s.h), o.pod(s.D_setup), o.pod(s.time), o.pod(s.step), o.pod(s.mass_transferred);
}

void get_state(In& in, State& s, const std::string& path) {
  Particles& p = s.p;
  const auto n = in.pod<std::int64_t>();
  if (n != p.size())
    throw std::runtime_error(path + ": particles: " + std::to_string(n) + " in the checkpoint, the case sets up " +
                             std::to_string(p.size()));
  in.mat(p.x, "x"), in.mat(p.v, "v"), in.mat(p.f, "f"), in.mat(p.mass, "mass"), in.mat(p.rho2d, "rho2d");
  in.mat(p.rho, "rho"), in.mat(p.pressure, "pressure"), in.mat(p.drho2d, "drho2d"), in.mat(p.dmass, "dmass");
  const auto nc = in.pod<std::int64_t>();
  if (nc != static_cast<std::int64_t>(s.cells.size()))
    throw std::runtime_error(path + ": cells: " + std::to_string(nc) + " in the checkpoint, the case sets up " +
                             std::to_string(s.cells.size()));
  for (Cell& c : s.cells) {
    c.Z = in.pod<double>(), c.Z_prev = in.pod<double>(), c.dZdt = in.pod<double>();
    c.P_T = in.pod<double>(), c.Pi = in.pod<double>(), c.x_over_x0 = in.pod<double>(), c.dx_dt = in.pod<double>();
    c.L0 = in.vec<double>(), c.L_turgid = in.vec<double>(), c.theta0 = in.vec<double>();
    c.wall_mass_fresh = in.pod<double>(), c.fluid_mass_fresh = in.vec<double>();
    c.area = in.pod<double>(), c.perimeter = in.pod<double>(), c.lambda_mean = in.pod<double>();
  }
  s.h = in.pod<double>(), s.D_setup = in.pod<double>(), s.time = in.pod<double>();
  s.step = in.pod<long>(), s.mass_transferred = in.pod<double>();
}


}  // namespace

std::string scene_digest(const Scene& sc) { return files_digest({sc.case_file, sc.material_file}); }

void write_checkpoint(const std::string& path, const SweepCheckpoint& ck) {
  Out o;
  o.str(ck.case_name), o.str(ck.case_digest), o.str(ck.revision);
  const SweepPosition& sw = ck.sweep;
  o.pod<std::int32_t>(sw.state_index), o.pod(sw.x_prev), o.str(ck.sweep_csv);
  o.pod<std::uint64_t>(sw.done.size());
  for (const StateBrief& b : sw.done) {
    o.pod(b.x_nominal), o.pod(b.x_measured), o.pod(b.A), o.pod(b.P), o.pod(b.steps), o.pod(b.sim_time);
    o.pod(b.wall_time), o.pod<std::uint8_t>(b.equilibrium), o.pod<std::uint8_t>(b.unstable);
    o.str(b.stop_reason), o.str(b.diagnostic);
  }
  o.pod<std::uint8_t>(sw.have_fresh);
  if (sw.have_fresh) put_state(o, sw.fresh);
  put_state(o, sw.state);
  const RunProgress& g = sw.progress;
  o.pod(g.start), o.pod(g.step0), o.pod(g.M_start), o.pod(g.moved_start), o.pod(g.dt), o.pod(g.dt_first);
  o.pod(g.dt_min), o.pod(g.dt_max), o.pod(g.wall_before), o.vec(g.detector);
  o.str(ck.series_csv);
  o.pod<std::int64_t>(sw.neighbour_builds);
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
  ck.case_name = in.str(), ck.case_digest = in.str(), ck.revision = in.str();
  if (ck.case_name != sc.name || ck.case_digest != scene_digest(sc))
    throw std::runtime_error(path + ": written for case " + ck.case_name + " (digest " + ck.case_digest +
                             "), not for the case file as it is now; run without --resume to start over");
  if (ck.revision != git_revision() && !any_revision)
    throw std::runtime_error(path + ": written by program revision " + ck.revision + ", this is " +
                             git_revision() + "; a resumed run would not match an uninterrupted one");
  SweepPosition& sw = ck.sweep;
  sw.state_index = in.pod<std::int32_t>(), sw.x_prev = in.pod<double>(), ck.sweep_csv = in.str();
  sw.done.resize(in.pod<std::uint64_t>());
  for (StateBrief& b : sw.done) {
    b.x_nominal = in.pod<double>(), b.x_measured = in.pod<double>(), b.A = in.pod<double>();
    b.P = in.pod<double>(), b.steps = in.pod<long>(), b.sim_time = in.pod<double>();
    b.wall_time = in.pod<double>(), b.equilibrium = in.pod<std::uint8_t>(), b.unstable = in.pod<std::uint8_t>();
    b.stop_reason = in.str(), b.diagnostic = in.str();
  }
  sw.have_fresh = in.pod<std::uint8_t>();
  if (sw.have_fresh) sw.fresh = base, get_state(in, sw.fresh, path);
  sw.state = base;
  get_state(in, sw.state, path);
  RunProgress& g = sw.progress;
  g.start = in.pod<double>(), g.step0 = in.pod<long>(), g.M_start = in.pod<double>();
  g.moved_start = in.pod<double>(), g.dt = in.pod<double>(), g.dt_first = in.pod<double>();
  g.dt_min = in.pod<double>(), g.dt_max = in.pod<double>(), g.wall_before = in.pod<double>();
  g.detector = in.vec<double>();
  ck.series_csv = in.str();
  sw.neighbour_builds = in.pod<std::int64_t>();
  if (sw.state_index < 0 || sw.state_index >= static_cast<int>(sc.states.size()) || !in.at_end())
    throw std::runtime_error(path + ": inconsistent checkpoint (state index or trailing bytes)");
  return ck;
}

}  // namespace drycell
