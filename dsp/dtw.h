// dsp/dtw.h: dynamic time warping of one feature sequence onto another, and boundary times
// carried through the warp (Festvox's labelling of a recording from a rendering of its prompt).
#pragma once

#include <utility>
#include <vector>

#include "dsp/feature_matrix.h"

namespace prosodb::dsp {

struct DtwSettings {
    // Local distance: Euclidean over dims [firstDim, dims); 0 takes every dimension.
    int firstDim = 0;
    // Sakoe-Chiba band as a share of the longer sequence, around the diagonal of the two
    // sequences' lengths: cells farther from it are never visited. In (0, 1]; 1 = no band.
    double band = 1.0;
    // Frames around a boundary whose local distances make its confidence (±confidenceFrames).
    int confidenceFrames = 3;
};

// The warp: pairs (reference frame, query frame), from (0, 0) to (last, last), each step
// advancing one or both by one frame (the symmetric step pattern, diagonal steps weighted 2).
struct DtwPath {
    std::vector<std::pair<int, int>> steps;
    double cost = 0.0;                // Sum of weighted local distances along the path.
    double meanDistance = 0.0;        // Mean local distance per step.
    std::vector<float> stepDistance;  // Local distance at each step.
};

// Warps `query` onto `reference`, both with the same dims. kInvalidArgument for an empty
// sequence, different dims, settings out of range, or a band too narrow to join the corners.
// Memory: reference frames × query frames bytes of back-pointers (30 s against 30 s: 9 MB).
DtwPath warp(const FeatureMatrix& reference,
             const FeatureMatrix& query,
             const DtwSettings& settings = {});

// A boundary carried through the warp.
struct WarpedBoundary {
    double time = 0.0;        // Seconds on the query's time axis.
    double confidence = 0.0;  // In [0, 1]: high where the warp near it is diagonal and close.
};

// Where a boundary at `referenceTime` (seconds on the reference's axis; boundaries fall between
// frame centres) lies in the query: half-way between the last query frame paired with the
// reference frame before it and the first paired with the frame after it. Times before the
// first or after the last reference frame map to the query's ends.
WarpedBoundary warpBoundary(const DtwPath& path,
                            const FeatureMatrix& reference,
                            const FeatureMatrix& query,
                            double referenceTime,
                            const DtwSettings& settings = {});

}  // namespace prosodb::dsp
