// app/cli/demo_report.h: the demo's report folder: comparison CSV/JSON/PNG/SVG, stage timings and
// an index page.
#pragma once

#include <filesystem>

#include "app/pipeline/demo.h"

namespace prosodb::cli {

// Writes result.reportDir/{index.html, stages.csv, ah0_vs_ah1.csv, ah0_vs_ah1.json, vowels_ah.csv,
// visemes.json, visemes.csv, visemes_evaluation.json, visemes_evaluation.csv,
// visemes_evaluation_opposite_stress.csv} and, in a build with the charts library,
// ah0_vs_ah1.png and .svg and the vowel chart of AH0 and AH1 vowels_ah.png and .svg (when they
// have tokens with F1 and F2); returns the index page's path. The page shows the vowel chart with
// its table and each group's distance to the corpus's vowel centroid. What of them comes from
// synthetic takes is marked as prosodb compare and prosodb visemes mark it (a synthetic_note in the
// JSON, a synthetic column in the CSV, the figure's titles). kIo when a file cannot be written.
std::filesystem::path writeDemoReport(const pipeline::DemoResult& result);

}  // namespace prosodb::cli
