// app/studio/jobs/segment_request.cpp: the Segment job, bundle by bundle.
#include "app/studio/jobs/segment_request.h"

#include <QCoreApplication>
#include <QStringList>

#include "app/pipeline/segment.h"
#include "db/corpus.h"
#include "importers/prompt_list.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

QString segmentTr(const char* text, int n = -1) {
    return QCoreApplication::translate("prosodb::studio::SegmentRequest", text, nullptr, n);
}

}  // namespace

QString runSegmentRequest(db::Corpus& corpus,
                          const SegmentRequest& request,
                          const JobProgress& progress,
                          const std::atomic<bool>& cancel) {
    if (request.force && !request.replace)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "segment, force",
                            "is given only together with replace");
    pipeline::SegmentOptions options;
    options.prompts = importers::readPrompts(request.prompts);
    options.bundlePattern = request.bundlePattern;
    options.aligner = request.aligner;
    options.lexicon = request.lexicon;
    options.jobs = request.jobs;
    options.replace = request.replace;
    options.force = request.force;
    std::size_t done = 0, total = 0;
    // The job's progress throws JobCancelled once Cancel is pressed; segmentBundles then stops
    // by itself before the next bundle (it watches `cancel`), and the bundles already written
    // are reported rather than lost with the exception.
    const auto bundleDone = [&](std::size_t d, std::size_t t, const std::string& bundle) {
        done = d, total = t;
        try {
            progress(d, t, bundle);
        } catch (const JobCancelled&) {
        }
    };
    const pipeline::SegmentSummary summary =
        pipeline::segmentBundles(corpus, options, bundleDone, &cancel);
    const auto written = static_cast<int>(summary.segmented.size());
    if (cancel.load() && done < total) {
        throw JobCancelled{segmentTr("Segment: cancelled; %n bundle(s) written, ", written) +
                           segmentTr("%n left as they were", static_cast<int>(total - done))};
    }
    QStringList lines;
    QString head = segmentTr("segmented %n bundle(s)", written) +
                   segmentTr(" with the %1 aligner")
                       .arg(QLatin1String(pipeline::alignerName(request.aligner)));
    if (!summary.failed.empty())
        head += segmentTr("; %n failed", static_cast<int>(summary.failed.size()));
    lines << head;
    for (const pipeline::SegmentFailure& f : summary.failed)
        lines << QString::fromStdString(f.bundle + ": " + f.reason);
    if (!summary.lettersToSound.empty()) {
        QStringList words;
        for (const std::string& w : summary.lettersToSound) words << QString::fromStdString(w);
        lines << segmentTr(
                     "pronounced by Festival's letter-to-sound rules (in neither the lexicon "
                     "nor the CMU dictionary): %1")
                     .arg(words.join(QStringLiteral(", ")));
    }
    return lines.join(QLatin1Char('\n'));
}

}  // namespace prosodb::studio
