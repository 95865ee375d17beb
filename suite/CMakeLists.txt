# The comparison suite (duorender suite): suite files expanded into a job
# manifest, the jobs run and recorded, the analysis and the report.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)  # Debian libxxhash-dev, used header-only (XXH_INLINE_ALL)

add_library(suite STATIC
  backend.cpp
  content_hash.cpp
  run_files.cpp
  scene_hash.cpp
  suite_file.cpp
  manifest.cpp
  record.cpp
  results_store.cpp
  job_runner.cpp
  suite_run.cpp
  slurm.cpp
  analysis.cpp
  suite_report.cpp
)
target_include_directories(suite PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XXHASH_INCLUDE_DIR})
target_compile_definitions(suite PRIVATE DUO_VERSION="${PROJECT_VERSION}")
target_link_libraries(suite PUBLIC common raster raytrace nlohmann_json::nlohmann_json)
