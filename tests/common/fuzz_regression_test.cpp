// Inputs the fuzzers (tests/fuzz, scripts/fuzz) found to crash, hang or
// allocate without bound, kept in tests/fuzz/regressions/: each must now be
// refused with an InputError, quickly and in little memory.
#include <filesystem>

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "common/image/image_io.h"
#include "common/scene/gltf_import.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"

namespace duo {
namespace {

std::filesystem::path regression(const char* name) { return std::filesystem::path(DUO_FUZZ_REGRESSIONS_DIR) / name; }

// Peak resident memory of this process so far, in MB.
long peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

// `f 1 2 1431655766`: 3 · 1431655765 + 2 wrapped in int to 1, which passed the
// bounds check, and the vertex was read 17 GB past the array.
TEST(FuzzRegression, ObjVertexIndexWhoseTripleOverflowsIntIsRefused) {
  EXPECT_THROW(load_obj(regression("obj-vertex-index-overflow.obj")), InputError);
}

// The same wrap for a normal index (`f 1//1 2//1 3//1431655766`).
TEST(FuzzRegression, ObjNormalIndexWhoseTripleOverflowsIntGetsAFlatNormal) {
  const TriangleMesh mesh = load_obj(regression("obj-normal-index-overflow.obj"));
  ASSERT_EQ(mesh.normals.size(), 3u);
  for (glm::vec3 n : mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

// The fuzzer's own input for the overflow above (UBSan: signed integer overflow).
TEST(FuzzRegression, ObjFuzzerInputWithHugeFaceIndexIsRefused) {
  EXPECT_THROW(load_obj(regression("obj-fuzzer-index-overflow.obj")), InputError);
}

// Twelve nodes each listing its child twice: the leaf was walked, and its mesh
// copied, 2^12 times (forty such nodes make a 1.2 KB file whose import never ends).
TEST(FuzzRegression, GltfNodeReachedTwiceIsRefused) {
  try {
    import_gltf(regression("gltf-child-listed-twice.gltf"));
    FAIL() << "a node listed twice as a child was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node reached twice"), std::string::npos) << e.what();
  }
}

// A POSITION accessor of 2^61 elements over a 36-byte buffer: the element
// vector was sized before the range check (std::length_error here, 12 GB for
// a count of 10^9).
TEST(FuzzRegression, GltfAccessorCountPastItsBufferIsRefusedBeforeAllocating) {
  EXPECT_THROW(import_gltf(regression("gltf-huge-accessor-count.gltf")), InputError);
}

// 2^62 + 1 elements: (count − 1) · 12 wrapped to 0 and passed the range check.
TEST(FuzzRegression, GltfAccessorCountWhoseByteSizeWrapsIsRefused) {
  EXPECT_THROW(import_gltf(regression("gltf-wrapping-accessor-count.gltf")), InputError);
}

// A KHR_lights_punctual light index of 3e30 (found by fuzz_gltf under
// UBSan): tinygltf's GetNumberAsInt cast it to int, undefined behaviour; an
// index that is no whole number in [0, 2^31) is now out of range.
TEST(FuzzRegression, GltfLightIndexPastIntIsRefused) {
  try {
    import_gltf(regression("gltf-light-index-1e30.gltf"));
    FAIL() << "a light index of 3e30 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("light out of range"), std::string::npos) << e.what();
  }
}

// A 902-byte EXR whose data window is 5778946 × 3 (found by fuzz_image):
// its 208 MB of floats were within the memory cap, but opening and reading it
// took 2.1 GB of RSS. Images wider or taller than kMaxImageSide are refused.
TEST(FuzzRegression, ExrWiderThanTheLargestImageSideIsRefused) {
  const long before = peak_rss_mb();
  try {
    read_image(regression("image-exr-5.8m-wide.exr"));
    FAIL() << "a 5778946-wide image was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("5778946x3 pixels, above the largest image side 16384"), std::string::npos)
        << e.what();
  }
  EXPECT_LT(peak_rss_mb() - before, 64) << "refused from the header";
}

// A 921-byte truncated EXR whose header makes OpenEXR's C++ reader (the
// default in OpenImageIO 2.4) allocate 2 GB while opening it. read_image opens
// EXR files with OpenEXR's core reader (OIIO attribute "openexr:core" = 1),
// which refuses it in 3 ms. The bound, 512 MB, is a quarter of what the
// default reader takes and far above what refusing a 921-byte file needs.
TEST(FuzzRegression, ExrWhoseHeaderAsksForGigabytesIsRefusedInLittleMemory) {
  const long before = peak_rss_mb();
  EXPECT_THROW(read_image(regression("image-exr-header-allocates-2gb.exr")), InputError);
  EXPECT_LT(peak_rss_mb() - before, 512);
}

// A 60,096,515 × 5 EXR header (4.8 GB of pixels, scripts/fuzz's out-of-memory):
// read_image checks the declared size against the memory cap before allocating.
TEST(FuzzRegression, ImageHeaderDeclaringGigabytesIsRefusedByTheMemoryCap) {
  ::setenv("DUO_MAX_MEMORY_MIB", "1024", 1);
  try {
    read_image(regression("image-header-declares-4gb.exr"));
    ADD_FAILURE() << "read without an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("DUO_MAX_MEMORY_MIB"), std::string::npos) << e.what();
  }
  ::unsetenv("DUO_MAX_MEMORY_MIB");
}

}  // namespace
}  // namespace duo
