# The components and what each may use (docs/architecture.md §2). One line per layer:
#   bvhsim_layer(NAME DIRS <folders> ROOTS <include roots> USES <layers below it>)
# DIRS hold the layer's files; ROOTS are the include roots its public headers are spelled
# from; USES are the layers it may include and link (their own USES come with them). A layer
# not listed in any USES is a leaf. tests/, bench/ and fuzz/ sit above every layer.
bvhsim_layer(stats DIRS stats ROOTS stats/include)
bvhsim_layer(host DIRS host ROOTS host/include)
bvhsim_layer(isa_core DIRS isa_model/core ROOTS isa_model/core)
bvhsim_layer(isa DIRS isa_model ROOTS isa_model/include USES isa_core)
bvhsim_layer(timing DIRS isa_model/timing ROOTS isa_model/timing/include USES isa_core stats)
bvhsim_layer(traversal_core DIRS traversal/core ROOTS traversal/core USES isa_core)
bvhsim_layer(kernels DIRS kernels ROOTS kernels/include kernels USES isa_core traversal_core)
bvhsim_layer(image_codecs DIRS image_codecs ROOTS image_codecs/include)
bvhsim_layer(scene DIRS scene ROOTS scene/include USES image_codecs)
bvhsim_layer(bvh DIRS bvh ROOTS bvh/include USES scene isa_core host)
bvhsim_layer(traversal DIRS traversal ROOTS traversal/include
             USES traversal_core isa kernels bvh timing)
bvhsim_layer(visits DIRS visits ROOTS visits/include USES render traces)
bvhsim_layer(render DIRS render ROOTS render/include USES traversal)
bvhsim_layer(traces DIRS traces ROOTS traces/include USES traversal)
bvhsim_layer(study DIRS study ROOTS study/include USES render)
bvhsim_layer(tools DIRS tools ROOTS tools USES render traces visits study)
