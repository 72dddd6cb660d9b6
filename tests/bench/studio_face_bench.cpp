// tests/bench/studio_face_bench.cpp: the face view's costs: reading a bundle's take and fit, one
// frame (a rig rendering), and a cursor move redrawn.
#include <QApplication>
#include <QImage>
#include <QPainter>
#include <memory>

#include <benchmark/benchmark.h>

#include "app/studio/models/face_frame.h"
#include "app/studio/views/face_view.h"
#include "db/corpus.h"
#include "tests/studio/face_corpus.h"

namespace prosodb::studio {
namespace {

// Reading the bundle: its takes and fits listed, the fit, the stored rig compiled, the take
// mapped to the rig's markers (tests/studio/face_corpus.h: 27 frames at 30 fps, 79 markers, 75 in
// the rig).
void BM_FaceFramesLoad(benchmark::State& state) {
    db::Corpus corpus = db::Corpus::open(testing::faceCorpus().file, db::OpenMode::kReadOnly);
    for (auto _ : state)
        benchmark::DoNotOptimize(FaceFrames::load(corpus, testing::faceCorpus().talk));
}
BENCHMARK(BM_FaceFramesLoad)->Unit(benchmark::kMillisecond);

// One frame: the measured markers copied and the rig rendered at the fit's parameters.
void BM_FaceFrame(benchmark::State& state) {
    db::Corpus corpus = db::Corpus::open(testing::faceCorpus().file, db::OpenMode::kReadOnly);
    const FaceFrames frames = FaceFrames::load(corpus, testing::faceCorpus().talk);
    std::int64_t f = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(frames.frame(f));
        f = (f + 1) % frames.frames();
    }
}
BENCHMARK(BM_FaceFrame)->Unit(benchmark::kMicrosecond);

// A cursor move as the screen sees it: the new frame and the whole view painted (480×760).
void BM_FaceViewCursorMove(benchmark::State& state) {
    db::Corpus corpus = db::Corpus::open(testing::faceCorpus().file, db::OpenMode::kReadOnly);
    FaceView view;
    view.resize(480, 760);
    view.setBundle(corpus, testing::faceCorpus().talk);
    QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
    const std::int64_t frames = view.frames().frames();
    std::int64_t f = 0;
    for (auto _ : state) {
        view.setTime(view.frames().startTime() +
                     static_cast<double>(f) / view.frames().frameRate());
        QPainter painter(&image);
        view.render(&painter);
        f = (f + 1) % frames;
    }
}
BENCHMARK(BM_FaceViewCursorMove)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace prosodb::studio

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    int qtArgc = 1;
    QApplication app(qtArgc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
