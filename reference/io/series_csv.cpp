#include "io/series_csv.hpp"

#include <cmath>

#include "io/number_format.hpp"

namespace demsph::io {

SeriesWriter::SeriesWriter(const std::filesystem::path& file, std::vector<std::string> columns)
    : file_(file), columns_(std::move(columns)), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw OutputError(file.string() + ": cannot open for writing");
  out_ << "time";
  for (const std::string& c : columns_) out_ << ',' << c;
  out_ << '\n' << std::flush;
  if (!out_) throw OutputError(file.string() + ": write error");
}

void SeriesWriter::row(double time, std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw OutputError(file_.string() + ": internal: " + std::to_string(values.size()) + " values for " +
                      std::to_string(columns_.size()) + " columns");
  }
  if (!std::isfinite(time)) throw OutputError(file_.string() + ": time is not finite; refusing to write it");
  std::string line = formatNumber(time);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw OutputError(file_.string() + ": column " + columns_[i] + " at t = " + formatNumber(time) +
                        " s is not finite; refusing to write it");
    }
    line += ',';
    line += formatNumber(values[i]);
  }
  out_ << line << '\n' << std::flush;
  if (!out_) throw OutputError(file_.string() + ": write error");
  ++rows_;
}

}  // namespace demsph::io
