// app/studio/jobs/segment_request.h: what File › Segment… asks for, and running it through
// pipeline::segmentBundles as `prosodb segment` does.
#pragma once

#include <QString>
#include <atomic>
#include <filesystem>
#include <string>

#include "app/pipeline/utterance_alignment.h"
#include "app/studio/jobs/background_job.h"

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

// The CLI's options and defaults (`prosodb segment --prompts ... --aligner ... --lexicon ...
// --bundle ... --replace --force --jobs ...`).
struct SegmentRequest {
    std::filesystem::path prompts;  // A TSV prompt list or a folder of BUNDLE.txt/.lab files.
    pipeline::AlignerKind aligner = pipeline::AlignerKind::kHmm;
    std::filesystem::path lexicon;  // A CMU-format lexicon; empty: none.
    std::string bundlePattern;      // ECMAScript regex on "session/bundle"; empty: all.
    bool replace = false;           // Re-segment bundles that have items.
    bool force = false;             // Only with replace: bundles with hand edits too.
    int jobs = 1;                   // Bundles aligned at once, >= 1.
};

// Reads the prompts and segments the bundles, one transaction per bundle, calling `progress`
// after each bundle written or failed ("session/bundle"). Returns the summary: a first line
// ("segmented N bundle(s) with the hmm aligner; K failed") and then a line per failed bundle
// with its reason and one naming the letter-to-sound words. Throws schema::Error when nothing
// can be segmented (kInvalidArgument for force without replace or jobs < 1; what readPrompts and
// segmentBundles throw), the corpus then unchanged. Once `cancel` is set (the job's Cancel) it
// stops before the next bundle is written and throws JobCancelled whose message says how many
// bundles were written (they stay) and how many were left as they were.
QString runSegmentRequest(db::Corpus& corpus,
                          const SegmentRequest& request,
                          const JobProgress& progress,
                          const std::atomic<bool>& cancel);

}  // namespace prosodb::studio
