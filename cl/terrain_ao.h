// The taps of the AO blur along the terrain (cl/terrain_ao.cl), shared verbatim with its C++
// reference: pixel offsets each side of the centre, growing geometrically so that one fixed
// pattern reaches from the next pixel to the 64th (a near terrain's AO radius), and each tap's
// share of the line it stands for (half the distance between its neighbours; the centre's is
// 1), so that the weighted sum stays the kernel's integral along the pass wherever its radius
// falls among them.
#ifndef SSAO_CL_TERRAIN_AO_H
#define SSAO_CL_TERRAIN_AO_H

#define SSAO_TERRAIN_AO_TAPS 10
#define SSAO_TERRAIN_AO_OFFSETS \
  { 1, 2, 4, 8, 12, 16, 24, 32, 48, 64 }
#define SSAO_TERRAIN_AO_SHARES \
  { 1.0f, 1.5f, 3.0f, 4.0f, 4.0f, 6.0f, 8.0f, 12.0f, 16.0f, 16.0f }

#endif
