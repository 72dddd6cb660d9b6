// app/pipeline/phone_labels.cpp: phoneme tiers and levels as timed segments with rest-filled gaps.
#include "app/pipeline/phone_labels.h"

#include <algorithm>
#include <cctype>
#include <optional>

#include <fmt/format.h>

#include "app/pipeline/import_mocap.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/arpabet.h"
#include "importers/lab_file.h"
#include "importers/textgrid.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

constexpr double kGap =
    1e-6;  // Seconds: a smaller gap between two segments is rounding, not a pause.

void push(PhoneLabels& out, fitting::PhoneSegment segment, const std::string& origin) {
    if (!out.segments.empty() && segment.start > out.segments.back().end + kGap) {
        out.segments.push_back(
            fitting::PhoneSegment{"", out.segments.back().end, segment.start, -1});
        out.origins.emplace_back();
    }
    out.segments.push_back(std::move(segment));
    out.origins.push_back(origin);
}

bool allLower(std::string_view s) {
    return !s.empty() &&
           std::none_of(s.begin(), s.end(), [](unsigned char c) { return std::isupper(c); });
}

// A label as segments: ARPAbet ("AH1", "B") as it is; Festival's lower-case radio phones
// ("ax", "el", "pau") through importers::festivalToArpabet, a phone that stands for two
// (el → AH0 L) sharing the interval equally. Radio vowels carry no stress of their own, so
// they stay unmarked, except the reduced ones (ax → AH0) which are unstressed whatever the
// syllable.
void add(PhoneLabels& out,
         const std::string& label,
         double start,
         double end,
         const std::string& origin) {
    fitting::PhoneSegment plain = fitting::phoneSegment(label, start, end);
    if (allLower(plain.label) && plain.stress < 0) {
        if (importers::isFestivalPause(plain.label)) {
            plain.label.clear();
            push(out, std::move(plain), origin);
            return;
        }
        const auto stressed = importers::festivalToArpabet(plain.label, 1);
        const auto unstressed = importers::festivalToArpabet(plain.label, 0);
        if (stressed && unstressed && !stressed->empty()) {
            const double step = (end - start) / static_cast<double>(stressed->size());
            for (std::size_t i = 0; i < stressed->size(); ++i) {
                const auto& phone = (*stressed)[i];
                fitting::PhoneSegment s;
                s.label = std::string(
                    importers::arpabetPhonemes()[static_cast<std::size_t>(phone.phoneme)]);
                s.start = start + step * static_cast<double>(i);
                s.end = i + 1 == stressed->size() ? end : start + step * static_cast<double>(i + 1);
                s.stress = phone.stress == (*unstressed)[i].stress ? phone.stress : -1;
                push(out, std::move(s), origin);
            }
            return;
        }
    }
    push(out, std::move(plain), origin);
}

}  // namespace

PhoneLabels readTextGridPhones(const std::filesystem::path& file) {
    const importers::TextGrid grid = importers::readTextGrid(file);
    const importers::TextGridTier* tier = nullptr;
    std::vector<const importers::TextGridTier*> intervalTiers;
    std::string names;
    for (const auto& t : grid.tiers) {
        names += (names.empty() ? "" : ", ") + fmt::format("\"{}\"", t.name);
        if (!t.interval) continue;
        intervalTiers.push_back(&t);
        const std::string n = lower(t.name);
        if (!tier && (n == "phoneme" || n == "phonemes" || n == "phones" || n == "phone"))
            tier = &t;
    }
    if (!tier && intervalTiers.size() == 1) tier = intervalTiers.front();
    if (!tier)
        throw schema::Error(
            schema::ErrorKind::kInvalidArgument, file.string(),
            fmt::format(
                "no phoneme tier: expected an interval tier named Phoneme or phones (tiers: {})",
                names.empty() ? "none" : names));
    PhoneLabels out;
    out.source = fmt::format("{} tier \"{}\"", file.string(), tier->name);
    bool text = false;
    for (std::size_t i = 0; i < tier->intervals.size(); ++i) {
        const auto& interval = tier->intervals[i];
        if (interval.xmax <= interval.xmin)
            continue;  // Praat keeps zero-length intervals; they shape nothing.
        add(out, interval.text, interval.xmin, interval.xmax,
            fmt::format("{}: tier \"{}\" interval {}", file.string(), tier->name, i + 1));
        text = text || !fitting::phoneSegment(interval.text, 0, 1).label.empty();
    }
    if (!text)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            fmt::format("tier \"{}\" has no labelled interval", tier->name));
    return out;
}

PhoneLabels readBundlePhones(db::Corpus& corpus,
                             const std::string& session,
                             const std::string& bundleName) {
    const schema::Bundle bundle = findBundle(corpus, session, bundleName);
    const std::string where = fmt::format("bundle {}/{}", bundle.sessionName, bundle.name);
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    if (!def.findLevel("Phoneme"))
        throw schema::Error(schema::ErrorKind::kNotFound, where, "the corpus has no Phoneme level");
    std::vector<schema::Item> items = corpus.hierarchy().items(bundle.id, "Phoneme");
    std::sort(items.begin(), items.end(),
              [](const schema::Item& a, const schema::Item& b) { return a.seqIdx < b.seqIdx; });
    PhoneLabels out;
    out.source = "corpus " + where + " level Phoneme";
    for (const schema::Item& item : items) {
        // A SEGMENT level has its own times; an ITEM level (the thesis's Phoneme, above Phonetic)
        // spans its time-bearing descendants, first to last sample.
        std::optional<std::int64_t> first = item.sampleStart, last;
        if (item.sampleStart && item.sampleDur) {
            last = *item.sampleStart + *item.sampleDur;
        } else {
            first = item.derivedStart;
            last = item.derivedEnd;
        }
        if (!first || !last) continue;
        const std::string* label = item.label("Phoneme");
        const double start = static_cast<double>(*first) / bundle.sampleRate;
        const double end = static_cast<double>(*last + 1) / bundle.sampleRate;
        add(out, label ? *label : "", start, end,
            fmt::format("{} Phoneme item {}", where, item.localId));
    }
    if (out.segments.empty())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, where,
                            "the Phoneme level has no timed items");
    return out;
}

PhoneLabels readLabPhones(const std::filesystem::path& file) {
    const importers::LabFile lab = importers::readLabFile(file);
    PhoneLabels out;
    out.source = file.string();
    if (lab.lines.size() < 2)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "a .lab file needs a start mark and at least one segment's end mark");
    bool text = false;
    for (std::size_t i = 1; i < lab.lines.size(); ++i) {
        const importers::LabLine& mark = lab.lines[i];
        const double start = lab.lines[i - 1].time, end = mark.time;
        const std::string origin = fmt::format("{}:{}", file.string(), mark.lineNumber);
        if (!(end > start))
            throw schema::Error(
                schema::ErrorKind::kParse, origin,
                fmt::format("segment \"{}\" ends at {} s, where it starts", mark.label, end));
        // EMU's convention: a later "H#" ends a gap, not a segment.
        add(out, mark.label == "H#" ? std::string() : mark.label, start, end, origin);
        text = text || !out.segments.back().label.empty();
    }
    if (!text)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "no labelled segment");
    return out;
}

PhoneLabels readPhoneLabels(const std::filesystem::path& file) {
    const std::string ext = lower(file.extension().string());
    if (ext == ".textgrid") return readTextGridPhones(file);
    if (ext == ".lab") return readLabPhones(file);
    throw schema::Error(
        schema::ErrorKind::kUnsupported, file.string(),
        "label files are Praat TextGrids (.TextGrid) or ESPS/EMU label files (.lab); use "
        "--corpus/--bundle for a corpus bundle");
}

void checkPhoneLabels(const PhoneLabels& labels, const fitting::Coarticulation& model) {
    for (std::size_t i = 0; i < labels.segments.size(); ++i) {
        const fitting::PhoneSegment& s = labels.segments[i];
        const std::string& origin = labels.origins[i].empty() ? labels.source : labels.origins[i];
        const auto bad = [&](const std::string& what) {
            return schema::Error(
                schema::ErrorKind::kInvalidArgument, origin,
                fmt::format("\"{}\" ({:.4f}-{:.4f} s): {}", s.label, s.start, s.end, what));
        };
        if (!model.find(s.label))
            throw bad("no viseme for this phoneme in the viseme-target table");
        if (!(s.end > s.start)) throw bad("it does not end after it starts");
        if (i > 0 && s.start < labels.segments[i - 1].end - 1e-6)
            throw bad(fmt::format("it starts before the previous segment ends ({:.4f} s)",
                                  labels.segments[i - 1].end));
    }
}

}  // namespace prosodb::pipeline
