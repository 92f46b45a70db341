// Compressed piecewise trajectories (pptraj_compressed.c), as cflib's
// CompressedTrajectory / uploadCompressedTrajectory pack them into the trajectory memory:
// a start point (x, y, z in mm, yaw in 1/10 degree, int16 each), then pieces of a header
// byte (storage type of x, y, z, yaw: 2 bits each, x lowest), a uint16 duration in ms and
// the Bezier control points of each coordinate after the first (constant 0, linear 1,
// Bezier 3 or 7 int16 values); a piece of duration 0 ends the list. Each piece starts where
// the previous one ended. Evaluated piece by piece, the current piece converted to a
// polynomial when the playhead reaches it; the bytes are read within the memory only
// (outside reads as zero, which ends the trajectory).
#pragma once

#include <cstdint>

#include "firmware/pptraj.h"

namespace crazysim::fw {

enum PptrajStorage : std::uint8_t {
  kPptrajStorageConstant = 0,
  kPptrajStorageLinear = 1,
  kPptrajStorageBezier = 2,
  kPptrajStorageFull = 3,
};

struct CompressedTraj {
  float t_begin = 0;   // s
  float duration = 0;  // s, all pieces
  Vec3 shift;          // m
  const std::uint8_t* mem = nullptr;
  std::uint32_t mem_size = 0;
  std::uint32_t start = 0;  // offset of the start point in `mem`
  // The current piece: its offset (-1 past the end), start relative to t_begin, polynomial.
  std::int64_t piece = -1;
  float piece_t_begin = 0;
  Poly4d poly;
};

// polybezier: the polynomial (constant first) of a Bezier curve of `n` control points
// spanning `duration` s.
void polybezier(float p[kPpCoeffs], float duration, const float* x, int n);

// piecewise_compressed_load: the trajectory at `offset` of `mem`, rewound to its start.
void compressed_load(CompressedTraj* traj, const std::uint8_t* mem, std::uint32_t mem_size,
                     std::uint32_t offset);
// Evaluates at absolute time t (moves the playhead; rewinds if t is before the piece).
TrajEval compressed_eval(CompressedTraj* traj, float t);
inline bool compressed_is_finished(const CompressedTraj& traj, float t) {
  return (t - traj.t_begin) >= traj.duration;
}

}  // namespace crazysim::fw
