// tests/support/include_rules.h: the include rules of DESIGN.md §2 as a check over a source tree.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace prosodb::testing {

// One include that breaks a rule: "db/corpus.cpp:12: ..." when printed.
struct IncludeViolation {
    std::string file;  // Relative to the tree's root, with '/'.
    int line = 0;      // 1-based.
    std::string include;
    std::string rule;  // Why it is not allowed, in a sentence.
};

// Every .h and .cpp under root's schema, dsp, fitting, db, importers, app and tests folders,
// checked against these rules:
// - layers: a file includes project headers only of the layers its own may depend on
//   (schema < dsp, fitting, db, importers < app/platform < app/analysis < app/pipeline <
//   app/charts < app/cli, app/studio; dsp, fitting, db and importers never include each other;
//   charts includes no pipeline; the CLI never includes the studio, nor the studio the CLI);
//   tests may include any layer;
// - internals: `<layer>/internal/` headers only from the same layer, its tests
//   (tests/<layer>/), the fuzzers and the benchmarks;
// - third parties: sqlite3.h only in db, fftw3.h only in dsp, sndfile.h only in importers,
//   each in sources or internal headers, never public ones; Qt only in app/charts and
//   app/studio (and their tests and benchmarks); Eigen never in schema, dsp, db or importers;
//   nlohmann-json in no public header of schema, dsp, fitting, db or importers;
// - project includes are root-relative ("db/corpus.h", never "corpus.h" or "../x.h").
// Files are returned in path order, includes in line order. kIo-free: unreadable files are skipped.
std::vector<IncludeViolation> checkIncludeRules(const std::filesystem::path& root);

// "file:line: #include <include>: rule".
std::string describe(const IncludeViolation& violation);

}  // namespace prosodb::testing
