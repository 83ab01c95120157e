#pragma once
// The bytes a reader's child process sends back (io::read_isolated): plain values and arrays
// in native layout, since the same program reads them. The reading side checks every length
// against what is left, so a short or garbled message is an IoError, not an over-read.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cs/io/io_error.h"

namespace cs::io::bytes {

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T>
void put_vector(std::string& out, const std::vector<T>& v) {
  put<std::uint64_t>(out, v.size());
  if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
inline void put_string(std::string& out, const std::string& s) {
  put<std::uint64_t>(out, s.size());
  out.append(s);
}

class Reader {
 public:
  Reader(const std::filesystem::path& file, const std::string& bytes) : file_(file), bytes_(bytes) {}
  template <class T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail();
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));  // (an empty vector's data() may be null)
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - at_) fail();
    return std::string(take(n), n);
  }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) fail();
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] void fail() const { throw IoError(file_, "the reader's process sent back malformed data"); }
  const std::filesystem::path& file_;
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace cs::io::bytes
