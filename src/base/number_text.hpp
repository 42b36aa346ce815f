// How whirl writes a number into text: captions, sentences, tables, error messages. One function per
// spelling, so that two places that show the same quantity show it the same way.
#pragma once

#include <cstddef>
#include <string>

namespace whirl {

// A fixed number of decimals, as in a table: fixed(0.425, 4) → "0.4250", fixed(2.5, 0) → "2".
std::string fixed(double value, int decimals);
// The same with a sign always shown, for differences: signed_fixed(0.005, 4) → "+0.0050".
std::string signed_fixed(double value, int decimals);

// A fixed number of decimals without trailing zeros (nor a trailing point), "-0" as "0":
// trimmed_fixed(1.2500, 3) → "1.25", trimmed_fixed(2.0004, 3) → "2", trimmed_fixed(-0.0001, 3) → "0".
// For coordinates in SVG.
std::string trimmed_fixed(double value, int decimals);

// `digits` significant digits, printf's %.*g: significant_text(1234567.891, 4) → "1.235e+06",
// significant_text(0.5, 10) → "0.5"; non-finite values as "nan", "-nan", "inf", "-inf".
std::string significant_text(double value, int digits);
// The same appended to a string, without a temporary (megabytes of CSV rows).
void append_significant(std::string& out, double value, int digits);

// A number in the report's CSV tables (sweep, branch, Mathieu, map and machine tables): 10 significant digits,
// significant_text(value, 10).
std::string csv_number(double value);
void append_csv_number(std::string& out, double value);

// 17 significant digits, %.17g: always reads back as the same double, in a fixed number of digits rather than
// the fewest (0.1 → "0.10000000000000001"). For the figures' data files and a model parameter quoted in an error.
std::string full_precision_text(double value);

// The shortest plain decimal (no exponent, no trailing zeros) within 1e-9 relative of the value:
// 0.55 → "0.55", 1.0 → "1", 0.30000000000000004 → "0.3", -0.0 → "0". For parameters and speeds in
// captions, labels and file names.
std::string decimal_text(double value);

// The shortest text that reads back to exactly the same double (std::to_chars): 0.1 → "0.1",
// 1e-5 → "1e-05", 3.0 → "3"; non-finite values as "nan", "inf", "-inf". For error messages that quote a
// user's value.
std::string round_trip_text(double value);

// An integer with thousands separated by commas: 1442334 → "1,442,334", -1234 → "-1,234".
std::string digit_groups(long long value);

// A file size: below 1 kB in bytes ("512 B"), below 1 MB in whole kB ("12 kB"), else in MB with one
// decimal ("3.4 MB"); 1 kB = 1024 bytes.
std::string byte_size_text(std::size_t bytes);

}  // namespace whirl
