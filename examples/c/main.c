/* The effect through the C API (ssao/ssao.h) on one synthetic frame: a floor meeting a wall,
 * the camera 1 unit above the floor looking along -Z, the wall 6 units ahead. The same frame twice,
 * as planar depth and as reversed-Z hardware depth, on the default device and on the C++ reference.
 * Exits 1 unless every AO value is in [0, 1], the two encodings agree (mean difference), the floor
 * darkens towards the wall, and a bad setting is refused with a message naming it. cc main.c
 * $(pkg-config --cflags --libs ssao) */
#include <math.h>
#include <ssao/ssao.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 64, H = 48 };
static const float kNear = 0.1f, kFar = 100.0f;

static int render(const char* selector, const char* encoding, const float* depth, float* ao) {
  ssao_device device = ssao_device_new(selector);
  if (!device) {
    fprintf(stderr, "device: %s\n", ssao_last_error());
    return 1;
  }
  ssao_effect effect = ssao_effect_new(device, W, H);
  ssao_device_release(device); /* the effect keeps it */
  int failed = !effect || ssao_effect_set(effect, "depth_encoding", encoding) ||
               ssao_effect_set(effect, "BlurPassCount", "0") ||
               ssao_effect_set_camera(effect, 60.0f, kNear, kFar, NULL) ||
               ssao_render_host(effect, depth, NULL, ao);
  if (failed) fprintf(stderr, "%s: %s\n", selector ? selector : "default", ssao_last_error());
  if (effect && ssao_effect_set(effect, "Radius", "-1") == 0) {
    fprintf(stderr, "Radius = -1 was accepted\n");
    failed = 1;
  } else if (effect && !strstr(ssao_last_error(), "Radius")) {
    fprintf(stderr, "the error does not name Radius: %s\n", ssao_last_error());
    failed = 1;
  }
  ssao_effect_release(effect);
  return failed;
}

int main(void) {
  /* Planar depth of the floor y = -1 and the wall z = -6 (tan(30°) = 0.57735 across). */
  static float linear[W * H], reversed[W * H], ao_linear[W * H], ao_reversed[W * H];
  const float sx = 0.57735f, sy = sx * H / W;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float vy = (1.0f - 2.0f * (y + 0.5f) / H) * sy;
      const float floor_depth = vy < 0.0f ? -1.0f / vy : INFINITY;
      const float d = floor_depth < 6.0f ? floor_depth : 6.0f;
      linear[y * W + x] = d;
      /* reversed Z: 1 at near, 0 at far (z = near far / (near + r (far - near))) */
      reversed[y * W + x] = (kNear * kFar / d - kNear) / (kFar - kNear);
    }
  const char* selectors[] = {NULL, "reference"};
  for (int s = 0; s < 2; ++s) {
    if (render(selectors[s], "linear", linear, ao_linear) ||
        render(selectors[s], "reversed_z", reversed, ao_reversed))
      return 1;
    double differ = 0.0, crease = 0.0, open = 0.0;
    for (int i = 0; i < W * H; ++i) {
      if (!(ao_linear[i] >= 0.0f && ao_linear[i] <= 1.0f)) return 1;
      differ += fabs(ao_linear[i] - ao_reversed[i]) / (W * H);
    }
    /* The floor's bottom row (depth 2.4) is open; row 34, 0.7 in front of the wall, is not. */
    for (int x = 8; x < W - 8; ++x) {
      open += ao_linear[(H - 1) * W + x];
      crease += ao_linear[34 * W + x];
    }
    printf("%s: mean AO open floor %.3f, by the wall %.3f; reversed Z differs by %.4f (mean)\n",
           selectors[s] ? selectors[s] : "default device", open / (W - 16), crease / (W - 16),
           differ);
    if (!(crease < open - 0.05) || differ > 0.005) return 1;
  }
  return 0;
}
