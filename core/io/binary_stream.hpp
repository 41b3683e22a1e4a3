#pragma once
/** @file
 * @brief ByteWriter / ByteReader: the payload of a checkpoint, as raw
 *  native-endian bytes (a checkpoint is read back by the same build).
 *
 * Both are also archives: the same calls (`value`, `as<Stored>`, `vector`,
 * `string`, `pod`, `count`) write with a writer and read with a reader, so
 * that a type lists its state once, in one `serialize(self, archive)` used
 * by save and load; `Archive::reading` tells the reader's checks apart.
 */
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "core/common/errors.hpp"

namespace dem {

/** @brief Appends values to a byte string. */
class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      const char* b = reinterpret_cast<const char*>(&v);
      buf_.append(b, sizeof(T));
    } else {  // an Eigen fixed-size vector
      for (Eigen::Index k = 0; k < v.size(); ++k) put(v[k]);
    }
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    for (const T& x : v) put(x);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    buf_.append(s);
  }
  /** @brief Raw bytes of a trivially copyable struct. */
  template <class T>
  void put_pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  const std::string& bytes() const { return buf_; }

  // The archive interface (see the file comment).
  static constexpr bool reading = false;
  template <class T>
  void value(const T& v) { put(v); }
  /// `v` stored as a `Stored` (an enum as int, a long as int64).
  template <class Stored, class T>
  void as(const T& v) { put<Stored>(static_cast<Stored>(v)); }
  template <class T>
  void vector(const std::vector<T>& v) { put_vector(v); }
  void string(const std::string& s) { put_string(s); }
  template <class T>
  void pod(const T& v) { put_pod(v); }
  /// Writes the count `n` of what follows and returns it.
  std::size_t count(std::size_t n, std::size_t /*bytes_each*/) {
    put<std::uint64_t>(n);
    return n;
  }

 private:
  std::string buf_;
};

/** @brief Reads values back in the order they were written.
 *  @throws InputError when the payload ends early (a truncated checkpoint). */
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string what) : buf_(bytes), what_(std::move(what)) {}

  template <class T>
  T get() {
    T v{};
    get_into(v);
    return v;
  }
  template <class T>
  void get_into(T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      need(sizeof(T));
      std::memcpy(&v, buf_.data() + pos_, sizeof(T));
      pos_ += sizeof(T);
    } else {
      for (Eigen::Index k = 0; k < v.size(); ++k) get_into(v[k]);
    }
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    v.resize(get_count(sizeof(T)));
    for (T& x : v) get_into(x);
  }
  /** @brief A count of elements of at least `bytes_each` bytes that follow:
   *  more than the bytes left can hold is corrupt (checked before anything
   *  is allocated for them). */
  std::size_t get_count(std::size_t bytes_each) {
    const auto n = get<std::uint64_t>();
    if (n > (buf_.size() - pos_) / std::max<std::size_t>(1, bytes_each)) fail();
    return static_cast<std::size_t>(n);
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = buf_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  void get_pod(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
  }
  /** @brief The first `n` bytes of `v` (an older layout of a struct that
   *  grew at its end); the rest of `v` is left as it was. */
  template <class T>
  void get_pod_prefix(T& v, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (n > sizeof(T)) fail();
    need(n);
    std::memcpy(&v, buf_.data() + pos_, n);
    pos_ += n;
  }
  bool at_end() const { return pos_ == buf_.size(); }

  // The archive interface (see the file comment).
  static constexpr bool reading = true;
  template <class T>
  void value(T& v) { get_into(v); }
  template <class Stored, class T>
  void as(T& v) { v = static_cast<T>(get<Stored>()); }
  template <class T>
  void vector(std::vector<T>& v) { get_vector(v); }
  void string(std::string& s) { s = get_string(); }
  template <class T>
  void pod(T& v) { get_pod(v); }
  /// Reads a count of what follows (get_count); `n` is the writer's.
  std::size_t count(std::size_t /*n*/, std::size_t bytes_each) { return get_count(bytes_each); }

 private:
  void need(std::size_t n) const {
    if (n > buf_.size() - pos_) fail();
  }
  [[noreturn]] void fail() const { throw InputError(what_ + ": the checkpoint data end early (corrupt)"); }
  const std::string& buf_;
  std::string what_;
  std::size_t pos_ = 0;
};

}  // namespace dem
