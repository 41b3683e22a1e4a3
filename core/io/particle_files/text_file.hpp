#pragma once
/** @file
 * @brief TextFile: a whole text file in memory (gzip-compressed files are
 *  inflated with zlib), read line by line with line numbers, and the number
 *  parsing (std::from_chars) and error messages (`file:line: what`) that
 *  every text reader of particle files shares.
 */
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dem {

/** @brief The contents of a text file and a cursor over its lines. A plain
 *  file is mapped into memory (pages read ahead), a gzip file inflated. */
class TextFile {
 public:
  /** @brief Reads `path` whole; a gzip file (magic bytes 1f 8b) is inflated.
   *  @throws IoError when it cannot be read; InputError for a gzip stream
   *  that is cut short or corrupt. */
  explicit TextFile(std::string path);
  ~TextFile();
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

  const std::string& path() const { return path_; }
  std::string_view text() const { return text_; }
  bool compressed() const { return compressed_; }

  /** @brief The next line (without its end-of-line characters); false at
   *  the end. */
  bool next_line(std::string_view& line);
  /// The 1-based number of the line last returned by next_line.
  std::size_t line_number() const { return line_no_; }
  /** @brief Skips `n` lines; returns how many there were. */
  std::size_t skip_lines(std::size_t n);
  /// Byte offset of the next line; with seek(), to come back to a line.
  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset, std::size_t line_number) {
    pos_ = offset;
    line_no_ = line_number;
  }

  /** @brief Throws InputError `path:line: what` for the line last read. */
  [[noreturn]] void fail(const std::string& what) const { fail_at(line_no_, what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const;

 private:
  /** Refuses UTF-16 text and line ends of CR alone (InputError naming
   *  them); skips a UTF-8 byte-order mark. */
  void check_encoding();
  std::string path_;
  std::string inflated_;          ///< the text of a gzip file
  void* map_ = nullptr;           ///< a plain file, mapped (read-only)
  std::size_t map_size_ = 0;
  std::string_view text_;
  bool compressed_ = false;
  std::size_t pos_ = 0;
  std::size_t line_no_ = 0;
};

/** @brief Whether `data` looks like a binary file (NUL or many control
 *  bytes in its first kilobytes). */
bool looks_binary(std::string_view data);

/// Blanks and tabs (and a carriage return) around a field removed.
std::string_view trim(std::string_view s);

/** @brief Splits a line at blanks and tabs (`sep` = ' ') or at `sep`,
 *  trimming each field, into `fields` (cleared first). */
void split_fields(std::string_view line, char sep, std::vector<std::string_view>& fields);

/** @brief Parses a finite floating-point number (a leading '+' allowed).
 *  @return false if `field` is not one. */
bool parse_double(std::string_view field, double& value);
/** @brief Parses an integer (a leading '+' allowed). @return false if not one. */
bool parse_integer(std::string_view field, long long& value);

/** @brief A number of column `column` on the current line of `file`, or
 *  InputError `path:line: column 'c': 'abc' is not a number` (or `is not
 *  finite` for NaN and infinities). */
double number_or_fail(const TextFile& file, std::string_view field, std::string_view column);
long long integer_or_fail(const TextFile& file, std::string_view field, std::string_view column);

}  // namespace dem
