# Tests of host/: the host's properties as the run-time choices and the bench read them.
bvhsim_add_test(host_test SOURCES host_properties_test.cpp LIBS bvhsim_host)
