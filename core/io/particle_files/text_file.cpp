#include "core/io/particle_files/text_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/common/errors.hpp"
#include "core/io/file_kind.hpp"

namespace dem {

namespace {

/// Inflates a gzip file (several members allowed); a stream cut short or
/// corrupt is bad input, named as such.
std::string inflate_gzip(const std::string& path, std::string_view compressed) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw IoError(path + ": zlib could not start");
  std::string out;
  out.reserve(compressed.size() * 4);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  zs.avail_in = static_cast<uInt>(compressed.size());
  char buffer[1 << 16];
  int rc = Z_OK;
  while (true) {
    zs.next_out = reinterpret_cast<Bytef*>(buffer);
    zs.avail_out = sizeof buffer;
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      inflateReset(&zs);  // a further gzip member
      continue;
    }
    if (rc != Z_OK) break;
    if (zs.avail_in == 0 && zs.avail_out != 0) {
      rc = Z_BUF_ERROR;  // input ended inside a member
      break;
    }
  }
  const std::string why = zs.msg ? zs.msg : "";
  inflateEnd(&zs);
  if (rc == Z_STREAM_END) return out;
  if (rc == Z_BUF_ERROR)
    throw InputError(path + ": the gzip stream is cut short (the file ends inside it, after " +
                     std::to_string(out.size()) + " bytes of text)");
  throw InputError(path + ": corrupt gzip data" + (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace

TextFile::TextFile(std::string path) : path_(std::move(path)) {
  require_regular_input(path_);
  const int fd = ::open(path_.c_str(), O_RDONLY);
  if (fd < 0) throw IoError(path_ + ": cannot open the file: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw IoError(path_ + ": not a regular file");
  }
  map_size_ = static_cast<std::size_t>(st.st_size);
  if (map_size_ > 0) {
    map_ = ::mmap(nullptr, map_size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (map_ == MAP_FAILED) {
      map_ = nullptr;
      ::close(fd);
      throw IoError(path_ + ": cannot read the file: " + std::strerror(errno));
    }
  }
  ::close(fd);
  const std::string_view raw(static_cast<const char*>(map_), map_size_);
  if (raw.size() >= 2 && static_cast<unsigned char>(raw[0]) == 0x1f && static_cast<unsigned char>(raw[1]) == 0x8b) {
    compressed_ = true;
    inflated_ = inflate_gzip(path_, raw);
    text_ = inflated_;
  } else {
    text_ = raw;
  }
  check_encoding();
}

void TextFile::check_encoding() {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text_[i]); };
  if (text_.size() >= 2 && ((byte(0) == 0xff && byte(1) == 0xfe) || (byte(0) == 0xfe && byte(1) == 0xff)))
    throw InputError(path_ + ": UTF-16 text (its byte-order mark): save the file as UTF-8 or ASCII");
  // UTF-16 without a mark: every other byte of ASCII text is 0.
  if (text_.size() >= 8) {
    std::size_t zeros_odd = 0, zeros_even = 0;
    const std::size_t n = std::min<std::size_t>(text_.size(), 256) & ~std::size_t{1};
    for (std::size_t i = 0; i < n; i += 2) zeros_even += byte(i) == 0, zeros_odd += byte(i + 1) == 0;
    if (std::max(zeros_odd, zeros_even) * 4 >= n * 3 / 2 && std::min(zeros_odd, zeros_even) == 0)
      throw InputError(path_ + ": UTF-16 text (every other byte 0): save the file as UTF-8 or ASCII");
  }
  // The UTF-8 byte-order mark is no part of the first name or number.
  if (text_.size() >= 3 && byte(0) == 0xef && byte(1) == 0xbb && byte(2) == 0xbf) text_.remove_prefix(3);
  // Line ends of CR alone (classic Mac OS) would make the whole file one line.
  const std::string_view head = text_.substr(0, 1 << 16);
  if (head.find('\n') == std::string_view::npos && head.find('\r') != std::string_view::npos &&
      head.find('\r') + 1 < head.size())
    throw InputError(path_ + ": its lines end in CR alone (classic Mac OS line ends), which read as one line: "
                     "convert them to LF (or CR LF)");
}

TextFile::~TextFile() {
  if (map_) ::munmap(map_, map_size_);
}

bool TextFile::next_line(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const char* begin = text_.data() + pos_;
  const void* nl = std::memchr(begin, '\n', text_.size() - pos_);
  const std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin)
                             : text_.size() - pos_;
  line = std::string_view(begin, len);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ += len + (nl ? 1 : 0);
  ++line_no_;
  return true;
}

std::size_t TextFile::skip_lines(std::size_t n) {
  std::size_t done = 0;
  while (done < n && pos_ < text_.size()) {
    const void* nl = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
    pos_ = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data()) + 1 : text_.size();
    ++line_no_;
    ++done;
  }
  return done;
}

void TextFile::fail_at(std::size_t line, const std::string& what) const {
  throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
}

bool looks_binary(std::string_view data) {
  const std::size_t n = std::min<std::size_t>(data.size(), 4096);
  std::size_t control = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0) return true;
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
  }
  return control * 20 > n;  // over 5 % control bytes
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

void split_fields(std::string_view line, char sep, std::vector<std::string_view>& fields) {
  fields.clear();
  if (sep != ' ') {
    std::size_t start = 0;
    while (true) {
      const auto pos = line.find(sep, start);
      fields.push_back(trim(line.substr(start, pos - start)));
      if (pos == std::string_view::npos) break;
      start = pos + 1;
    }
    return;
  }
  const char* p = line.data();
  const char* end = p + line.size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (p == end) break;
    const char* q = p;
    while (q < end && *q != ' ' && *q != '\t' && *q != '\r') ++q;
    fields.emplace_back(p, static_cast<std::size_t>(q - p));
    p = q;
  }
}

bool parse_double(std::string_view field, double& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  return ec == std::errc() && ptr == field.data() + field.size();
}

bool parse_integer(std::string_view field, long long& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  return ec == std::errc() && ptr == field.data() + field.size();
}

double number_or_fail(const TextFile& file, std::string_view field, std::string_view column) {
  double v = 0.0;
  if (!parse_double(field, v))
    file.fail("column '" + std::string(column) + "': '" + std::string(field) + "' is not a number");
  if (!std::isfinite(v))
    file.fail("column '" + std::string(column) + "': '" + std::string(field) + "' is not finite");
  return v;
}

long long integer_or_fail(const TextFile& file, std::string_view field, std::string_view column) {
  long long v = 0;
  if (!parse_integer(field, v))
    file.fail("column '" + std::string(column) + "': '" + std::string(field) + "' is not an integer");
  return v;
}

}  // namespace dem
