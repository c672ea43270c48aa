// series.csv: one row per output time, a `time` column [s] then one column per monitor component (names
// from cases::monitorColumns, e.g. momentum_x). Numbers are the shortest text that reads back exactly. Each
// row is flushed, so a run that stops early leaves every row written so far.
#pragma once

#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace demsph::io {

class SeriesWriter {
 public:
  /// Create (truncate) `file` and write the header "time,<columns...>".
  SeriesWriter(const std::filesystem::path& file, std::vector<std::string> columns);

  /// One row: `time` [s] and one value per column. Throws OutputError for a wrong count or a non-finite
  /// value (nothing of the row is written then).
  void row(double time, std::span<const double> values);

  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::size_t rows_ = 0;
};

}  // namespace demsph::io
