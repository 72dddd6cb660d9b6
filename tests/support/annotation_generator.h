// tests/support/annotation_generator.h: synthetic annotations in the thesis's hierarchy.
#pragma once

#include <cstdint>

#include "schema/hierarchy.h"

namespace prosodb::testing {

// One bundle's annotation of exactly `items` items (>= 6) over the thesis hierarchy: about
// 1 utterance, items/250 phrases, items/25 words, items/10 syllables, and the rest split
// evenly between phonemes and phonetic segments (each phoneme linked to one segment), each
// item linked to one parent on the level above, labelled, with segments of `segmentSamples`
// samples back to back from sample 0 (one sample apart, as emuDB writes them).
schema::Annotation thesisAnnotation(std::int64_t items, std::int64_t segmentSamples = 100);

}  // namespace prosodb::testing
