#include "base/memory_limit.h"

#include <unistd.h>

#include <atomic>
#include <optional>
#include <cmath>
#include <cstdio>
#include <limits>

#include "base/number_text.h"

namespace squashpose {
namespace {

std::atomic<std::uint64_t> g_limit{0};  // 0: the default

std::uint64_t physicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return std::uint64_t{8} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
}

struct Unit {
  std::string_view suffix;
  double factor;
};
// Longest suffixes first, so "MiB" is not read as "M" followed by junk.
constexpr Unit kUnits[] = {
    {"KiB", 1024.0},
    {"MiB", 1048576.0},
    {"GiB", 1073741824.0},
    {"TiB", 1099511627776.0},
    {"KB", 1e3},
    {"MB", 1e6},
    {"GB", 1e9},
    {"TB", 1e12},
    {"K", 1e3},
    {"M", 1e6},
    {"G", 1e9},
    {"T", 1e12},
    {"B", 1.0},
    {"", 1.0},
};

}  // namespace

std::uint64_t memoryLimit() {
  const std::uint64_t set = g_limit.load();
  return set != 0 ? set : physicalMemory();
}

void setMemoryLimit(std::uint64_t bytes) { g_limit.store(bytes); }

void checkMemoryEstimate(std::string_view what, std::uint64_t bytes) {
  const std::uint64_t limit = memoryLimit();
  if (bytes <= limit) return;
  throw MemoryLimitError(std::string(what) + " needs an estimated " + byteSizeText(bytes) +
                         " of memory, over the limit of " + byteSizeText(limit));
}

std::string byteSizeText(std::uint64_t bytes) {
  if (bytes < 1000) return std::to_string(bytes) + " bytes";
  static const char* kNames[] = {"kB", "MB", "GB", "TB", "PB", "EB"};
  double value = static_cast<double>(bytes) / 1000.0;
  int unit = 0;
  while (value >= 1000.0 && unit < 5) {
    value /= 1000.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, value < 10 ? "%.2f %s" : value < 100 ? "%.1f %s" : "%.0f %s", value, kNames[unit]);
  return text;
}

std::optional<std::uint64_t> parseByteSize(std::string_view text) {
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  for (const Unit& unit : kUnits) {
    if (!text.ends_with(unit.suffix)) continue;
    std::string_view number = text.substr(0, text.size() - unit.suffix.size());
    while (!number.empty() && number.back() == ' ') number.remove_suffix(1);
    const std::optional<double> value = parseDouble(number);
    if (!value) continue;
    const double bytes = std::floor(*value * unit.factor);  // NaN and inf fail the range test below
    if (!(bytes >= 1.0) || bytes > 9.2e18) return std::nullopt;
    return static_cast<std::uint64_t>(bytes);
  }
  return std::nullopt;
}

std::uint64_t saturatingMulAdd(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (a != 0 && b > kMax / a) return kMax;
  const std::uint64_t product = a * b;
  return product > kMax - c ? kMax : product + c;
}

}  // namespace squashpose
