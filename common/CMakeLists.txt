add_library(common STATIC
  scene/camera.cpp
  scene/json_reader.cpp
  scene/scene_json.cpp
  scene/overrides.cpp
  scene/shapes.cpp
  shading/shading.cpp
  image/image.cpp
  image/image_io.cpp
  image/channels.cpp
  metrics/pixel_mask.cpp
  metrics/rmse.cpp
  metrics/comparison.cpp
  report/comparison_report.cpp
  util/atomic_file.cpp
)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common PUBLIC glm::glm nlohmann_json::nlohmann_json
                      PRIVATE OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader)
