#include "common/render/supersampling.h"

#include <cmath>
#include <sstream>

#include "common/util/error.h"

namespace duo {

int read_supersampling(Settings& settings) {
  const double aa = settings.get<double>("aa", 1.0);
  if (!(aa >= 1.0 && aa <= 64.0) || aa != std::floor(aa)) {
    std::ostringstream message;
    message << "--set aa=" << aa << ": must be an integer from 1 to 64 (strata per pixel side)";
    throw InputError(message.str());
  }
  return int(aa);
}

}  // namespace duo
