# The renderers (issue 5): AO and path tracing as host wavefront loops over the traversal
# backends, images, heatmaps, error metrics and the render directory with its stats.json.
add_library(bvhsim_render STATIC
  image.cpp
  metrics.cpp
  heatmap.cpp
  ray_stats.cpp
  render_settings.cpp
  ray_tracer.cpp
  bsdf.cpp
  shading_point.cpp
  area_lights.cpp
  ao_renderer.cpp
  path_tracer.cpp
  flip_metric.cpp
  output_dir.cpp
  render_report.cpp
  reference_cache.cpp
  reference_report.cpp)
target_include_directories(bvhsim_render PUBLIC ${PROJECT_SOURCE_DIR}/traversal)
target_link_libraries(bvhsim_render
  PUBLIC bvhsim_traversal bvhsim_lod bvhsim_bvh bvhsim_scene bvhsim_timing nlohmann_json::nlohmann_json glm::glm
  PRIVATE PkgConfig::OpenImageIO)
# flip_metric.cpp finds scripts/flip_mean.py here unless BVHSIM_FLIP_SCRIPT says otherwise.
set_source_files_properties(flip_metric.cpp PROPERTIES
  COMPILE_DEFINITIONS BVHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
