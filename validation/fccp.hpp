#pragma once
// libfccp's header trips GCC's -Wstringop-truncation in code it inlines;
// the copy is bounded by design (file names are truncated on purpose).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop
