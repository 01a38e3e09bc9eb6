#pragma once
// The stated limits of Gimbal's inputs (docs/scene_format.md and docs/cli.md, "Limits"). Each is
// enforced where the input is read, and an input over it is bad input (exit 2) with its location,
// so that a scene of a few lines can never ask for unbounded time or memory.
#include <cmath>
#include <cstddef>

namespace gimbal::limits {

// Scene files (solver/spec/scene_guard.cc).
constexpr std::size_t kMaxSceneBytes = 16u << 20;     // 16 MiB of YAML
constexpr int kMaxYamlDepth = 64;                      // nested maps and lists
constexpr long kMaxYamlNodes = 1000000;                // nodes with every alias expanded
constexpr std::size_t kMaxNameBytes = 1024;            // a body, joint, force, state or parameter name
// Expressions (solver/spec/scene_reader.cc): muparser's own limits are 20000 characters and 100
// per identifier.
constexpr std::size_t kMaxExpressionBytes = 10000;
constexpr int kMaxExpressionNesting = 100;             // depth of parentheses

// Simulation length: frames at t = k / frame_rate for t <= end_time.
constexpr long kMaxFrames = 1000000;
// The number of frames of a run, as a double (end_time 1e10 at frame_rate 1e300 must not overflow).
inline double frame_count(double end_time, double frame_rate) {
  return std::floor(end_time * frame_rate + 1e-9) + 1;
}

// Data files a scene names (tables, road profiles and grids, modal files): regular files of at
// most this size (common/data_file.h).
constexpr std::size_t kMaxDataFileBytes = 64u << 20;  // 64 MiB
// Flexible bodies whose modes Gimbal computes (a beam, or a modal file of matrices) solve a dense
// eigenproblem of 6 DOF per node: about a second at this size, minutes at ten times it.
constexpr int kMaxBeamElements = 200;                  // per flexible body, over all its polylines
constexpr int kMaxComputedModalNodes = 201;            // nodes of a modal file of matrices only
constexpr long kMaxModalFileNodes = 20000;             // nodes of a modal file with mode blocks
constexpr long kMaxModalFileModes = 1000;              // mode blocks of a modal file

// Images (render, strip, plot).
constexpr int kMinImageSide = 8;
constexpr int kMaxImageSide = 8192;
constexpr int kMaxStripSnapshots = 1000;           // snapshots (tiles) of one strip

}  // namespace gimbal::limits
