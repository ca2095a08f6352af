# The renderers : AO and path tracing as host wavefront loops over the traversal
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
  reference_report.cpp
  script_locator.cpp)
target_include_directories(bvhsim_render PUBLIC ${PROJECT_SOURCE_DIR}/traversal)
target_link_libraries(bvhsim_render
  PUBLIC bvhsim_traversal bvhsim_lod bvhsim_bvh bvhsim_scene bvhsim_timing nlohmann_json::nlohmann_json glm::glm
  PRIVATE PkgConfig::OpenImageIO)
# The Python helpers the executables run, beside them in the build tree (script_locator.h).
foreach(script flip_mean.py plot_visits.py)
  configure_file(${PROJECT_SOURCE_DIR}/scripts/${script}
                 ${PROJECT_BINARY_DIR}/share/bvhsim/scripts/${script} COPYONLY)
endforeach()
