#pragma once
// What the grid and volume readers check in a header before they allocate anything for the
// data it promises (private to src/io): axis sizes, the room the file has for the data, the
// memory budget, and spacing. Every check throws a one-line IoError naming the file.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <vector>
#include <string>

#include "cs/io/io_error.h"
#include "cs/io/read_policy.h"

namespace cs::io::limits {

// The most samples an axis may have: beyond, the header is taken for garbage.
inline constexpr long long kMaxAxisSamples = 100000;
// Deflate expands at most 1032:1; a little more for gzip's and zlib's own headers.
inline constexpr double kMaxInflateRatio = 1100;

// "512x512x400".
inline std::string dims_text(const std::vector<long long>& dims) {
  std::string s;
  for (const long long d : dims) s += (s.empty() ? "" : "x") + std::to_string(d);
  return s;
}

// The byte count the checks print: "1.2 MiB", exact below 1 KiB (a NaN, from a NaN in the
// file, as "a size that is not a number": casting it would be undefined).
inline std::string bytes_text(double bytes) {
  if (std::isnan(bytes)) return "a size that is not a number";
  return memory_size_text(static_cast<std::size_t>(std::min(std::max(bytes, 0.0), 1.8e19)));
}

// Throws unless `size` samples on axis `axis` (0-based) is 1..kMaxAxisSamples: "axis 1 has
// 200000 samples (at most 100000)".
inline void check_axis(const std::filesystem::path& file, int axis, long long size) {
  if (size < 1 || size > kMaxAxisSamples)
    throw IoError(file, "axis " + std::to_string(axis) + " has " + std::to_string(size) + " samples (" +
                            (size < 1 ? std::string("at least 1") : "at most " + std::to_string(kMaxAxisSamples)) + ")");
}

// Throws when the data a header claims (`claim`, e.g. "512x512x400 voxels of 2 bytes", and
// its size `bytes`) cannot fit in the `room` bytes the file has: "header claims 512x512x400
// voxels of 2 bytes (200.0 MiB); the file has room for 1.2 MiB". `prefix` goes before it
// (an existing message the tests know, such as "ends before its data does (truncated?): "),
// `where_has` says where the room is ("the file has", "the 3 data files have").
inline void check_room(const std::filesystem::path& file, const std::string& claim, double bytes, double room,
                       const std::string& prefix = "", const std::string& where_has = "the file has") {
  if (!(bytes <= room))
    throw IoError(file, prefix + "header claims " + claim + " (" + bytes_text(bytes) + "); " + where_has + " room for " +
                            bytes_text(room));
}

// Throws unless `spacing` is finite and positive: "spacing 0 on axis 2: must be positive".
inline void check_spacing(const std::filesystem::path& file, int axis, double spacing) {
  if (std::isfinite(spacing) && spacing > 0) return;
  char v[32];
  std::snprintf(v, sizeof v, "%g", spacing);
  throw IoError(file, std::string("spacing ") + v + " on axis " + std::to_string(axis) + ": must be " +
                          (std::isfinite(spacing) ? "positive" : "finite"));
}

// What a reader has allocated so far, checked against the policy's budget before each new
// allocation: check(what, bytes) throws "<what> needs <held + bytes>, over the memory budget".
class Budget {
 public:
  Budget(std::filesystem::path file, const ReadPolicy& policy) : file_(std::move(file)), policy_(policy) {}
  // Checks that `bytes` more fit beside what is held (and `transient` bytes more that are
  // freed again once the allocation is done); then holds `bytes`.
  void take(const std::string& what, double bytes, double transient = 0) {
    check_budget(file_, what, held_ + bytes + transient, policy_);
    held_ += bytes;
  }
  [[nodiscard]] double held() const { return held_; }

 private:
  std::filesystem::path file_;
  ReadPolicy policy_;
  double held_ = 0;
};

}  // namespace cs::io::limits
