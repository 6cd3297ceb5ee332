#include "render/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>

namespace continuum::render {

std::uint64_t allocatableBytes() {
  std::uint64_t available = std::numeric_limits<std::uint64_t>::max();
  if (std::ifstream meminfo("/proc/meminfo"); meminfo) {
    for (std::string key; meminfo >> key;) {
      std::uint64_t kb = 0;
      meminfo >> kb;
      if (key == "MemAvailable:") available = kb * 1024;
      meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
  }
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    std::uint64_t mapped = 0;  // Pages of address space in use (/proc/self/statm's first field).
    if (std::ifstream statm("/proc/self/statm"); statm) statm >> mapped;
    mapped *= static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
    available = std::min<std::uint64_t>(available, limit.rlim_cur > mapped ? limit.rlim_cur - mapped : 0);
  }
  return available;
}

bool addressSpaceLimited() {
  rlimit limit{};
  return ::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY;
}

std::string gigabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g GB", static_cast<double>(bytes) / 1e9);
  return text;
}

}  // namespace continuum::render
