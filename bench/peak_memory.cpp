#include "bench/peak_memory.h"

#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace squashpose::bench {

std::uint64_t peakResidentBytes() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

std::vector<double> runSelf(const std::string& arguments) {
  static const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string command = "'" + self + "' " + arguments;
  FILE* child = ::popen(command.c_str(), "r");
  if (!child) throw std::runtime_error("cannot run " + command);
  std::vector<double> numbers;
  for (double x; std::fscanf(child, "%lf", &x) == 1;) numbers.push_back(x);
  if (::pclose(child) != 0 || numbers.empty()) throw std::runtime_error(command + " failed");
  return numbers;
}

}  // namespace squashpose::bench
