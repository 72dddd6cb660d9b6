// app/studio/jobs/fit_request.cpp: align and fit takes, all or nothing.
#include "app/studio/jobs/fit_request.h"

#include <QCoreApplication>
#include <cmath>

#include "db/corpus.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

QString fitTr(const char* text) {
    return QCoreApplication::translate("prosodb::studio::FitRequest", text);
}

// Mean over frames of the last stage's finite errors, mm; NaN when there is none.
double meanFinalError(const fitting::TakeFit& fit) {
    double sum = 0;
    std::int64_t n = 0;
    for (std::int64_t f = 0; f < fit.frames; ++f) {
        const double e = fit.error(f, fit.stages - 1);
        if (std::isfinite(e)) sum += e, ++n;
    }
    return n ? sum / static_cast<double>(n) : std::nan("");
}

}  // namespace

QString runFitRequest(db::Corpus& corpus, const FitRequest& request, const JobProgress& progress) {
    if (request.takes.empty())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fit", "no takes chosen");
    if (!request.align && !request.fit)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "fit",
                            "neither align nor fit chosen");
    // Progress counts thousandths of a step, so that a long fit moves the bar frame by frame.
    constexpr std::size_t kUnit = 1000;
    constexpr std::int64_t kFramesPerReport = 64;
    const std::size_t steps =
        request.takes.size() *
        (static_cast<std::size_t>(request.align) + static_cast<std::size_t>(request.fit)) * kUnit;
    std::size_t done = 0;
    std::size_t aligned = 0, fitted = 0;
    double errorSum = 0;
    pipeline::AlignOptions align = request.alignOptions;
    align.name.clear();
    db::Transaction transaction = corpus.transaction();
    for (const schema::RowId id : request.takes) {
        const std::string where = "take " + std::to_string(id);
        schema::RowId target = id;
        try {
            if (request.align) {
                target = pipeline::alignTake(corpus, id, align).take.id;
                ++aligned;
                progress(done += kUnit, steps, where + ": aligned");
            }
            if (request.fit) {
                const auto frameProgress = [&](std::int64_t frame, std::int64_t frames) {
                    if (frame % kFramesPerReport != 0) return;
                    progress(done + static_cast<std::size_t>(frame) * kUnit /
                                        static_cast<std::size_t>(frames),
                             steps,
                             where + ": fitting frame " + std::to_string(frame) + " of " +
                                 std::to_string(frames));
                };
                const pipeline::StoredFit f = pipeline::fitStoredTake(
                    corpus, target, request.rig, request.fitOptions, frameProgress);
                errorSum += meanFinalError(f.result.fit);
                ++fitted;
                progress(done += kUnit, steps, where + ": fitted");
            }
        } catch (const schema::Error& e) {
            throw e.where().rfind("take ", 0) == 0 ? e : e.within(where);
        }
    }
    transaction.commit();
    QString text;
    if (aligned) text = fitTr("aligned %1 take(s)").arg(aligned);
    if (fitted) {
        if (!text.isEmpty()) text += fitTr(", ");
        text += fitTr("fitted %1 take(s), mean error %2 mm")
                    .arg(fitted)
                    .arg(errorSum / static_cast<double>(fitted), 0, 'f', 3);
    }
    return text;
}

}  // namespace prosodb::studio
