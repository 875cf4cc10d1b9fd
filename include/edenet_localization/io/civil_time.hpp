// Calendar date/time -> seconds since 1970 (UTC), without the C library's time zone.
#pragma once

namespace edenet::io {

/// Seconds since 1970-01-01 00:00 UTC; returns false for a field out of range.
bool civilToEpoch(int year, int month, int day, int hour, int minute, double second, double* out);

}  // namespace edenet::io
