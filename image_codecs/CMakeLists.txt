# image_codecs/: image files through OpenImageIO, in a module loaded on first use
# (image_codecs.h says why). Depends on no other bvhsim component.
add_library(bvhsim_openimageio MODULE src/openimageio_codecs.cpp)
# PUBLIC for the layering check, which places a library by its include root.
target_include_directories(bvhsim_openimageio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_openimageio PRIVATE PkgConfig::OpenImageIO)
# Where the loader looks: lib/bvhsim/ beside the executables' folders or above them.
set_target_properties(bvhsim_openimageio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/bvhsim)

add_library(bvhsim_image_codecs STATIC src/codec_loader.cpp)
target_include_directories(bvhsim_image_codecs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bvhsim_image_codecs PRIVATE ${CMAKE_DL_LIBS})
# Whatever links the loader gets the module built.
add_dependencies(bvhsim_image_codecs bvhsim_openimageio)
