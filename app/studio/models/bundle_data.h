// app/studio/models/bundle_data.h: everything the signal view shows of one bundle, read in one go.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "schema/hierarchy.h"
#include "schema/session.h"
#include "schema/track.h"

namespace prosodb::studio {

struct BundleData {
    schema::Bundle bundle;
    schema::HierarchyDef definitions;
    schema::Annotation annotation;
    std::vector<float> mono;  // The channels' mean, in [-1, 1]; empty when the media is unreadable.
    std::vector<schema::Track> tracks;  // Every stored track (f0, intensity, SSFF ones).
    std::string mediaWarning;  // Empty when the audio was read; else what is wrong with it.

    const schema::Track* track(const std::string& name) const;
};

// Reads the bundle's annotation, tracks and audio (the file beside the corpus, or the
// embedded bytes). A missing or changed media file is not an error: the data comes back
// without samples and with mediaWarning saying why. kNotFound for an unknown bundle.
BundleData loadBundle(db::Corpus& corpus, schema::RowId bundleId);

}  // namespace prosodb::studio
