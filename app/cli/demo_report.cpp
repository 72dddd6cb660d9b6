// app/cli/demo_report.cpp: the report files, written from the demo's result with the same code as
// `prosodb compare`.
#include "app/cli/demo_report.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/analysis/synthetic_mark.h"
#include "app/analysis/viseme_library_json.h"
#include "app/cli/comparison_output.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "db/corpus.h"
#include "schema/error.h"

#ifdef PROSODB_COMPARE_PLOT
#include "app/charts/vowel_figure.h"
#endif

namespace prosodb::cli {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

std::ofstream openFile(const fs::path& file) {
    std::ofstream out(file, std::ios::binary);
    if (!out) throw Error(ErrorKind::kIo, file.string(), "cannot write the file");
    return out;
}

std::string html(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

const analysis::MeasureComparison* findMeasure(const analysis::Comparison& c,
                                               const std::string& name) {
    for (const auto& m : c.measures) {
        if (m.name == name) return &m;
    }
    return nullptr;
}

// The stress effect the synthesiser put in, and what the comparison found, in one sentence.
std::string stressFinding(const pipeline::DemoResult& r) {
    const double factor = r.stressScale0 > 0 ? r.stressScale1 / r.stressScale0 : NAN;
    std::string text = fmt::format(
        "The synthesiser scales a vowel's movement away from rest by {} when it carries primary "
        "stress and by {} "
        "when it is unstressed: stressed vowels move {}x as far.",
        formatNumber(r.stressScale1), formatNumber(r.stressScale0), formatNumber(factor, 3));
    const auto* jaw = findMeasure(r.stress, "param:OPEN_JAW:mid");
    if (!jaw || jaw->groups.size() < 2 || jaw->pairs.empty())
        return text + " (The corpus has no fitted OPEN_JAW to compare.)";
    const auto& a = jaw->groups[0];
    const auto& b = jaw->groups[1];
    const auto& pair = jaw->pairs[0];
    return text + fmt::format(
                      " Fitted OPEN_JAW at the vowel's midpoint: AH0 {} ± {} (n = {}), AH1 {} ± {} "
                      "(n = {}); AH1/AH0 = {}; "
                      "Welch's t = {}, df = {}, p = {}; Cohen's d (AH0 − AH1) = {}.",
                      formatNumber(a.mean, 3), formatNumber(a.sd, 3), a.n, formatNumber(b.mean, 3),
                      formatNumber(b.sd, 3), b.n,
                      formatNumber(a.mean != 0 ? b.mean / a.mean : NAN, 3),
                      formatNumber(pair.welch.t, 3), formatNumber(pair.welch.df, 3),
                      pair.welch.p < 1e-4 ? fmt::format("{:.2e}", pair.welch.p)
                                          : formatNumber(pair.welch.p, 3),
                      formatNumber(pair.cohensD, 3));
}

// How well the aligner recovered Festival's timings.
std::string segmentationFinding(const pipeline::DemoResult& r) {
    const auto& p = r.phoneBoundaries;
    const auto& w = r.wordBoundaries;
    return fmt::format(
        "The corpus's segmentation is the {} aligner's, made from the audio and the prompts as a "
        "lab's recordings are segmented (prosodb segment); Festival's own timings, which the "
        "synthetic capture followed, are the truth it is scored against. Phone boundaries: {:.1f} "
        "% within 20 ms, {:.1f} % within 50 ms of {}, mean error {:.1f} ms; word boundaries: "
        "{:.1f} % and {:.1f} % of {}. (The speech is synthetic, so this measures recovery of "
        "known times, not accuracy on recordings: docs/segmentation.md has that.)",
        r.aligner, 100 * p.share(p.within20ms), 100 * p.share(p.within50ms), p.boundaries,
        1000 * p.meanAbsoluteError, 100 * w.share(w.within20ms), 100 * w.share(w.within50ms),
        w.boundaries);
}

// What the library's evaluation found, matching stress against the other stress.
std::string visemeFinding(const pipeline::DemoResult& r) {
    const auto& m = r.evaluationMatching.overall;
    const auto& o = r.evaluationOpposite.overall;
    return fmt::format(
        "A viseme library per phoneme and stress ({} groups) predicted each of {} words from a "
        "library built "
        "from the other words, through the synthesiser's coarticulation model and the fitted rig. "
        "Predicted "
        "against fitted parameters: RMS {} (vowels from their own stress's group) and {} (from the "
        "other "
        "stress's); against the measured markers: {} mm and {} mm, where the fit itself is {} mm "
        "from them.",
        r.visemes.groups.size(), r.evaluationMatching.words.size(),
        formatNumber(m.parameterRmsAll, 3), formatNumber(o.parameterRmsAll, 3),
        formatNumber(m.markerRmsMm, 3), formatNumber(o.markerRmsMm, 3),
        formatNumber(m.fitMarkerRmsMm, 3));
}

// The Euclidean distance in the (F1, F2) plane, Hz, of a group's mean from the vowel centroid.
double centroidDistance(const pipeline::DemoResult& r, const analysis::VowelGroup& g) {
    return std::hypot(g.meanF1 - r.vowelCentroidF1, g.meanF2 - r.vowelCentroidF2);
}

const analysis::VowelGroup* findVowelGroup(const pipeline::DemoResult& r,
                                           const std::string& label) {
    for (const auto& g : r.stressVowels.groups)
        if (g.label == label) return &g;
    return nullptr;
}

// AH0's and AH1's means against the corpus's vowel centroid, in one sentence.
std::string vowelFinding(const pipeline::DemoResult& r) {
    const analysis::VowelGroup* ah0 = findVowelGroup(r, "AH0");
    const analysis::VowelGroup* ah1 = findVowelGroup(r, "AH1");
    if (!ah0 || !ah1 || !std::isfinite(r.vowelCentroidF1))
        return "The corpus has no AH0 and AH1 tokens with F1 and F2 to compare.";
    const double d0 = centroidDistance(r, *ah0), d1 = centroidDistance(r, *ah1);
    return fmt::format(
        "F1 and F2 at the vowels' temporal midpoints (track fm, Praat's Burg method, formant "
        "ceiling {:g} Hz from the speaker's sex): AH0 F1 {:.0f} Hz, F2 {:.0f} Hz (n = {}); AH1 F1 "
        "{:.0f} Hz, "
        "F2 {:.0f} Hz (n = {}). The centroid of the corpus's vowel space (the mean of its {} "
        "vowels' means, each vowel once) is at F1 {:.0f} Hz, F2 {:.0f} Hz; AH0's mean is {:.0f} "
        "Hz from it, AH1's {:.0f} Hz: {}.",
        r.formantCeiling, ah0->meanF1, ah0->meanF2, ah0->n, ah1->meanF1, ah1->meanF2, ah1->n,
        r.centroidVowels, r.vowelCentroidF1, r.vowelCentroidF2, d0, d1,
        d0 < d1 ? "the unstressed vowel is the more central, as vowel reduction predicts"
                : "the unstressed vowel is NOT the more central here");
}

void writeRows(const fs::path& file, const std::vector<std::vector<std::string>>& rows) {
    std::ofstream out = openFile(file);
    for (const auto& row : rows) writeDelimitedLine(out, row, Delimited::kCsv);
}

}  // namespace

fs::path writeDemoReport(const pipeline::DemoResult& r) {
    fs::create_directories(r.reportDir);
    std::vector<std::pair<std::string, std::string>> files;  // (file, what it is)
    // Room for every file up front: besides saving the moves, it keeps g++ 12 from a false
    // -Warray-bounds on the first emplace_back into the empty vector (seen after an unrelated
    // change to the inlining of the comparison headers).
    files.reserve(32);
    std::vector<analysis::ComparisonGroup> groups;
    for (const auto& g : r.stress.groups) groups.push_back({g.label, g.eql});
    const auto synthetic = analysis::syntheticPartOf(r.corpus, groups, {}, r.stress);

    {
        std::ofstream out = openFile(r.reportDir / "ah0_vs_ah1.csv");
        for (const auto& row : comparisonRows(r.stress, synthetic))
            writeDelimitedLine(out, row, Delimited::kCsv);
        files.emplace_back("ah0_vs_ah1.csv",
                           "AH0 vs AH1: every number of the comparison, one per row (tidy CSV)");
    }
    {
        std::ofstream out = openFile(r.reportDir / "ah0_vs_ah1.json");
        out << comparisonJson(r.stress, synthetic).dump(2) << '\n';
        files.emplace_back("ah0_vs_ah1.json", "AH0 vs AH1 as JSON");
    }
#ifdef PROSODB_COMPARE_PLOT
    const charts::ComparisonFigure figure = comparisonFigure(r.stress, synthetic);
    charts::writeFigure(figure, r.reportDir / "ah0_vs_ah1.png");
    charts::writeFigure(figure, r.reportDir / "ah0_vs_ah1.svg");
    files.emplace_back("ah0_vs_ah1.png",
                       "AH0 vs AH1: mean ± sd curves and the measures as bars (PNG)");
    files.emplace_back("ah0_vs_ah1.svg", "the same figure as SVG");
#endif
    {
        // Marked as prosodb visemes marks them: a note in the JSON, a column in the CSV.
        const std::optional<std::string> visemesNote = [&] {
            db::Corpus corpus = db::Corpus::open(r.corpus, db::OpenMode::kReadOnly);
            return analysis::visemeLibrarySyntheticNote(corpus, r.visemes);
        }();
        const nlohmann::json note = analysis::visemeSyntheticNoteJson(visemesNote);
        std::ofstream out = openFile(r.reportDir / "visemes.json");
        nlohmann::json library = analysis::visemeLibraryJson(r.visemes);
        library["synthetic_note"] = note;
        out << library.dump(2) << '\n';
        writeRows(r.reportDir / "visemes.csv",
                  analysis::withSyntheticColumn(analysis::visemeLibraryCsvRows(r.visemes),
                                                visemesNote.has_value()));
        files.emplace_back("visemes.json",
                           "the viseme library per phoneme and stress (docs/viseme-library.md)");
        files.emplace_back("visemes.csv", "the same library as CSV");
        std::ofstream matching = openFile(r.reportDir / "visemes_evaluation.json");
        nlohmann::json evaluation = analysis::visemeEvaluationJson(r.evaluationMatching);
        evaluation["synthetic_note"] = note;
        matching << evaluation.dump(2) << '\n';
        writeRows(
            r.reportDir / "visemes_evaluation.csv",
            analysis::withSyntheticColumn(analysis::visemeEvaluationCsvRows(r.evaluationMatching),
                                          visemesNote.has_value()));
        writeRows(
            r.reportDir / "visemes_evaluation_opposite_stress.csv",
            analysis::withSyntheticColumn(analysis::visemeEvaluationCsvRows(r.evaluationOpposite),
                                          visemesNote.has_value()));
        files.emplace_back("visemes_evaluation.json",
                           "leave-one-word-out errors per word and per phoneme (JSON)");
        files.emplace_back("visemes_evaluation.csv", "the same as CSV");
        files.emplace_back("visemes_evaluation_opposite_stress.csv",
                           "the same with vowels predicted from the other stress's group");
    }
    {
        // As `prosodb vowels --format csv` writes it, with each group's distance to the centroid.
        std::ofstream out = openFile(r.reportDir / "vowels_ah.csv");
        writeDelimitedLine(out,
                           {"group", "n", "F1_mean", "F1_sd", "F2_mean", "F2_sd", "unit",
                            "normalisation", "at", "centroid_distance"},
                           Delimited::kCsv);
        for (const auto& g : r.stressVowels.groups)
            writeDelimitedLine(
                out,
                {g.label, std::to_string(g.n), dataNumber(g.meanF1), dataNumber(g.sdF1),
                 dataNumber(g.meanF2), dataNumber(g.sdF2), r.stressVowels.unit, "none", "mid",
                 dataNumber(centroidDistance(r, g))},
                Delimited::kCsv);
        files.emplace_back("vowels_ah.csv",
                           "AH0 and AH1: n, mean and sd of F1 and F2 (Hz), distance to the "
                           "corpus's vowel centroid");
    }
#ifdef PROSODB_COMPARE_PLOT
    const bool vowelChart = !r.stressVowels.tokens.empty();
    if (vowelChart) {
        charts::VowelFigureOptions options;
        options.title = fmt::format(
            "Vowel space of {}", db::Corpus::open(r.corpus, db::OpenMode::kReadOnly).meta().name);
        // The figure and size `prosodb vowels --plot` draws.
        const charts::ComparisonFigure vowels = charts::vowelFigure(r.stressVowels, options);
        charts::writeFigure(vowels, r.reportDir / "vowels_ah.png", {1800, 1500, 300});
        charts::writeFigure(vowels, r.reportDir / "vowels_ah.svg", {1800, 1500, 300});
        files.emplace_back("vowels_ah.png",
                           "AH0 and AH1 in the F2-F1 plane: tokens, 2-sd ellipses, means (PNG)");
        files.emplace_back("vowels_ah.svg", "the same vowel chart as SVG");
    }
#endif
    {
        std::ofstream out = openFile(r.reportDir / "stages.csv");
        writeDelimitedLine(out, {"stage", "seconds", "summary"}, Delimited::kCsv);
        for (const auto& s : r.stages)
            writeDelimitedLine(out, {s.name, dataNumber(s.seconds), s.summary}, Delimited::kCsv);
        files.emplace_back("stages.csv", "how long each stage took (wall clock)");
    }

    const fs::path index = r.reportDir / "index.html";
    std::ofstream out = openFile(index);
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>prosodb demo "
           "report</title>\n"
           "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;line-height:1.4}"
           "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.2em "
           ".6em;text-align:left}"
           ".synthetic{background:#fff3cd;border:1px solid "
           "#e0c060;padding:.6em}</style></head><body>\n"
           "<h1>prosodb demo: the thesis's prosody corpus</h1>\n"
           "<p class=\"synthetic\"><b>The motion capture of this corpus is SYNTHETIC.</b> It was "
           "made by prosodb's "
           "synthesiser (Cohen–Massaro coarticulation over viseme targets, rendered through the "
           "default face rig, "
           "with head motion, a rigid reference object, marker noise and dropouts) from Festival's "
           "phoneme timings. "
           "The speech is Festival's (kal_diphone), not a recording. The effects below are the "
           "synthesiser's, "
           "recovered by the same analysis a recorded corpus would get.</p>\n";
    out << fmt::format(
        "<p>Corpus: <code>{}</code>: {} bundles, {} motion-capture takes, {} fits.</p>\n",
        html(r.corpus.string()), r.bundles, r.takes, r.fits);
    out << "<h2>Segmentation</h2>\n<p>" << html(segmentationFinding(r)) << "</p>\n";
    out << "<h2>AH0 vs AH1</h2>\n<p>" << html(stressFinding(r)) << "</p>\n";
#ifdef PROSODB_COMPARE_PLOT
    out << "<p><img src=\"ah0_vs_ah1.png\" alt=\"AH0 vs AH1 curves and measures\" "
           "style=\"max-width:100%\"></p>\n";
#endif
    out << "<h2>Vowel space: AH0 and AH1</h2>\n<p>" << html(vowelFinding(r)) << "</p>\n";
#ifdef PROSODB_COMPARE_PLOT
    if (vowelChart)
        out << "<p><img src=\"vowels_ah.png\" alt=\"AH0 and AH1 vowel chart\" "
               "style=\"max-width:36em\"></p>\n";
#endif
    out << "<table><tr><th>group</th><th>n</th><th>F1 mean (Hz)</th><th>F1 sd</th><th>F2 mean "
           "(Hz)</th><th>F2 sd</th><th>distance to the vowel centroid (Hz)</th></tr>\n";
    auto hz = [](double v) { return std::isfinite(v) ? fmt::format("{:.0f}", v) : "–"; };
    for (const auto& g : r.stressVowels.groups)
        out << fmt::format(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
            "</tr>\n",
            html(g.label), g.n, hz(g.meanF1), hz(g.sdF1), hz(g.meanF2), hz(g.sdF2),
            hz(centroidDistance(r, g)));
    out << fmt::format(
        "<tr><td>centroid</td><td>{} vowels</td><td>{}</td><td></td><td>{}</td><td></td>"
        "<td></td></tr>\n</table>\n",
        r.centroidVowels, hz(r.vowelCentroidF1), hz(r.vowelCentroidF2));
    out << "<h2>Viseme library</h2>\n<p>" << html(visemeFinding(r)) << "</p>\n";
    out << "<h2>Files</h2>\n<ul>\n";
    for (const auto& [file, what] : files) {
        out << fmt::format("<li><a href=\"{0}\">{0}</a>: {1}</li>\n", html(file), html(what));
    }
    out << "</ul>\n<h2>Stages</h2>\n<table><tr><th>stage</th><th>seconds</th><th>what it "
           "did</th></tr>\n";
    for (const auto& s : r.stages) {
        out << fmt::format("<tr><td>{}</td><td>{:.1f}</td><td>{}</td></tr>\n", html(s.name),
                           s.seconds, html(s.summary));
    }
    out << "</table>\n</body></html>\n";
    if (!out) throw Error(ErrorKind::kIo, index.string(), "cannot write the file");
    return index;
}

}  // namespace prosodb::cli
