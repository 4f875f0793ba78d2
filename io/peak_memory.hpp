#pragma once
// The process's peak resident memory so far, for the summary's memory block:
// what a case really cost, beside what the loader estimated (size_estimate.hpp).
namespace drycell {

// Peak resident set size of this process since it started (MiB; getrusage's
// ru_maxrss). Process-wide: in a sweep it is the peak of every state so far,
// and of a resumed run only since the resume. NaN where the system has none.
double peak_rss_mib();

}  // namespace drycell
