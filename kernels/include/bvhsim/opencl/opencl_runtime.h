// A thin OpenCL 1.2 host layer: one platform and device, one context and queue, programs
// built once per process from the embedded kernel sources, RAII for every handle.
#pragma once

#include <CL/cl.h>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace bvhsim::opencl {

struct OpenClError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws OpenClError naming the call when `status` is not CL_SUCCESS.
void check(cl_int status, const char* call);

template <typename Handle, cl_int (*Release)(Handle)>
struct Releaser {
    void operator()(Handle handle) const {
        if (handle) Release(handle);
    }
};
using Context =
    std::unique_ptr<std::remove_pointer_t<cl_context>, Releaser<cl_context, clReleaseContext>>;
using Queue = std::unique_ptr<std::remove_pointer_t<cl_command_queue>,
                              Releaser<cl_command_queue, clReleaseCommandQueue>>;
using Program =
    std::unique_ptr<std::remove_pointer_t<cl_program>, Releaser<cl_program, clReleaseProgram>>;
using Kernel =
    std::unique_ptr<std::remove_pointer_t<cl_kernel>, Releaser<cl_kernel, clReleaseKernel>>;
using Memory = std::unique_ptr<std::remove_pointer_t<cl_mem>, Releaser<cl_mem, clReleaseMemObject>>;

class Runtime {
  public:
    // The first device of the first platform that has one (BVHSIM_OPENCL_PLATFORM and
    // BVHSIM_OPENCL_DEVICE, 0-based indices, choose others). Returns nullopt, with the reason
    // in `why_not`, where no OpenCL platform or device exists.
    static std::optional<Runtime> create(std::string* why_not = nullptr);

    // The shared process-wide runtime (created on first use); throws when none exists.
    static Runtime& shared();

    cl_context context() const { return m_context.get(); }
    cl_command_queue queue() const { return m_queue.get(); }
    cl_device_id device() const { return m_device; }
    std::string device_name() const;

    // Builds `kernel_file` (e.g. "isa_eval.cl") with the core's #includes resolved from the
    // embedded sources. Built once per runtime; a failed build throws with its log.
    cl_program program(const std::string& kernel_file);

    Kernel kernel(const std::string& kernel_file, const char* name);
    Memory buffer(cl_mem_flags flags, size_t bytes, const void* host = nullptr) const;
    // A buffer over the caller's `bytes` at `host` (CL_MEM_USE_HOST_PTR): a CPU device such as
    // PoCL's works in that memory itself, so nothing is copied or newly paged in; another
    // device may cache it, and sync_to_host() brings its writes back. `host` must stay valid
    // and untouched by the host until the buffer is released. No bytes: a 4-byte stand-in.
    Memory host_buffer(cl_mem_flags flags, size_t bytes, const void* host) const;
    // Makes the device's writes to a host_buffer() visible in its host memory (a blocking map
    // for reading and its unmap; on a CPU device that shares the memory, no copy).
    void sync_to_host(cl_mem buffer, size_t bytes) const;
    void write(cl_mem buffer, size_t bytes, const void* data) const;
    void read(cl_mem buffer, size_t bytes, void* data) const;
    void run(cl_kernel kernel, size_t global_size) const;
    // As run(), in work-groups of `local_size` items (0: the implementation chooses).
    void run(cl_kernel kernel, size_t global_size, size_t local_size) const;
    // Whether the device is a CPU (CL_DEVICE_TYPE_CPU), such as PoCL's.
    bool is_cpu() const;
    // CL_DEVICE_MAX_COMPUTE_UNITS (PoCL's CPU device: its worker threads).
    cl_uint compute_units() const;
    // CL_DEVICE_GLOBAL_MEM_CACHE_SIZE in bytes (0 when the device has none).
    cl_ulong global_cache_bytes() const;

  private:
    cl_device_id m_device = nullptr;
    Context m_context;
    Queue m_queue;
    std::map<std::string, Program> m_programs;
};

// The full source of `kernel_file` with every `#include "x"` replaced by the embedded file
// x (each file at most once), as the OpenCL compiler will see it.
std::string resolve_kernel_source(const std::string& kernel_file);

// The build options every kernel uses: OpenCL C 1.2, correctly rounded division and sqrt, no
// fast-math flags (so kernels round as the C++ core does).
inline constexpr const char* kBuildOptions = "-cl-std=CL1.2 -cl-fp32-correctly-rounded-divide-sqrt";

}  // namespace bvhsim::opencl
