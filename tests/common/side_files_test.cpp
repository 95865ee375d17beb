// Files a scene names and the loaders open (an OBJ and its mtllib, a glTF's
// buffers and images) are read only when they are regular files whose size
// fits DUO_MAX_MEMORY_MIB, and images are never decoded. A FIFO used to block
// the loader for ever; the tests below unblock it themselves and fail instead.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "common/scene/gltf_import.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "tests/common/scoped_env.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Runs `load` on a thread of its own and returns its InputError's message ("" when it returns).
// A loader that opens `fifo` blocks there, as no one writes to it: after 5 s the write end is
// opened and closed again and again, so the loader reads an empty file, returns, and the test
// fails (nullopt) instead of hanging.
std::optional<std::string> run_unblocking(const fs::path& fifo, std::function<void()> load) {
  auto outcome = std::make_shared<std::promise<std::string>>();
  std::future<std::string> result = outcome->get_future();
  std::thread([outcome, load] {
    try {
      load();
      outcome->set_value("");
    } catch (const std::exception& e) {
      outcome->set_value(e.what());
    }
  }).detach();
  if (result.wait_for(5s) == std::future_status::ready) return result.get();
  for (int i = 0; i < 100 && result.wait_for(50ms) != std::future_status::ready; ++i)
    if (const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC); fd >= 0) ::close(fd);
  return std::nullopt;
}

void make_fifo(const fs::path& path) { ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << path; }

// One triangle at (0,0,0) (1,0,0) (0,1,0) whose buffer is `buffer_uri` (declared `byte_length`
// bytes long) and whose `images` member is `images`; "tri.bin" is written beside it.
fs::path write_triangle_gltf(const fs::path& dir, const std::string& buffer_uri, std::uint64_t byte_length = 36,
                             const std::string& images = "[]") {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::ofstream(dir / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof positions);
  const fs::path path = dir / "tri.gltf";
  std::ofstream(path) << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"uri": ")" << buffer_uri << R"(", "byteLength": )" << byte_length << R"(}],
    "images": )" << images << "}";
  return path;
}

void expect_mentions(const std::string& what, std::initializer_list<const char*> words) {
  for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << "no '" << w << "' in: " << what;
}

class SideFiles : public test::TempDirTest {};

// tinyobjloader followed `mtllib` to any file and blocked on a FIFO; the
// materials were never used, so mtllib is no longer followed.
TEST_F(SideFiles, ObjMtllibThatIsAFifoIsNotOpened) {
  make_fifo(dir / "pipe.mtl");
  const fs::path obj = dir / "tri.obj";
  std::ofstream(obj) << "mtllib pipe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  std::size_t triangles = 0;
  const auto what = run_unblocking(dir / "pipe.mtl", [obj, &triangles] { triangles = load_obj(obj).triangles.size(); });
  ASSERT_TRUE(what) << "load_obj blocked on the mtllib FIFO";
  EXPECT_EQ(*what, "");
  EXPECT_EQ(triangles, 1u);
}

// When the OBJ's own materials are read (a `mesh` shape without `material`),
// the mtllib is read as a regular file: a FIFO is refused, naming it.
TEST_F(SideFiles, ObjMtllibReadForItsMaterialsMustBeARegularFile) {
  make_fifo(dir / "pipe.mtl");
  const fs::path obj = dir / "tri.obj";
  std::ofstream(obj) << "mtllib pipe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  const auto what = run_unblocking(dir / "pipe.mtl", [obj] { import_obj(obj, true); });
  ASSERT_TRUE(what) << "import_obj blocked on the mtllib FIFO";
  expect_mentions(*what, {"tri.obj", "pipe.mtl", "FIFO"});
}

TEST_F(SideFiles, GltfBufferThatIsAFifoIsRefusedNamingIt) {
  make_fifo(dir / "pipe.bin");
  const fs::path gltf = write_triangle_gltf(dir, "pipe.bin");
  const auto what = run_unblocking(dir / "pipe.bin", [gltf] { import_gltf(gltf); });
  ASSERT_TRUE(what) << "import_gltf blocked on the buffer FIFO";
  expect_mentions(*what, {"pipe.bin", "FIFO"});
}

TEST_F(SideFiles, GltfImageThatIsAFifoIsRefusedNamingIt) {
  make_fifo(dir / "pipe.png");
  const fs::path gltf = write_triangle_gltf(dir, "tri.bin", 36, R"([{"uri": "pipe.png"}])");
  const auto what = run_unblocking(dir / "pipe.png", [gltf] { import_gltf(gltf); });
  ASSERT_TRUE(what) << "import_gltf blocked on the image FIFO";
  expect_mentions(*what, {"pipe.png", "FIFO"});
}

// A 256 MiB buffer (sparse: no disk) under a 16 MiB cap is refused before it
// is read; tinygltf read it whole.
TEST_F(SideFiles, GltfBufferPastTheMemoryCapIsRefusedBeforeReading) {
  const fs::path gltf = write_triangle_gltf(dir, "big.bin", std::uint64_t(256) << 20);
  std::ofstream(dir / "big.bin").close();
  ASSERT_EQ(::truncate((dir / "big.bin").c_str(), off_t(256) << 20), 0);
  const test::ScopedEnv cap("DUO_MAX_MEMORY_MIB", "16");
  try {
    import_gltf(gltf);
    FAIL() << "a 256 MiB buffer was read under a 16 MiB cap";
  } catch (const InputError& e) {
    expect_mentions(e.what(), {"big.bin", "DUO_MAX_MEMORY_MIB"});
  }
}

TEST_F(SideFiles, ObjPastTheMemoryCapIsRefusedBeforeReading) {
  std::ofstream(dir / "big.obj").close();
  ASSERT_EQ(::truncate((dir / "big.obj").c_str(), off_t(256) << 20), 0);
  const test::ScopedEnv cap("DUO_MAX_MEMORY_MIB", "16");
  try {
    load_obj(dir / "big.obj");
    FAIL() << "a 256 MiB OBJ was read under a 16 MiB cap";
  } catch (const InputError& e) {
    expect_mentions(e.what(), {"big.obj", "DUO_MAX_MEMORY_MIB"});
  }
}

// Textures are not used, so image bytes are not decoded: an image that is no
// image at all loads (stb_image refused it, and the whole file with it), and
// an 8192² PNG costs no 256 MiB of pixels.
TEST_F(SideFiles, GltfImagesAreNotDecoded) {
  std::ofstream(dir / "texture.png") << "not a PNG";
  const fs::path gltf = write_triangle_gltf(dir, "tri.bin", 36, R"([{"uri": "texture.png"}])");
  try {
    EXPECT_EQ(import_gltf(gltf).meshes.at(0).triangles.size(), 1u);
  } catch (const InputError& e) {
    FAIL() << e.what();
  }
}

}  // namespace
}  // namespace duo
