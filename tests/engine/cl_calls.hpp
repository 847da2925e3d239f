#pragma once
// Counts the OpenCL calls that move data through the host or wait, made by this process while
// counting is on. The library is linked statically into the test program, so its calls into
// these functions resolve to the definitions in cl_calls.cpp, which count and forward to the
// ICD loader's.
#include <CL/cl.h>

namespace ssao::testing {

struct ClCalls {
  int host_reads = 0;        // clEnqueueRead*, clEnqueueMap*
  int host_writes = 0;       // clEnqueueWrite*, clCreateBuffer with a host pointer
  int blocking = 0;          // clFinish, clWaitForEvents, a blocking enqueue
  int kernels = 0;           // clEnqueueNDRangeKernel
  int other_queues = 0;      // commands on a queue other than the one counted, queues created
  size_t largest_write = 0;  // bytes
};

// Counting starts with a zeroed record; commands are checked against `queue`.
void startCounting(cl_command_queue queue);
ClCalls stopCounting();

}  // namespace ssao::testing
