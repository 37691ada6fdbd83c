#pragma once
/// @file
/// @brief A CSV file written row by row: whole rows only, flushed at least once per wall-clock
/// second, every failure (open, write, flush, close) reported; and the one number format of
/// every CSV file lumbricus writes (csv_number, CsvRow).

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <lumbricus/core/error.hpp>

namespace lumbricus {

/// @brief Most characters csv_number writes (a sign, 10 digits, a point, an exponent).
inline constexpr int csv_number_size = 24;

/// @brief The number format of every CSV file lumbricus writes: 10 significant digits (printf
/// `%.10g`, '.' decimal point whatever the locale), negative zero written as `0`, infinities as
/// `inf` / `-inf`, NaN as `nan`.
/// @param out at least csv_number_size characters; @param x the number
/// @return the characters written (no terminating zero counted)
inline int csv_number(char* out, double x) noexcept {
  if (std::isnan(x)) {
    std::memcpy(out, "nan", 3);
    return 3;
  }
  // %g in the C library ignores the locale's grouping but not its decimal point: the tools
  // never call setlocale, so the "C" locale's '.' holds.
  return std::snprintf(out, csv_number_size, "%.10g", x + 0.0);  // + 0.0: -0 -> 0
}

/// @brief One CSV row built in place (no allocation): numbers in the csv_number format and
/// text fields, separated by commas.
class CsvRow {
 public:
  /// @brief Most characters of a row.
  static constexpr std::size_t capacity = 2048;
  /// @brief Appends a number (csv_number). @throws invalid_parameter("row") past capacity
  CsvRow& number(double x) {
    char buf[csv_number_size + 1];
    const int n = csv_number(buf, x);
    return field(std::string_view(buf, static_cast<std::size_t>(n)));
  }
  /// @brief Appends n numbers. @throws invalid_parameter("row") past capacity
  CsvRow& numbers(const double* x, int n) {
    for (int i = 0; i < n; ++i) number(x[i]);
    return *this;
  }
  /// @brief Appends a text field as it is (no quoting: the library's fields are plain words).
  /// @throws invalid_parameter("row") past capacity
  CsvRow& text(std::string_view s) { return field(s); }
  /// @brief The row so far (without a newline).
  [[nodiscard]] std::string_view view() const noexcept { return {buf_, size_}; }
  /// @brief Empties the row.
  void clear() noexcept { size_ = 0; }

 private:
  CsvRow& field(std::string_view s) {
    const std::size_t need = s.size() + (size_ > 0 ? 1 : 0);
    if (size_ + need > capacity)
      throw invalid_parameter("row", "a CSV row is at most 2048 characters");
    if (size_ > 0) buf_[size_++] = ',';
    std::memcpy(buf_ + size_, s.data(), s.size());
    size_ += s.size();
    return *this;
  }
  char buf_[capacity];
  std::size_t size_ = 0;
};

/// @brief A text file of whole rows (CSV lines).
///
/// Rows are collected in a buffer of its own (allocated once, at construction) and handed to
/// the operating system whole: when the buffer is full, and at the first row after
/// `flush_interval` seconds of wall-clock time since the last hand-over (default 1 s). A killed
/// program therefore leaves a file of whole rows, missing at most the rows of the last
/// interval. Every failure is reported: opening by invalid_parameter (naming the parameter
/// given at construction), writing, flushing and closing by io_error (naming the file); call
/// close() to learn of a failure at the end (the destructor flushes but cannot report).
class CsvFile {
 public:
  /// @param path file name (created or truncated); @param header first line, without the
  /// newline (empty: none); @param parameter name reported when the file cannot be opened;
  /// @param flush_interval seconds of wall-clock time between hand-overs, > 0
  /// @throws invalid_parameter naming `parameter` when the file cannot be opened, or
  /// "flush_interval"; io_error when the header cannot be written
  explicit CsvFile(const std::string& path, std::string_view header = {},
                   std::string_view parameter = "path", double flush_interval = 1.0)
      : path_(path) {
    detail::require_positive(flush_interval, "flush_interval");
    interval_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(flush_interval));
    if (path.empty()) throw invalid_parameter(parameter, "needs a file name (got '')");
    file_ = std::fopen(path.c_str(), "w");
    if (!file_)
      throw invalid_parameter(
          parameter, "cannot open '" + path + "' for writing (" + std::strerror(errno) + ")");
    std::setvbuf(file_, nullptr, _IONBF, 0);  // the rows are buffered here, whole
    buffer_.reserve(capacity);
    last_ = std::chrono::steady_clock::now();
    if (!header.empty()) {
      append(header);
      flush();
    }
  }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  /// @brief Hands the buffered rows over and closes the file (errors cannot be reported here:
  /// call close()).
  ~CsvFile() {
    if (file_) {
      if (!failed_ && !buffer_.empty()) (void)std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
      std::fclose(file_);
    }
  }

  /// @brief Appends one row (`line` without the newline; a newline inside it is refused).
  /// @throws io_error when a hand-over fails; invalid_parameter("line") for a line break
  void row(std::string_view line) {
    if (line.find('\n') != std::string_view::npos)
      throw invalid_parameter("line", "must be one row (it contains a line break)");
    if (buffer_.size() + line.size() + 1 > capacity) flush();
    append(line);
    ++rows_;
    if (buffer_.size() >= capacity - 1024 || std::chrono::steady_clock::now() - last_ >= interval_)
      flush();
  }
  /// @brief Hands every buffered row to the operating system.
  /// @throws io_error naming the file when writing fails (e.g. the disk is full)
  void flush() {
    if (!file_) throw io_error(path_, "already closed");
    if (failed_) throw io_error(path_, "an earlier write failed");
    last_ = std::chrono::steady_clock::now();
    if (buffer_.empty()) return;
    const std::size_t n = std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    if (n != buffer_.size() || std::fflush(file_) != 0) {
      failed_ = true;
      throw io_error(path_, std::string("write failed (") + std::strerror(errno) + ")");
    }
    buffer_.clear();
  }
  /// @brief Flushes and closes the file. @throws io_error when either fails
  void close() {
    if (!file_) return;
    flush();
    std::FILE* f = file_;
    file_ = nullptr;
    if (std::fclose(f) != 0)
      throw io_error(path_, std::string("close failed (") + std::strerror(errno) + ")");
  }
  /// @brief Rows written (without the header).
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  /// @brief The file name.
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

  /// @brief Bytes buffered before a hand-over.
  static constexpr std::size_t capacity = 64 * 1024;

 private:
  void append(std::string_view line) {
    buffer_.insert(buffer_.end(), line.begin(), line.end());
    buffer_.push_back('\n');
  }

  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::chrono::steady_clock::duration interval_{};
  std::chrono::steady_clock::time_point last_{};
  std::size_t rows_ = 0;
  bool failed_ = false;
};

}  // namespace lumbricus
