// app/pipeline/export_textgrid.cpp: levels to tiers, sample positions to seconds that read back.
#include "app/pipeline/export_textgrid.h"

#include <cmath>
#include <map>
#include <system_error>

#include <fmt/format.h>

#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "importers/textgrid.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

double timeOf(std::int64_t sample, double rate) {
    double t = static_cast<double>(sample) / rate;
    while (static_cast<std::int64_t>(std::floor(t * rate)) < sample)
        t = std::nextafter(t, INFINITY);
    return t;
}

struct Span {
    std::int64_t begin = 0;  // First sample.
    std::int64_t end = 0;    // One past the last.
    const schema::Item* item = nullptr;
};

importers::TextGridTier intervalTier(const std::string& name,
                                     const std::string& attribute,
                                     const std::vector<Span>& spans,
                                     std::int64_t samples,
                                     double rate) {
    importers::TextGridTier tier;
    tier.name = name;
    tier.xmax = timeOf(samples, rate);
    std::int64_t at = 0;
    for (const Span& s : spans) {
        if (s.begin > at) tier.intervals.push_back({timeOf(at, rate), timeOf(s.begin, rate), ""});
        const std::string* label = s.item->label(attribute);
        tier.intervals.push_back(
            {timeOf(s.begin, rate), timeOf(s.end, rate), label ? *label : std::string()});
        at = s.end;
    }
    if (at < samples) tier.intervals.push_back({timeOf(at, rate), tier.xmax, ""});
    return tier;
}

importers::TextGrid gridOf(const schema::Annotation& annotation,
                           const schema::HierarchyDef& def,
                           const schema::Bundle& bundle) {
    std::map<std::string, std::vector<const schema::Item*>> byLevel;
    for (const schema::Item& item : annotation.items) byLevel[item.level].push_back(&item);
    const double rate = bundle.sampleRate;
    const std::int64_t samples = bundle.samples;
    importers::TextGrid grid;
    grid.xmax = timeOf(samples, rate);
    for (const schema::LevelDef& level : def.levels) {
        const auto& items = byLevel[level.name];
        if (level.type == schema::LevelType::kEvent) {
            for (const schema::AttributeDef& a : level.attributes) {
                importers::TextGridTier tier;
                tier.interval = false;
                tier.name = a.name;
                tier.xmax = grid.xmax;
                for (const schema::Item* item : items) {
                    const std::string* label = item->label(a.name);
                    tier.points.push_back({timeOf(item->samplePoint.value_or(0), rate),
                                           label ? *label : std::string()});
                }
                grid.tiers.push_back(std::move(tier));
            }
            continue;
        }
        std::vector<Span> spans;
        for (const schema::Item* item : items) {
            Span s;
            s.item = item;
            if (level.type == schema::LevelType::kSegment && item->sampleStart && item->sampleDur) {
                s.begin = *item->sampleStart;
                s.end = *item->sampleStart + *item->sampleDur + 1;
            } else if (item->derivedStart && item->derivedEnd) {
                s.begin = *item->derivedStart;
                s.end = *item->derivedEnd + 1;
            } else {
                continue;
            }
            // Items sharing a segment (MANY_TO_MANY links) overlap; a tier cannot, so the later
            // one starts where the earlier ends, and is left out only when nothing remains.
            if (!spans.empty() && s.begin < spans.back().end) s.begin = spans.back().end;
            if (s.begin >= s.end) continue;
            spans.push_back(s);
        }
        for (const schema::AttributeDef& a : level.attributes)
            grid.tiers.push_back(intervalTier(a.name, a.name, spans, samples, rate));
    }
    return grid;
}

}  // namespace

std::size_t exportTextGrids(db::Corpus& corpus, const fs::path& dir) {
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    const bool perSession = corpus.sessions().sessions().size() > 1;
    std::size_t files = 0;
    for (const schema::Bundle& bundle : corpus.sessions().bundles()) {
        const fs::path folder = perSession ? dir / bundle.sessionName : dir;
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec)
            throw Error(ErrorKind::kIo, folder.string(), "cannot create folder: " + ec.message());
        importers::writeTextGrid(folder / (bundle.name + ".TextGrid"),
                                 gridOf(corpus.hierarchy().readAnnotation(bundle.id), def, bundle));
        ++files;
    }
    return files;
}

}  // namespace prosodb::pipeline
