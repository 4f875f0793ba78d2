#include "peak_memory.hpp"

#include <cmath>
#include <sys/resource.h>

namespace drycell {

double peak_rss_mib() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0 || u.ru_maxrss <= 0) return NAN;
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace drycell
