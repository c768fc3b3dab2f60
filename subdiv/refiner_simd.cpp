// Which build of the grid kernels runGrids uses (refiner_tables.h,
// GridKernel): the best the CPU runs, unless SQUASHPOSE_SIMD asks for a lower
// one, so that a user can rule a build out without a rebuild.
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "subdiv/refiner.h"
#include "subdiv/refiner_tables.h"

namespace squashpose::subdiv::detail {

namespace {

GridKernel bestThatRuns() {
  for (GridKernel k : {GridKernel::Avx512, GridKernel::Avx2})
    if (gridKernelRuns(k)) return k;
  return GridKernel::Baseline;
}

}  // namespace

GridKernelRequest readGridKernelRequest(const char* asked, GridKernel best) {
  std::string names;
  for (const GridKernelName& n : kGridKernelNames) {
    if (std::strcmp(asked, n.name) == 0) {
      if (n.kernel <= best) return {n.kernel, ""};
      return {best, std::string("SQUASHPOSE_SIMD=") + asked + ": this CPU does not run that build; using " +
                        gridKernelName(best)};
    }
    names += names.empty() ? n.name : std::string(", ") + n.name;
  }
  return {best, std::string("SQUASHPOSE_SIMD=") + asked + " names no kernel build (" + names + "); using " +
                    gridKernelName(best)};
}

namespace {

const GridKernelRequest& atStart() {
  static const GridKernelRequest r = [] {
    const GridKernel best = bestThatRuns();
    const char* asked = std::getenv("SQUASHPOSE_SIMD");
    return asked && *asked ? readGridKernelRequest(asked, best) : GridKernelRequest{best, ""};
  }();
  return r;
}

GridKernel chosenAtStart() { return atStart().kernel; }

std::atomic<GridKernel>& current() {
  static std::atomic<GridKernel> k{chosenAtStart()};
  return k;
}

}  // namespace

const char* gridKernelName(GridKernel k) {
  for (const GridKernelName& n : kGridKernelNames)
    if (n.kernel == k) return n.name;
  return "unknown";
}

bool gridKernelRuns(GridKernel k) {
  switch (k) {
    case GridKernel::Baseline:
      return true;
    case GridKernel::Avx2:
      return __builtin_cpu_supports("avx2") != 0;
    case GridKernel::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  }
  return false;
}

GridKernel gridKernel() { return current().load(std::memory_order_relaxed); }

void useGridKernel(GridKernel k) {
  if (!gridKernelRuns(k))
    throw std::invalid_argument(std::string("this CPU does not run the ") + gridKernelName(k) + " grid kernels");
  current().store(k, std::memory_order_relaxed);
}

}  // namespace squashpose::subdiv::detail

namespace squashpose::subdiv {

const char* kernelBuild() { return detail::gridKernelName(detail::gridKernel()); }

std::string kernelBuildRequestProblem() { return detail::atStart().problem; }

}  // namespace squashpose::subdiv
