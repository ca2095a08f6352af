# Tests of image_codecs/: the module loaded on first use, its codecs, and a missing module.
bvhsim_add_test(image_codecs_test SOURCES image_codecs_test.cpp LIBS bvhsim_image_codecs)
