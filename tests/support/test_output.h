#pragma once
// Images the test suites write for a person to look at: every channel kept, as
// EXR, in $DUO_TEST_OUTPUT when it is set.
#include <string>

#include "common/image/image.h"

namespace duo::test {

// Writes the image to $DUO_TEST_OUTPUT/<name>.exr when that variable is set.
void maybe_write(const Image& image, const std::string& name);

// When the running test has failed, writes the image to $DUO_TEST_OUTPUT (else
// GoogleTest's temporary folder) as <name>.exr and prints where. A write error
// is printed, not thrown: the failure it would hide is the one that matters.
void save_if_failed(const Image& image, const std::string& name);

}  // namespace duo::test
