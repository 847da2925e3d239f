// The two bounds ssao_sweep compares the effect's passes with (bench/roofline.cpp):
//  - copy: the device's memory bandwidth, one float4 read and one written per work item;
//  - depth_gathers: the depth-buffer reads of the Default preset's ray casting alone, in the
//    pattern of cl/raycast.cl: per pixel, RAY_COUNT directions of a disk rotated by a per-pixel
//    hash, each read at STEP_COUNT jittered steps out to the radius projected at the pixel's
//    depth. No occlusion tests: only the reads and their addresses.
// cl/hash.h and cl/sky.h come first (bench/CMakeLists.txt embeds them ahead of this file).

__kernel void copy(__global const float4* in, __global float4* out) {
  const size_t i = get_global_id(0);
  out[i] = in[i];
}

// directions: RAY_COUNT unit-disk points (x, y); kx: pixels per world unit at depth 1.
__kernel void depth_gathers(__global const float* depth, __constant float* directions,
                            __global float* out, int width, int height, float radius, float kx,
                            float sky_depth) {
  const int x = get_global_id(0), y = get_global_id(1);
  const int idx = min(y, height - 1) * width + min(x, width - 1);
  const float d_raw = depth[idx];
  const float d = ssao_is_surface(d_raw, sky_depth) ? d_raw : 1.0f;
  const uint h = ssao_hash((uint)x * 73856093U ^ (uint)y * 19349663U);
  // A rotation without builtins: the stereographic point of t in [-1, 1], both half circles.
  const float t = (float)(h >> 9) * (2.0f / 8388608.0f) - 1.0f;
  const float flip = (h & 1U) ? -1.0f : 1.0f;
  const float ca = flip * (1.0f - t * t) / (1.0f + t * t), sa = flip * 2.0f * t / (1.0f + t * t);
  const float jitter = (float)(ssao_hash(h) >> 8) * (1.0f / 16777216.0f);
  const float r = radius * kx / d;
  float sum = 0.0f;
#pragma unroll
  for (int i = 0; i < RAY_COUNT; ++i) {
    const float u = directions[2 * i], v = directions[2 * i + 1];
    const float dx = (ca * u - sa * v) * r, dy = (sa * u + ca * v) * r;
#pragma unroll
    for (int k = 0; k < STEP_COUNT; ++k) {
      const float s = ((float)k + jitter) * (1.0f / STEP_COUNT);
      const float fx = x + 0.5f + dx * s, fy = y + 0.5f + dy * s;
      const int inside = fx >= 0.0f && fx < width && fy >= 0.0f && fy < height;
      const int ix = inside ? (int)fx : x, iy = inside ? (int)fy : y;
      sum += depth[min(iy, height - 1) * width + min(ix, width - 1)];
    }
  }
  if (x < width && y < height) out[idx] = sum;
}
