#include "bvhsim/opencl/opencl_runtime.h"

#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

#include "bvhsim/opencl/embedded_sources.h"

namespace bvhsim::opencl {
namespace {

size_t env_index(const char* name) {
    const char* value = std::getenv(name);
    return value ? static_cast<size_t>(std::strtoul(value, nullptr, 10)) : 0;
}

std::string_view embedded(const std::string& name) {
    for (const auto& source : embedded_sources())
        if (source.name == name) return source.text;
    throw OpenClError("no embedded kernel source named '" + name + "'");
}

void append_resolved(const std::string& name, std::set<std::string>& seen, std::string& out) {
    if (!seen.insert(name).second) return;  // every header has a guard; include it once
    static const std::regex include_line(R"(^\s*#\s*include\s*"([^"]+)\"\s*$)");
    std::istringstream lines{std::string(embedded(name))};
    std::string line;
    std::smatch match;
    while (std::getline(lines, line)) {
        if (std::regex_match(line, match, include_line)) {
            append_resolved(match[1].str(), seen, out);
        } else {
            out += line;
            out += '\n';
        }
    }
}

}  // namespace

void check(cl_int status, const char* call) {
    if (status != CL_SUCCESS)
        throw OpenClError(std::string(call) + " failed with OpenCL error " +
                          std::to_string(status));
}

std::string resolve_kernel_source(const std::string& kernel_file) {
    std::set<std::string> seen;
    std::string out;
    append_resolved(kernel_file, seen, out);
    return out;
}

std::optional<Runtime> Runtime::create(std::string* why_not) {
    auto refuse = [&](const std::string& reason) -> std::optional<Runtime> {
        if (why_not) *why_not = reason;
        return std::nullopt;
    };
    cl_uint platform_count = 0;
    if (clGetPlatformIDs(0, nullptr, &platform_count) != CL_SUCCESS || platform_count == 0)
        return refuse("no OpenCL platform (install pocl-opencl-icd: scripts/setup)");
    std::vector<cl_platform_id> platforms(platform_count);
    check(clGetPlatformIDs(platform_count, platforms.data(), nullptr), "clGetPlatformIDs");
    const size_t platform_index = env_index("BVHSIM_OPENCL_PLATFORM");
    if (platform_index >= platforms.size()) return refuse("BVHSIM_OPENCL_PLATFORM out of range");
    cl_uint device_count = 0;
    if (clGetDeviceIDs(platforms[platform_index], CL_DEVICE_TYPE_ALL, 0, nullptr, &device_count) !=
            CL_SUCCESS ||
        device_count == 0)
        return refuse("the OpenCL platform has no device");
    std::vector<cl_device_id> devices(device_count);
    check(clGetDeviceIDs(platforms[platform_index], CL_DEVICE_TYPE_ALL, device_count,
                         devices.data(), nullptr),
          "clGetDeviceIDs");
    const size_t device_index = env_index("BVHSIM_OPENCL_DEVICE");
    if (device_index >= devices.size()) return refuse("BVHSIM_OPENCL_DEVICE out of range");

    Runtime runtime;
    runtime.m_device = devices[device_index];
    cl_int status = CL_SUCCESS;
    runtime.m_context.reset(
        clCreateContext(nullptr, 1, &runtime.m_device, nullptr, nullptr, &status));
    check(status, "clCreateContext");
    runtime.m_queue.reset(
        clCreateCommandQueue(runtime.m_context.get(), runtime.m_device, 0, &status));
    check(status, "clCreateCommandQueue");
    return runtime;
}

Runtime& Runtime::shared() {
    static std::optional<Runtime> runtime = [] {
        std::string why_not;
        auto created = create(&why_not);
        if (!created) throw OpenClError("OpenCL backend unavailable: " + why_not);
        return created;
    }();
    return *runtime;
}

std::string Runtime::device_name() const {
    char name[256] = {};
    check(clGetDeviceInfo(m_device, CL_DEVICE_NAME, sizeof name - 1, name, nullptr),
          "clGetDeviceInfo");
    return name;
}

cl_program Runtime::program(const std::string& kernel_file) {
    auto found = m_programs.find(kernel_file);
    if (found != m_programs.end()) return found->second.get();
    const std::string source = resolve_kernel_source(kernel_file);
    const char* text = source.c_str();
    const size_t length = source.size();
    cl_int status = CL_SUCCESS;
    Program program(clCreateProgramWithSource(m_context.get(), 1, &text, &length, &status));
    check(status, "clCreateProgramWithSource");
    status = clBuildProgram(program.get(), 1, &m_device, kBuildOptions, nullptr, nullptr);
    if (status != CL_SUCCESS) {
        size_t log_size = 0;
        clGetProgramBuildInfo(program.get(), m_device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &log_size);
        std::string log(log_size, '\0');
        clGetProgramBuildInfo(program.get(), m_device, CL_PROGRAM_BUILD_LOG, log_size, log.data(),
                              nullptr);
        throw OpenClError("building " + kernel_file + " failed (error " + std::to_string(status) +
                          "):\n" + log);
    }
    return m_programs.emplace(kernel_file, std::move(program)).first->second.get();
}

Kernel Runtime::kernel(const std::string& kernel_file, const char* name) {
    cl_int status = CL_SUCCESS;
    Kernel kernel(clCreateKernel(program(kernel_file), name, &status));
    check(status, "clCreateKernel");
    return kernel;
}

Memory Runtime::buffer(cl_mem_flags flags, size_t bytes, const void* host) const {
    cl_int status = CL_SUCCESS;
    if (host) flags |= CL_MEM_COPY_HOST_PTR;
    Memory memory(clCreateBuffer(m_context.get(), flags, bytes ? bytes : 4, const_cast<void*>(host),
                                 &status));
    check(status, "clCreateBuffer");
    return memory;
}

Memory Runtime::host_buffer(cl_mem_flags flags, size_t bytes, const void* host) const {
    if (bytes == 0 || !host) return buffer(flags, 0);
    cl_int status = CL_SUCCESS;
    Memory memory(clCreateBuffer(m_context.get(), flags | CL_MEM_USE_HOST_PTR, bytes,
                                 const_cast<void*>(host), &status));
    check(status, "clCreateBuffer");
    return memory;
}

void Runtime::sync_to_host(cl_mem buffer, size_t bytes) const {
    if (bytes == 0) return;
    cl_int status = CL_SUCCESS;
    void* mapped = clEnqueueMapBuffer(m_queue.get(), buffer, CL_TRUE, CL_MAP_READ, 0, bytes, 0,
                                      nullptr, nullptr, &status);
    check(status, "clEnqueueMapBuffer");
    check(clEnqueueUnmapMemObject(m_queue.get(), buffer, mapped, 0, nullptr, nullptr),
          "clEnqueueUnmapMemObject");
    check(clFinish(m_queue.get()), "clFinish");
}

void Runtime::write(cl_mem buffer, size_t bytes, const void* data) const {
    check(clEnqueueWriteBuffer(m_queue.get(), buffer, CL_TRUE, 0, bytes, data, 0, nullptr, nullptr),
          "clEnqueueWriteBuffer");
}

void Runtime::read(cl_mem buffer, size_t bytes, void* data) const {
    check(clEnqueueReadBuffer(m_queue.get(), buffer, CL_TRUE, 0, bytes, data, 0, nullptr, nullptr),
          "clEnqueueReadBuffer");
}

void Runtime::run(cl_kernel kernel, size_t global_size) const {
    run(kernel, global_size, 0);
}

void Runtime::run(cl_kernel kernel, size_t global_size, size_t local_size) const {
    if (global_size == 0) return;
    check(clEnqueueNDRangeKernel(m_queue.get(), kernel, 1, nullptr, &global_size,
                                 local_size ? &local_size : nullptr, 0, nullptr, nullptr),
          "clEnqueueNDRangeKernel");
    check(clFinish(m_queue.get()), "clFinish");
}

bool Runtime::is_cpu() const {
    cl_device_type type = 0;
    check(clGetDeviceInfo(m_device, CL_DEVICE_TYPE, sizeof type, &type, nullptr),
          "clGetDeviceInfo");
    return (type & CL_DEVICE_TYPE_CPU) != 0;
}

cl_uint Runtime::compute_units() const {
    cl_uint units = 0;
    check(clGetDeviceInfo(m_device, CL_DEVICE_MAX_COMPUTE_UNITS, sizeof units, &units, nullptr),
          "clGetDeviceInfo");
    return units;
}

cl_ulong Runtime::global_cache_bytes() const {
    cl_ulong bytes = 0;
    check(clGetDeviceInfo(m_device, CL_DEVICE_GLOBAL_MEM_CACHE_SIZE, sizeof bytes, &bytes, nullptr),
          "clGetDeviceInfo");
    return bytes;
}

}  // namespace bvhsim::opencl
