/* The C API of libssao: the effect of ssao/effect.hpp for callers in C and for any language
 * that can call C. Handles are opaque; no exception crosses this boundary: a call that returns
 * int returns 0 on success, a creator returns NULL on failure, and ssao_last_error() then says
 * why, in this thread.
 *
 * Layouts: depth and AO one float per pixel, normals three (x, y, z), row 0 at the top, width
 * pixels a row. Depth is planar view depth in world units unless "depth_encoding" says
 * otherwise; AO is 1 for open.
 *
 *   ssao_device device = ssao_device_new(NULL);
 *   ssao_effect effect = ssao_effect_new(device, 1920, 1080);
 *   ssao_effect_set(effect, "preset", "hq");
 *   ssao_effect_set_camera(effect, 60.0f, 0.1f, 100.0f, cam_to_world);
 *   if (ssao_render_host(effect, depth, normals, ao) != 0)
 *     fprintf(stderr, "%s\n", ssao_last_error());
 *   ssao_effect_release(effect);
 *   ssao_device_release(device);
 */
#ifndef SSAO_SSAO_H
#define SSAO_SSAO_H

#include <CL/cl.h>

#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
#ifdef __cplusplus
extern "C" {
#endif

typedef struct ssao_device_* ssao_device;
typedef struct ssao_effect_* ssao_effect;

/* NULL or "": the default choice (the first GPU, else the first CPU device); "reference": the
 * scalar C++ reference, no OpenCL; otherwise the first OpenCL device whose "platform / device"
 * name contains the selector, as the CLI's --device. */
ssao_device ssao_device_new(const char* selector);
/* The caller's own OpenCL context, device and in-order queue, each retained: every command of
 * the effects made on it goes to that queue. Timings are measured only on a queue created with
 * CL_QUEUE_PROFILING_ENABLE. */
ssao_device ssao_device_from_cl(cl_context context, cl_device_id device, cl_command_queue queue);
/* Effects made on the device keep it: release them in any order. NULL is ignored. */
void ssao_device_release(ssao_device device);

/* An effect for one resolution, 1..16384 pixels a side, with the Default preset, a camera of
 * 60 degrees horizontal field of view at the origin, normals in camera space. */
ssao_effect ssao_effect_new(ssao_device device, int width, int height);
void ssao_effect_release(ssao_effect effect);

/* Any SSAOSettings field or config variable, as the CLI's --set NAME=VALUE, and they combine as
 * the CLI's options do (the variables, then the preset's instance, then the fields, whatever
 * order they came in); and
 *   "preset"          default | hq | gtao (the method table, as --preset)
 *   "seed"            of the per-pixel rotation, an unsigned integer
 *   "normal_space"    camera | world (normals in world space need ssao_effect_set_camera)
 *   "sky_depth"       depths at or beyond this, and those not finite or <= 0, are sky
 *   "depth_encoding"  linear (planar view depth) | zero_to_one (0 at near, 1 at far) |
 *                     reversed_z (1 at near, 0 at far): hardware depth of a perspective
 *                     projection, linearised with the camera's near and far; the far value
 *                     and beyond are sky.
 * A bad name or value leaves the effect as it was and returns non-zero; the message names it. */
int ssao_effect_set(ssao_effect effect, const char* name, const char* value);

/* A perspective camera: horizontal field of view in degrees (0, 180), near and far planes
 * (0 < near < far), and the camera-to-world matrix, row-major (the camera JSON's convention:
 * camera space looks down -Z with +Y up). cam_to_world may be NULL: the identity. */
int ssao_effect_set_camera(ssao_effect effect, float fov_x_deg, float near_z, float far_z,
                           const float cam_to_world[16]);

/* One frame from host memory: RenderSSAOEffect and BlurSSAO, the AO written to ao. normals may
 * be NULL (reconstructed from depth). */
int ssao_render_host(ssao_effect effect, const float* depth, const float* normals, float* ao);

/* One frame in buffers of the device's context (hardware depth is linearised there too) (a device
 * of ssao_device_from_cl or ssao_device_new, not "reference"): RenderSSAOEffect and BlurSSAO
 * enqueued on the device's queue after the wait list, the AO written into ao. Nothing is waited for
 * and nothing goes through the host; event (may be NULL) receives the last command's event, which
 * the caller releases. depth and ao hold at least width*height floats, normals (may be NULL) three
 * times that, x y z a pixel; a smaller buffer is an error. */
int ssao_render_cl(ssao_effect effect, cl_mem depth, cl_mem normals, cl_mem ao,
                   cl_uint num_events_in_wait_list, const cl_event* event_wait_list,
                   cl_event* event);

/* This thread's message of its last failed call ("" when none failed). Valid until this
 * thread's next call into the library. */
const char* ssao_last_error(void);

#ifdef __cplusplus
}
#endif
SSAO_PUBLIC_END

#endif
