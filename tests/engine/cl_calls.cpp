#include "cl_calls.hpp"

#include <dlfcn.h>

#include <mutex>

namespace ssao::testing {
namespace {

std::mutex mutex;
bool counting = false;
cl_command_queue expected_queue = nullptr;
ClCalls calls;

void count(cl_command_queue queue, int ClCalls::*field, size_t bytes = 0) {
  std::lock_guard<std::mutex> lock(mutex);
  if (!counting) return;
  if (field) ++(calls.*field);
  if (queue && queue != expected_queue) ++calls.other_queues;
  if (field == &ClCalls::host_writes && bytes > calls.largest_write) calls.largest_write = bytes;
}

// The loader's function of that name (the next definition after this program's).
template <typename F>
F loaderFunction(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}
#define FORWARD(name, ...)                                                          \
  static const auto real = ssao::testing::loaderFunction<decltype(&::name)>(#name); \
  return real(__VA_ARGS__)

}  // namespace

void startCounting(cl_command_queue queue) {
  std::lock_guard<std::mutex> lock(mutex);
  calls = ClCalls{};
  expected_queue = queue;
  counting = true;
}

ClCalls stopCounting() {
  std::lock_guard<std::mutex> lock(mutex);
  counting = false;
  return calls;
}

}  // namespace ssao::testing

using ssao::testing::ClCalls;
using ssao::testing::count;

extern "C" {

cl_int clEnqueueReadBuffer(cl_command_queue q, cl_mem b, cl_bool blocking, size_t offset,
                           size_t size, void* ptr, cl_uint n, const cl_event* wait,
                           cl_event* event) {
  count(q, &ClCalls::host_reads);
  if (blocking) count(q, &ClCalls::blocking);
  FORWARD(clEnqueueReadBuffer, q, b, blocking, offset, size, ptr, n, wait, event);
}

cl_int clEnqueueWriteBuffer(cl_command_queue q, cl_mem b, cl_bool blocking, size_t offset,
                            size_t size, const void* ptr, cl_uint n, const cl_event* wait,
                            cl_event* event) {
  count(q, &ClCalls::host_writes, size);
  if (blocking) count(q, &ClCalls::blocking);
  FORWARD(clEnqueueWriteBuffer, q, b, blocking, offset, size, ptr, n, wait, event);
}

cl_int clEnqueueReadBufferRect(cl_command_queue q, cl_mem b, cl_bool blocking,
                               const size_t* buffer_origin, const size_t* host_origin,
                               const size_t* region, size_t buffer_row_pitch,
                               size_t buffer_slice_pitch, size_t host_row_pitch,
                               size_t host_slice_pitch, void* ptr, cl_uint n, const cl_event* wait,
                               cl_event* event) {
  count(q, &ClCalls::host_reads);
  if (blocking) count(q, &ClCalls::blocking);
  FORWARD(clEnqueueReadBufferRect, q, b, blocking, buffer_origin, host_origin, region,
          buffer_row_pitch, buffer_slice_pitch, host_row_pitch, host_slice_pitch, ptr, n, wait,
          event);
}

cl_int clEnqueueWriteBufferRect(cl_command_queue q, cl_mem b, cl_bool blocking,
                                const size_t* buffer_origin, const size_t* host_origin,
                                const size_t* region, size_t buffer_row_pitch,
                                size_t buffer_slice_pitch, size_t host_row_pitch,
                                size_t host_slice_pitch, const void* ptr, cl_uint n,
                                const cl_event* wait, cl_event* event) {
  count(q, &ClCalls::host_writes, region[0] * region[1] * region[2]);
  if (blocking) count(q, &ClCalls::blocking);
  FORWARD(clEnqueueWriteBufferRect, q, b, blocking, buffer_origin, host_origin, region,
          buffer_row_pitch, buffer_slice_pitch, host_row_pitch, host_slice_pitch, ptr, n, wait,
          event);
}

void* clEnqueueMapBuffer(cl_command_queue q, cl_mem b, cl_bool blocking, cl_map_flags flags,
                         size_t offset, size_t size, cl_uint n, const cl_event* wait,
                         cl_event* event, cl_int* err) {
  count(q, &ClCalls::host_reads);
  if (blocking) count(q, &ClCalls::blocking);
  FORWARD(clEnqueueMapBuffer, q, b, blocking, flags, offset, size, n, wait, event, err);
}

cl_mem clCreateBuffer(cl_context context, cl_mem_flags flags, size_t size, void* host_ptr,
                      cl_int* err) {
  if (flags & (CL_MEM_COPY_HOST_PTR | CL_MEM_USE_HOST_PTR))
    count(nullptr, &ClCalls::host_writes, size);
  FORWARD(clCreateBuffer, context, flags, size, host_ptr, err);
}

cl_int clFinish(cl_command_queue q) {
  count(q, &ClCalls::blocking);
  FORWARD(clFinish, q);
}

cl_int clWaitForEvents(cl_uint n, const cl_event* events) {
  count(nullptr, &ClCalls::blocking);
  FORWARD(clWaitForEvents, n, events);
}

cl_int clEnqueueNDRangeKernel(cl_command_queue q, cl_kernel kernel, cl_uint dims,
                              const size_t* offset, const size_t* global, const size_t* local,
                              cl_uint n, const cl_event* wait, cl_event* event) {
  count(q, &ClCalls::kernels);
  FORWARD(clEnqueueNDRangeKernel, q, kernel, dims, offset, global, local, n, wait, event);
}

cl_command_queue clCreateCommandQueue(cl_context context, cl_device_id device,
                                      cl_command_queue_properties properties, cl_int* err) {
  count(nullptr, &ClCalls::other_queues);
  FORWARD(clCreateCommandQueue, context, device, properties, err);
}

}  // extern "C"
