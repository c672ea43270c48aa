// Numbers as text, the one place they are formatted. For the output files: the shortest decimal that reads
// back to the same value (std::to_chars), so a file written twice from the same state is the same byte for
// byte, and a reader recovers every bit. For messages: a given number of significant digits (enough to show
// what is wrong).
#pragma once

#include <stdexcept>
#include <string>

namespace demsph::io {

/// A file could not be written, or a value to write is not finite (nothing non-finite is ever written).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Shortest round-trip text of x (e.g. "0.1", "1e-06", "1130"); x must be finite.
std::string formatNumber(double x);
/// Shortest text that reads back to the same float.
std::string formatNumber(float x);
/// x to `significantDigits` significant digits as printf's %g writes it (e.g. "10.5263", "1e-05", "inf"), for
/// messages; any x, finite or not.
std::string formatNumber(double x, int significantDigits);

}  // namespace demsph::io
