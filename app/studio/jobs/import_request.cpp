// app/studio/jobs/import_request.cpp: each kind of import as the CLI runs it, with progress.
#include "app/studio/jobs/import_request.h"

#include <QCoreApplication>

#include "app/pipeline/import_audio.h"
#include "app/pipeline/import_emudb.h"
#include "app/pipeline/import_festival.h"
#include "app/pipeline/import_mocap.h"
#include "app/pipeline/import_textgrid.h"
#include "db/corpus.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("prosodb::studio::ImportRequest", text);
}

// The new session's fields and embedding, which audio and Festival options share.
template <class Options>
Options sessionOptions(const ImportRequest& r) {
    Options o;
    o.session = r.session;
    o.speaker = r.speaker;
    o.condition = r.condition;
    o.embed = r.embed;
    return o;
}

QString runAudio(db::Corpus& corpus, const ImportRequest& r, const JobProgress& progress) {
    const auto o = sessionOptions<pipeline::AudioImportOptions>(r);
    const auto bundles = pipeline::importAudio(
        corpus, r.files, o,
        [&](std::size_t done, std::size_t total, const std::filesystem::path& f) {
            progress(done, total, f.filename().string());
        });
    return tr("imported %1 audio file(s) into session %2")
        .arg(bundles.size())
        .arg(QString::fromStdString(r.session));
}

QString runEmuDb(db::Corpus& corpus, const ImportRequest& r, const JobProgress& progress) {
    if (r.files.size() != 1)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "import emudb",
                            "give exactly one emuDB folder");
    pipeline::EmuDbImportOptions o;
    o.embed = r.embed;
    o.tracks = r.tracks;
    const pipeline::EmuDbImportSummary s =
        pipeline::importEmuDb(corpus, r.files.front(), o, progress);
    return tr("imported %1 bundle(s) of %2: %3 items, %4 links, %5 tracks")
        .arg(s.bundles)
        .arg(QString::fromStdString(r.files.front().filename().string()))
        .arg(s.items)
        .arg(s.links)
        .arg(s.tracks);
}

QString runTextGrid(db::Corpus& corpus, const ImportRequest& r, const JobProgress& progress) {
    pipeline::TextGridImportOptions o;
    o.session = r.session;
    o.tierMap = r.tierMap;
    o.audio = r.audio;
    const pipeline::TextGridImportSummary s =
        pipeline::importTextGrids(corpus, r.files, o, progress);
    QString text = tr("imported %1 TextGrid(s) (%2 new bundles): %3 items, %4 links")
                       .arg(s.bundles)
                       .arg(s.newBundles)
                       .arg(s.items)
                       .arg(s.links);
    if (!s.skippedTiers.empty())
        text += tr("; %1 tier(s) matched no level").arg(s.skippedTiers.size());
    return text;
}

QString runMocap(db::Corpus& corpus, const ImportRequest& r, const JobProgress& progress) {
    pipeline::MocapImportOptions o;
    o.bundle = r.bundle;
    o.session = r.session;
    o.offset = r.offset;
    // Each file is its own transaction in the pipeline; this one makes them all or nothing.
    db::Transaction transaction = corpus.transaction();
    std::int64_t frames = 0;
    for (std::size_t i = 0; i < r.files.size(); ++i) {
        frames += pipeline::importMocap(corpus, r.files[i], o).frames;
        progress(i + 1, r.files.size(), r.files[i].filename().string());
    }
    transaction.commit();
    return tr("imported %1 take(s), %2 frames, into bundle %3")
        .arg(r.files.size())
        .arg(frames)
        .arg(QString::fromStdString(r.bundle));
}

QString runFestival(db::Corpus& corpus, const ImportRequest& r, const JobProgress& progress) {
    auto o = sessionOptions<pipeline::FestivalImportOptions>(r);
    o.controls.voice = r.voice;
    const pipeline::FestivalImportSummary s =
        pipeline::importFestival(corpus, r.files, o, progress);
    QString text = tr("synthesised %1 bundle(s) into session %2: %3 items")
                       .arg(s.bundles.size())
                       .arg(QString::fromStdString(r.session))
                       .arg(s.items);
    if (s.clippedSamples) text += tr("; %1 samples clipped").arg(s.clippedSamples);
    return text;
}

}  // namespace

QString importTitle(ImportKind kind) {
    switch (kind) {
        case ImportKind::kAudio:
            return tr("Import audio files");
        case ImportKind::kEmuDb:
            return tr("Import emuDB");
        case ImportKind::kTextGrid:
            return tr("Import TextGrids");
        case ImportKind::kMocap:
            return tr("Import motion capture");
        case ImportKind::kFestival:
            return tr("Synthesise with Festival");
    }
    return {};
}

QString runImport(db::Corpus& corpus, const ImportRequest& request, const JobProgress& progress) {
    if (request.files.empty()) {
        throw schema::Error(schema::ErrorKind::kInvalidArgument,
                            importTitle(request.kind).toStdString(), "no files given");
    }
    switch (request.kind) {
        case ImportKind::kAudio:
            return runAudio(corpus, request, progress);
        case ImportKind::kEmuDb:
            return runEmuDb(corpus, request, progress);
        case ImportKind::kTextGrid:
            return runTextGrid(corpus, request, progress);
        case ImportKind::kMocap:
            return runMocap(corpus, request, progress);
        case ImportKind::kFestival:
            return runFestival(corpus, request, progress);
    }
    return {};
}

}  // namespace prosodb::studio
