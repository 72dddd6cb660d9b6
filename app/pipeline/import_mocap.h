// app/pipeline/import_mocap.h: C3D and TRC files into a corpus as motion-capture takes of a bundle.
#pragma once

#include <filesystem>
#include <string>

#include "db/corpus.h"
#include "schema/mocap.h"

namespace prosodb::pipeline {

struct MocapImportOptions {
    std::string bundle;   // Required: the bundle the take belongs to.
    std::string session;  // Empty: the bundle is looked for in every session and must be unique.
    double offset = 0.0;  // Seconds on the bundle's time axis of the take's first frame.
    std::string name;     // Empty: the file's stem.
};

// Reads a C3D or TRC file (told apart by their first bytes, not the extension) as a take
// in mm: units "mm", "cm", "m" and "in" are converted; frame rate, marker names and validity
// come from the file. Not stored: bundleId is 0. kParse for a file of neither format or a
// damaged one (naming the byte or line), kUnsupported for other units.
schema::MocapTake readMocapFile(const std::filesystem::path& file);

// Reads the file and stores it as a take of the bundle in one transaction (a failure leaves
// the corpus unchanged). kNotFound for an unknown bundle, kConflict when the name is taken or
// the bundle name is found in several sessions without --session, kInvalidArgument for a
// non-finite offset or an empty bundle name.
schema::MocapTake importMocap(db::Corpus& corpus,
                              const std::filesystem::path& file,
                              const MocapImportOptions& options);

// The bundle named `bundle` in `session`, or in any session when `session` is empty.
// kNotFound when there is none, kConflict when the name is in several sessions.
schema::Bundle findBundle(db::Corpus& corpus,
                          const std::string& session,
                          const std::string& bundle);

}  // namespace prosodb::pipeline
