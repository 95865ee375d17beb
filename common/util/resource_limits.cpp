#include "common/util/resource_limits.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>

#include "common/util/error.h"

namespace duo {
namespace {

// A positive integer up to `most` from the environment, or `fallback`; anything
// else is an error. Digits only: strtoull would read "-1" as 2^64 − 1.
std::uint64_t from_environment(const char* name, std::uint64_t fallback, std::uint64_t most) {
  const char* text = std::getenv(name);
  if (!text || !*text) return fallback;
  const std::string digits(text);
  errno = 0;
  const unsigned long long v = std::strtoull(text, nullptr, 10);
  if (digits.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE || v == 0 || v > most)
    throw InputError(std::string(name) + "=" + text + ": expected a positive integer up to " + std::to_string(most));
  return v;
}

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20); }

}  // namespace

std::uint64_t max_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  const std::uint64_t physical = pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : (8ull << 30);
  // In MiB, so at most 2^44: the shift to bytes must not overflow.
  return from_environment("DUO_MAX_MEMORY_MIB", physical / 5 * 4 >> 20, std::uint64_t(1) << 44) << 20;
}

std::uint64_t max_triangles() { return from_environment("DUO_MAX_TRIANGLES", 100'000'000, std::uint64_t(1) << 40); }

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
