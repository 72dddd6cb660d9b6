// app/pipeline/phone_labels.h: phoneme timings for the synthesiser from a TextGrid, a .lab file or
// a corpus bundle's Phoneme level.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "db/corpus.h"
#include "fitting/coarticulation.h"

namespace prosodb::pipeline {

// Phoneme segments in time order with their stress digits split off (fitting::phoneSegment).
// Gaps between labelled segments become rest segments with an empty label, so the result
// tiles its span. Labels are not checked against a viseme table here.
struct PhoneLabels {
    std::vector<fitting::PhoneSegment> segments;
    std::string source;  // "file.TextGrid tier phones", "corpus bundle 0000/about".
    // Where each segment came from ("file:line", "tier phones interval 3"), "" for filled gaps.
    std::vector<std::string> origins;
};

// The phoneme tier of a TextGrid: the interval tier named Phoneme, Phonemes, phones or phone
// (any case), else the only interval tier. kIo / kParse "file:line" from the TextGrid reader;
// kInvalidArgument naming the file and the tiers it has when no tier qualifies or it has no
// interval with text.
PhoneLabels readTextGridPhones(const std::filesystem::path& file);

// The Phoneme level of bundle `bundle` (in `session`, or in any session when empty): each
// item's samples converted with the bundle's rate, start = sampleStart / rate and end =
// (sampleStart + sampleDur + 1) / rate; items of an ITEM level (the thesis's Phoneme above
// Phonetic) use their derived span (derivedStart, derivedEnd) instead. Items without times
// are skipped. kNotFound for an unknown bundle or no Phoneme level, kInvalidArgument when the
// level has no timed items.
PhoneLabels readBundlePhones(db::Corpus& corpus,
                             const std::string& session,
                             const std::string& bundle);

// An ESPS/EMU .lab file (importers/lab_file.h): each mark ends the segment it labels, the
// first mark only starts the first segment, a later "H#" ends a gap. Times are seconds.
// Origins are "file:line". kIo / kParse "file:line" from the reader, kParse "file:line" for
// a segment that ends where it starts, kInvalidArgument for no labelled segment.
PhoneLabels readLabPhones(const std::filesystem::path& file);

// A label file by its extension (any case): .TextGrid as readTextGridPhones, .lab as
// readLabPhones; others are kUnsupported naming the file and the formats understood.
// From every source, upper-case labels are ARPAbet ("AH1"); lower-case ones that are
// Festival radio phones ("ax", "el", "pau") are mapped to ARPAbet (two-phone ones such as
// el → AH0 L share their interval; radio vowels other than the reduced ax stay unmarked for
// stress); pauses become rest.
PhoneLabels readPhoneLabels(const std::filesystem::path& file);

// Checks every segment against the model: kInvalidArgument naming the segment's origin,
// label and times for an unknown phoneme or bad times (see Coarticulation::scaledTargets).
void checkPhoneLabels(const PhoneLabels& labels, const fitting::Coarticulation& model);

}  // namespace prosodb::pipeline
