#include "cs/io/read_policy.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cs/io/io_error.h"

namespace cs::io {
namespace fs = std::filesystem;

std::size_t physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::size_t{4} << 30;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
}

std::size_t default_memory_budget() { return std::max(std::size_t{256} << 20, physical_memory() / 2); }

std::size_t parse_memory_size(const std::string& text) {
  const std::string accepted = "expected a size such as 4G, 512M, 64k or a number of bytes, got '" + text + "'";
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument(accepted);
  }
  std::string unit = text.substr(used);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b') && unit.size() > 1) unit.pop_back();  // "4GB", "4GiB"
  if (unit.size() == 2 && (unit[1] == 'i' || unit[1] == 'I')) unit.pop_back();
  double scale = 1;
  if (unit.empty()) scale = 1;
  else if (unit == "k" || unit == "K") scale = 1024.0;
  else if (unit == "m" || unit == "M") scale = 1024.0 * 1024;
  else if (unit == "g" || unit == "G") scale = 1024.0 * 1024 * 1024;
  else if (unit == "t" || unit == "T") scale = 1024.0 * 1024 * 1024 * 1024;
  else throw std::invalid_argument(accepted);
  const double bytes = value * scale;
  const double most = 1e6 * 1024.0 * 1024 * 1024 * 1024;  // 1000000T: far past any machine, within size_t
  if (!std::isfinite(bytes) || bytes < 1024 * 1024 || bytes > most)
    throw std::invalid_argument("must be between 1M and 1000000T, inclusive, got '" + text + "'");
  return static_cast<std::size_t>(bytes);
}

std::string memory_size_text(std::size_t bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024 && u < 6) {
    v /= 1024;
    ++u;
  }
  char s[48];
  if (u == 0) std::snprintf(s, sizeof s, "%zu bytes", bytes);
  else std::snprintf(s, sizeof s, "%.1f %s", v, units[u]);
  return s;
}

void check_budget(const fs::path& file, const std::string& what, double bytes, const ReadPolicy& policy) {
  if (!(bytes <= static_cast<double>(policy.memory_budget)))
    throw IoError(file, what + " needs " +
                            (bytes >= 0 ? memory_size_text(static_cast<std::size_t>(std::min(bytes, 1.8e19)))
                                        : std::string("a size that is not a number")) +
                            ", over the memory budget of " + memory_size_text(policy.memory_budget) +
                            " (--memory-budget)");
}

bool inside_folder(const fs::path& folder, const fs::path& path) {
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) return false;
  const fs::path target = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  // Component by component: /data/model is not inside /data/mod.
  auto b = base.begin(), t = target.begin();
  for (; b != base.end(); ++b, ++t) {
    if (b->empty()) continue;  // a trailing separator
    if (t == target.end() || *b != *t) return false;
  }
  return true;
}

std::string link_note(const fs::path& path) {
  std::error_code ec;
  const fs::path plain = fs::absolute(path, ec).lexically_normal();
  const fs::path resolved = fs::weakly_canonical(plain, ec);
  if (ec || resolved == plain) return "";
  return "it leads to " + resolved.string() + "; ";
}

fs::path resolve_reference(const fs::path& file, const std::string& reference, const std::string& what,
                           const ReadPolicy& policy) {
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const fs::path target = fs::path(reference).is_absolute() ? fs::path(reference) : folder / reference;
  if (!policy.allow_external_files && !inside_folder(folder, target)) {
    std::error_code ec;
    const fs::path shown = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    throw IoError(file, what + " '" + reference + "' is outside the model's folder " + shown.string() + " (" +
                            link_note(target) + "give --allow-external-files to read it)");
  }
  return target;
}

}  // namespace cs::io
