// codec_module.h: the one symbol the codec module exports and the loader looks up. Module and
// executables come from one build, so the interface is the C++ class itself; the versioned
// name keeps a stale module from a different interface from being used.
#pragma once

#include "bvhsim/image_codecs/image_codecs.h"

#define BVHSIM_IMAGE_CODECS_ENTRY bvhsim_image_codecs_v2
#define BVHSIM_IMAGE_CODECS_ENTRY_NAME "bvhsim_image_codecs_v2"

extern "C" const bvhsim::image_codecs::ImageCodecs* BVHSIM_IMAGE_CODECS_ENTRY();
