#include "common/util/resource_limits.h"

#include <unistd.h>

#include <cstdlib>

#include "common/util/error.h"

namespace duo {
namespace {

// A positive integer from the environment, or `fallback`; a malformed value is an error.
std::uint64_t from_environment(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (!text || !*text) return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (*end != '\0' || v == 0) throw InputError(std::string(name) + "=" + text + ": expected a positive integer");
  return v;
}

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20); }

}  // namespace

std::uint64_t max_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  const std::uint64_t physical = pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : (8ull << 30);
  return from_environment("DUO_MAX_MEMORY_MIB", physical / 5 * 4 >> 20) << 20;
}

std::uint64_t max_triangles() { return from_environment("DUO_MAX_TRIANGLES", 100'000'000); }

void require_memory(const std::string& what, std::uint64_t bytes) {
  const std::uint64_t limit = max_memory_bytes();
  if (bytes > limit)
    throw InputError(what + " needs about " + mib(bytes) + " MiB, above the limit of " + mib(limit) +
                     " MiB (DUO_MAX_MEMORY_MIB)");
}

void require_triangles(const std::string& what, std::uint64_t triangles) {
  const std::uint64_t limit = max_triangles();
  if (triangles > limit)
    throw InputError(what + ": " + std::to_string(triangles) + " triangles, above the limit of " +
                     std::to_string(limit) + " (DUO_MAX_TRIANGLES)");
}

}  // namespace duo
