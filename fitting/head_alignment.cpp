// fitting/head_alignment.cpp: every marker into the head frame, frame by frame.
#include "fitting/head_alignment.h"

namespace prosodb::fitting {

const std::vector<std::string>& defaultHeadReference() {
    static const std::vector<std::string> jig = {"jig1:LOH", "jig1:LIH",  "jig1:RMH", "jig1:ROH",
                                                 "jig1:UPV", "jig1:MIDV", "jig1:LOWV"};
    return jig;
}

schema::MocapTake applyHeadTrack(const schema::MocapTake& take, const RigidTrack& track) {
    schema::MocapTake out;
    out.bundleId = take.bundleId;
    out.name = take.name + "-aligned";
    out.sourceFile = take.sourceFile;
    out.sourceTakeId = take.id;
    out.derivation = "head-aligned";
    out.frameRate = take.frameRate;
    out.frames = take.frames;
    out.markerNames = take.markerNames;
    out.audioOffset = take.audioOffset;
    out.positions.assign(take.positions.size(), 0.0f);
    out.valid.assign(take.valid.size(), 0);
    out.transforms = track.transforms;
    out.residuals = track.residuals;
    const std::size_t m = take.markerCount();
    for (std::size_t f = 0; f < static_cast<std::size_t>(take.frames); ++f) {
        if (!track.solved[f]) continue;
        const double* t = &track.transforms[f * 12];
        for (std::size_t j = 0; j < m; ++j) {
            const std::size_t i = f * m + j;
            if (!take.valid[i]) continue;
            const float* p = &take.positions[i * 3];
            float* q = &out.positions[i * 3];
            for (int r = 0; r < 3; ++r) {
                q[r] = static_cast<float>(t[r * 3] * p[0] + t[r * 3 + 1] * p[1] +
                                          t[r * 3 + 2] * p[2] + t[9 + r]);
            }
            out.valid[i] = 1;
        }
    }
    return out;
}

}  // namespace prosodb::fitting
