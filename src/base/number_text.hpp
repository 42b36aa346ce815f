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
