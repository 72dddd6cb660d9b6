// app/studio/models/face_frame.h: what the face view draws of a bundle at a time, the measured
// markers of its take and the fitted rig's virtual markers; Qt-free so tests can check it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "fitting/face_rig.h"
#include "schema/session.h"

namespace prosodb::studio {

// A marker position, mm, in the head frame: x to the speaker's left, y up, z forward.
using FacePoint = std::array<double, 3>;

// The face at one take frame. Marker k is FaceFrames::markerNames()[k].
struct FaceFrame {
    std::int64_t frame = -1;          // Take frame shown (0-based); -1 when there is none.
    double time = 0.0;                // Seconds on the bundle's clock of that frame.
    std::vector<FacePoint> measured;  // One per marker.
    std::vector<std::uint8_t>
        measuredValid;  // 1 = seen in this frame; unseen markers are not drawn.
    std::vector<FacePoint>
        fitted;  // One per marker; empty without a fit or when the solver had no markers.
    std::optional<fitting::RigParameters>
        parameters;  // The fit's 19 at this frame (k0 … k18), when fitted is set.
    // RMS and largest distance (mm) between measured and fitted over the markers seen; NaN
    // without both. maxErrorMarker indexes the marker with the largest distance.
    double rmsErrorMm = std::numeric_limits<double>::quiet_NaN();
    double maxErrorMm = std::numeric_limits<double>::quiet_NaN();
    std::size_t maxErrorMarker = 0;
    // The error the solver stored for this frame after its last stage (mm), NaN when none; it
    // equals rmsErrorMm, the measured markers being those the solver matched.
    double storedErrorMm = std::numeric_limits<double>::quiet_NaN();

    bool valid() const { return frame >= 0; }
    bool hasFitted() const { return !fitted.empty(); }
};

// An axis-aligned box of head-frame points, mm.
struct FaceBox {
    FacePoint low{0.0, 0.0, 0.0};
    FacePoint high{0.0, 0.0, 0.0};
};

// The lip markers of the thesis's 75-marker set in order around the mouth: the upper lip
// from the left corner (LMTH, LOUL, LIUL, MUL, RIUL, ROUL, RMTH), then the lower lip back
// from the right corner (ROLL, RILL, MLL, LILL, LOLL). The set has one ring of lip markers;
// its I and O markers are the medial and lateral points of each half-lip, not an inner and
// an outer contour.
const std::vector<std::string>& mouthOutlineMarkers();

// One bundle's motion capture, read once, asked for the face at any time.
class FaceFrames {
public:
    // Nothing loaded: status() says so.
    FaceFrames();

    // Reads bundle `bundleId`. With a fit of any of its takes, the newest fit (the one whose
    // param: tracks the signal view draws), its rig and its take's markers in the rig's order
    // and frame (analysis::fitObservations: the fit's calibration applied, if it has one, and
    // its per-frame head-pose correction undone, if it fitted one).
    // Without a fit, the newest head-aligned take (else the newest take), its markers as stored.
    // A bundle without takes gives an empty model whose status() says so. Errors of the
    // stores and of the stored rig (kCorrupt, kParse) propagate.
    static FaceFrames load(db::Corpus& corpus, schema::RowId bundleId);

    bool hasTake() const { return m_frames > 0 || !m_takeName.empty(); }
    bool hasFit() const { return m_rig != nullptr; }
    // The fit also fitted a head-pose correction per frame (lm's default): the measured markers
    // are then the take's moved by the inverse of each frame's stored pose (fitObservations).
    bool headPoseCorrected() const { return m_headPose; }
    // What is missing, for the view to say ("no motion capture take", "no fit of take X …");
    // empty when there is a take and a fit.
    const std::string& status() const { return m_status; }
    // "ws_become-aligned (head-aligned+gap-filled)"; empty without a take.
    const std::string& takeDescription() const { return m_takeDescription; }
    // "fit 12 (lm), rig default"; empty without a fit.
    const std::string& fitDescription() const { return m_fitDescription; }
    // The synthesis note of what is shown (the fit's, else its take's or a source take's:
    // pipeline/synthetic_mark.h); empty for a capture and without a take.
    const std::string& syntheticNote() const { return m_syntheticNote; }
    bool synthetic() const { return !m_syntheticNote.empty(); }

    const std::vector<std::string>& markerNames() const { return m_names; }
    // The rig's bounds of parameter k (0 ≤ k < 19); [0, 1] without a fit.
    double lowerBound(int k) const { return m_rig ? m_rig->lowerBound(k) : 0.0; }
    double upperBound(int k) const { return m_rig ? m_rig->upperBound(k) : 1.0; }
    std::int64_t frames() const { return m_frames; }
    double frameRate() const { return m_frameRate; }  // Hz.
    double startTime() const { return m_startTime; }  // Seconds of frame 0 on the bundle's clock.
    double endTime() const;                           // Seconds of the last frame.

    // The frame nearest `seconds` on the bundle's clock (round((t − start) × rate)); times up
    // to half a frame beyond either end give the end frame; nullopt further out or without a take.
    std::optional<std::int64_t> frameAt(double seconds) const;
    // The face at the frame nearest `seconds`; an invalid frame when frameAt has none.
    FaceFrame at(double seconds) const;
    // The face at frame f (0 ≤ f < frames(); else an invalid frame). Fitted markers are the
    // rig's rendering of the fit's 19 parameters of that frame.
    FaceFrame frame(std::int64_t f) const;

    // Indices into markerNames() of mouthOutlineMarkers() that are there, in order; empty
    // when fewer than 3 are.
    const std::vector<std::size_t>& mouthOutline() const { return m_outline; }
    // The box of every marker seen in any frame, with the rig's rest pose when there is a fit.
    const FaceBox& faceBox() const { return m_faceBox; }
    // The box of the mouth outline's markers seen in any frame, 10 mm added on every side;
    // faceBox() when there is no outline.
    const FaceBox& mouthBox() const { return m_mouthBox; }

private:
    void computeBoxes();

    std::string m_status;
    std::string m_takeName;
    std::string m_takeDescription;
    std::string m_fitDescription;
    std::string m_syntheticNote;
    std::vector<std::string> m_names;
    std::int64_t m_frames = 0;
    double m_frameRate = 120.0;
    double m_startTime = 0.0;
    std::vector<double> m_positions;    // frames × markers × 3, mm.
    std::vector<std::uint8_t> m_valid;  // frames × markers.
    std::shared_ptr<const fitting::FaceRig> m_rig;
    bool m_headPose = false;
    std::int64_t m_fitFrames = 0;
    std::vector<double> m_parameters;    // m_fitFrames × 19.
    std::vector<std::uint8_t> m_solved;  // m_fitFrames.
    std::vector<double> m_storedError;   // m_fitFrames, last stage, mm.
    std::vector<std::size_t> m_outline;
    FaceBox m_faceBox;
    FaceBox m_mouthBox;
};

}  // namespace prosodb::studio
