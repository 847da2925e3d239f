/* The effect on an engine's own OpenCL context, queue and buffers (ssao/ssao.h): the G-buffer is
 * uploaded once, then four frames are rendered back to back on the engine's queue, each after
 * the previous one's event, with nothing read back until the end. The AO must equal what
 * ssao_render_host gives for the same frame. A sphere resting on a floor, seen from above at an
 * angle; planar depth, camera-space normals. Exits 1 on any difference or error.
 *   cc main.c $(pkg-config --cflags --libs ssao) */
#include <CL/cl.h>
#include <math.h>
#include <ssao/ssao.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 96, H = 64, FRAMES = 4 };

static int check(cl_int err, const char* what) {
  if (err != CL_SUCCESS) fprintf(stderr, "%s failed: %d\n", what, err);
  return err != CL_SUCCESS;
}

/* The camera's view of a floor at y = -1 and a sphere of radius 1 on it, 5 units ahead: planar
 * depth and camera-space normals, ray by ray. */
static void scene(float* depth, float* normals) {
  const float sx = 0.57735f, sy = sx * H / W; /* 60 degrees across */
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float dx = (2.0f * (x + 0.5f) / W - 1.0f) * sx;
      const float dy = (1.0f - 2.0f * (y + 0.5f) / H) * sy;
      float t = INFINITY, n[3] = {0.0f, 1.0f, 0.0f};
      if (dy < 0.0f) t = -1.0f / dy; /* the floor, at planar depth t */
      /* the sphere centred at (0, 0, -5): |t d - c|^2 = 1 with d = (dx, dy, -1) */
      const float a = dx * dx + dy * dy + 1.0f, b = -2.0f * 5.0f, c = 25.0f - 1.0f;
      const float disc = b * b - 4.0f * a * c;
      if (disc >= 0.0f) {
        const float ts = (-b - sqrtf(disc)) / (2.0f * a);
        if (ts > 0.0f && ts < t) {
          t = ts;
          n[0] = t * dx;
          n[1] = t * dy;
          n[2] = 5.0f - t;
        }
      }
      const float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      depth[y * W + x] = t;
      for (int i = 0; i < 3; ++i) normals[3 * (y * W + x) + i] = n[i] / len;
    }
}

int main(void) {
  static float depth[W * H], normals[3 * W * H], expected[W * H], ao[W * H];
  scene(depth, normals);

  /* The engine's side: its device, context, in-order queue and buffers. */
  cl_platform_id platform;
  cl_device_id device;
  cl_uint count = 0;
  cl_int err = clGetPlatformIDs(1, &platform, &count);
  if (check(err, "clGetPlatformIDs") || count == 0) return 1;
  err = clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, NULL);
  if (check(err, "clGetDeviceIDs")) return 1;
  cl_context context = clCreateContext(NULL, 1, &device, NULL, NULL, &err);
  if (check(err, "clCreateContext")) return 1;
  cl_command_queue queue = clCreateCommandQueue(context, device, 0, &err);
  if (check(err, "clCreateCommandQueue")) return 1;
  cl_mem depth_buffer =
      clCreateBuffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof depth, depth, &err);
  cl_mem normals_buffer = clCreateBuffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                                         sizeof normals, normals, &err);
  cl_mem ao_buffer = clCreateBuffer(context, CL_MEM_WRITE_ONLY, sizeof ao, NULL, &err);
  if (check(err, "clCreateBuffer")) return 1;

  ssao_device fx_device = ssao_device_from_cl(context, device, queue);
  ssao_effect effect = fx_device ? ssao_effect_new(fx_device, W, H) : NULL;
  if (!effect || ssao_effect_set(effect, "preset", "hq") ||
      ssao_effect_set_camera(effect, 60.0f, 0.1f, 100.0f, NULL)) {
    fprintf(stderr, "ssao: %s\n", ssao_last_error());
    return 1;
  }
  cl_event previous = NULL;
  for (int frame = 0; frame < FRAMES; ++frame) {
    cl_event next = NULL;
    if (ssao_render_cl(effect, depth_buffer, normals_buffer, ao_buffer, previous ? 1 : 0,
                       previous ? &previous : NULL, &next) != 0) {
      fprintf(stderr, "frame %d: %s\n", frame, ssao_last_error());
      return 1;
    }
    if (previous) clReleaseEvent(previous);
    previous = next;
  }
  err = clEnqueueReadBuffer(queue, ao_buffer, CL_TRUE, 0, sizeof ao, ao, 1, &previous, NULL);
  if (check(err, "clEnqueueReadBuffer")) return 1;
  clReleaseEvent(previous);

  if (ssao_render_host(effect, depth, normals, expected) != 0) {
    fprintf(stderr, "host: %s\n", ssao_last_error());
    return 1;
  }
  int differ = 0;
  double mean = 0.0;
  for (int i = 0; i < W * H; ++i) {
    differ += ao[i] != expected[i];
    mean += ao[i] / (W * H);
  }
  printf("%d frames on the engine's queue: mean AO %.4f, %d of %d pixels differ from the host's\n",
         FRAMES, mean, differ, W * H);

  ssao_effect_release(effect);
  ssao_device_release(fx_device);
  clReleaseMemObject(depth_buffer);
  clReleaseMemObject(normals_buffer);
  clReleaseMemObject(ao_buffer);
  clReleaseCommandQueue(queue);
  clReleaseContext(context);
  return differ != 0 || !(mean > 0.0 && mean < 1.0);
}
