// How a golden file is compared with what this build computes
// (tests/test_golden.cpp, tests/golden/README.md).
//
// On the platform the files were written on (tests/golden/PLATFORM: compiler,
// C library, Eigen, CPU architecture, whether the CPU has FMA, which picks
// glibc's exp/log/pow variants) the comparison is bitwise: any difference is a
// change of the arithmetic. On another platform the last bits of libm's
// results may differ, so each number is compared to kForeignTolerance of its
// column's scale (the largest magnitude that column takes in the file: a
// per-cell force sum near zero by cancellation is judged against the largest
// one, not against itself, and, where the caller says so, against the
// per-particle column it sums), the hash line is skipped, and every text token
// must still match exactly. The result says which comparison was made.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <gnu/libc-version.h>

namespace drycell::test {

inline constexpr double kForeignTolerance = 1e-10;

// The bits of libm's answers on a fixed set of arguments: glibc picks its
// exp/log/pow/sin/cos variants by CPU feature (FMA or not; also set by
// GLIBC_TUNABLES), and the variants differ in the last bit, so this is what
// says whether two machines' libm agree.
inline std::string libm_probe() {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) h = (h ^ ((b >> (8 * k)) & 0xff)) * 1099511628211ULL;
  };
  for (int i = 1; i <= 4096; ++i) {
    const double x = 0.001 * i + 1e-7 * (i % 7);
    add(std::exp(-x)), add(std::log(x)), add(std::pow(x, 1.7)), add(std::sin(x)), add(std::cos(x));
  }
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// One line per item, the form of tests/golden/PLATFORM.
inline std::string golden_platform() {
  std::ostringstream o;
#if defined(__x86_64__)
  const char* arch = "x86_64";
  const bool fma = __builtin_cpu_supports("fma");
#elif defined(__aarch64__)
  const char* arch = "aarch64";
  const bool fma = true;  // part of the base instruction set
#else
  const char* arch = "other";
  const bool fma = false;
#endif
  o << "compiler " << __VERSION__ << "\n"
    << "libc glibc " << gnu_get_libc_version() << "\n"
    << "eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << "\n"
    << "arch " << arch << "\n"
    << "cpu_fma " << (fma ? "yes" : "no") << "\n"
    << "libm_probe " << libm_probe() << "\n";
  return o.str();
}

struct GoldenComparison {
  bool accepted = false;
  bool bitwise = true;        // false: the foreign-platform comparison was made
  double worst_relative = 0;  // largest difference / column scale (foreign comparison)
  std::string message;        // where it first failed, or what was compared
};

namespace golden_detail {
inline std::vector<std::string> lines(const std::string& t) {
  std::vector<std::string> out;
  std::istringstream s(t);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}
inline std::vector<std::string> tokens(const std::string& l) {
  std::vector<std::string> out;
  std::istringstream s(l);
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}
inline bool number(const std::string& w, double& v) {
  char* end = nullptr;
  v = std::strtod(w.c_str(), &end);
  return !w.empty() && end == w.c_str() + w.size();
}
// A column: the line's first word and the token's position ("cell", 3).
using Column = std::pair<std::string, size_t>;
}  // namespace golden_detail

// `scale_from`: columns whose scale is at least another's - a per-cell sum
// of forces is a cancellation residue near 0, and its last-bit noise is that
// of the forces summed (the per-particle column), not of the residue.
inline GoldenComparison compare_golden(const std::string& file, const std::string& ref, const std::string& now,
                                       bool same_platform,
                                       const std::map<golden_detail::Column, golden_detail::Column>& scale_from = {}) {
  using namespace golden_detail;
  GoldenComparison r;
  r.bitwise = same_platform;
  const auto a = lines(ref), b = lines(now);
  if (a.size() != b.size()) {
    r.message = file + ": the file has " + std::to_string(a.size()) + " lines, the computation " +
                std::to_string(b.size());
    return r;
  }
  if (same_platform) {
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i] != b[i]) {
        r.message = file + ":" + std::to_string(i + 1) + " differs (bitwise comparison, same platform)\n  file: " +
                    a[i] + "\n  now:  " + b[i];
        return r;
      }
    r.accepted = true;
    r.message = "bitwise";
    return r;
  }
  std::map<Column, double> scale;
  for (const auto& l : a) {
    if (l.empty() || l[0] == '#') continue;
    const auto t = tokens(l);
    for (size_t k = 1; k < t.size(); ++k)
      if (double v; number(t[k], v)) scale[{t[0], k}] = std::max(scale[{t[0], k}], std::abs(v));
  }
  for (const auto& [col, from] : scale_from) scale[col] = std::max(scale[col], scale[from]);
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string where = file + ":" + std::to_string(i + 1);
    if (a[i].rfind("hash ", 0) == 0 && b[i].rfind("hash ", 0) == 0) continue;  // every bit: not comparable here
    if (a[i].empty() || a[i][0] == '#') {
      if (a[i] != b[i]) {
        r.message = where + " differs (a header line)";
        return r;
      }
      continue;
    }
    const auto ta = tokens(a[i]), tb = tokens(b[i]);
    if (ta.size() != tb.size()) {
      r.message = where + ": " + std::to_string(ta.size()) + " fields in the file, " + std::to_string(tb.size()) + " now";
      return r;
    }
    for (size_t k = 0; k < ta.size(); ++k) {
      double va, vb;
      const bool na = k > 0 && number(ta[k], va), nb = k > 0 && number(tb[k], vb);
      if (!na || !nb) {
        if (ta[k] != tb[k]) {
          r.message = where + ": '" + ta[k] + "' in the file, '" + tb[k] + "' now";
          return r;
        }
        continue;
      }
      const double s = scale[{ta[0], k}];
      const double rel = s > 0 ? std::abs(va - vb) / s : (va == vb ? 0.0 : INFINITY);
      r.worst_relative = std::max(r.worst_relative, rel);
      if (!(rel <= kForeignTolerance)) {
        std::ostringstream m;
        m << where << " field " << k + 1 << ": " << ta[k] << " in the file, " << tb[k] << " now, "
          << rel << " of the column's scale " << s << " (foreign platform: tolerance " << kForeignTolerance << ")";
        r.message = m.str();
        return r;
      }
    }
  }
  r.accepted = true;
  std::ostringstream m;
  m << "foreign platform: every number within " << kForeignTolerance << " of its column's scale (worst "
    << r.worst_relative << "), not bitwise";
  r.message = m.str();
  return r;
}

}  // namespace drycell::test
