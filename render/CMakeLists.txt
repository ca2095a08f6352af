# render/: the renderers: AO and path tracing as host wavefront loops over the traversal
# backends, images, heatmaps, error metrics and the render directory with its stats.json.
add_library(bvhsim_render STATIC
  src/image.cpp
  src/metrics.cpp
  src/heatmap.cpp
  src/ray_stats.cpp
  src/render_settings.cpp
  src/ray_tracer.cpp
  src/phase_clock.cpp
  src/bsdf.cpp
  src/shading_point.cpp
  src/area_lights.cpp
  src/punctual_lights.cpp
  src/environment.cpp
  src/ao_renderer.cpp
  src/path_tracer.cpp
  src/flip_metric.cpp
  src/output_dir.cpp
  src/render_images.cpp
  src/comparison_errors.cpp
  src/render_report.cpp
  src/reference_cache.cpp
  src/reference_report.cpp
  src/reference_render.cpp
  src/script_locator.cpp
  src/render_schema.cpp
  src/render_fields.cpp
  src/render_session.cpp
  src/comparison_plan.cpp
  src/comparison_run.cpp
  src/frame_render.cpp
  src/tile_timing.cpp)
target_include_directories(bvhsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_render
  PUBLIC bvhsim_traversal bvhsim_lod bvhsim_bvh bvhsim_scene bvhsim_timing nlohmann_json::nlohmann_json glm::glm
  PRIVATE bvhsim_image_codecs)
# The Python helpers the executables run, beside them in the build tree (script_locator.h),
# with the modules they import.
foreach(script flip_mean.py plot_visits.py atomic_output.py script_cli.py)
  configure_file(${PROJECT_SOURCE_DIR}/scripts/${script}
                 ${PROJECT_BINARY_DIR}/share/bvhsim/scripts/${script} COPYONLY)
endforeach()
