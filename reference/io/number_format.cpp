#include "io/number_format.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace demsph::io {

namespace {

template <class T>
std::string shortest(T x) {
  if (!std::isfinite(x)) throw OutputError("internal: formatNumber of a non-finite value");
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  if (ec != std::errc()) throw OutputError("internal: cannot format a number");
  return std::string(buffer, end);
}

}  // namespace

std::string formatNumber(double x) {
  return shortest(x);
}

std::string formatNumber(float x) {
  return shortest(x);
}

std::string formatNumber(double x, int significantDigits) {
  std::ostringstream out;
  out.precision(significantDigits);
  out << x;
  return out.str();
}

}  // namespace demsph::io
