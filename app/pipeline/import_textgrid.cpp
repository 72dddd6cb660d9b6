// app/pipeline/import_textgrid.cpp: tiers to levels, intervals to samples, containment to links.
#include "app/pipeline/import_textgrid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/analysis/phoneme_coverage.h"
#include "app/pipeline/aligner_annotation.h"
#include "app/pipeline/festival_run.h"
#include "app/pipeline/media_check.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "importers/audio_file.h"
#include "importers/file_hash.h"
#include "importers/textgrid.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

struct Target {
    std::string level;
    std::string attribute;
};

// An item with the span (in samples, end exclusive) used to find containment.
struct Placed {
    schema::Item item;
    std::int64_t begin = 0;
    std::int64_t end = 0;
};

// Plain floor, no tolerance: it is what converted the ae legacy TextGrids into the ae emuDB
// (1.13 s × 20000 Hz gives sample 22599 there), and the TextGrid export writes times that floor
// back onto their own sample.
std::int64_t sampleFloor(double seconds, double rate) {
    return static_cast<std::int64_t>(std::floor(seconds * rate));
}

std::map<std::string, Target> parseTierMap(const std::vector<std::string>& specs,
                                           const schema::HierarchyDef& def) {
    std::map<std::string, Target> out;
    for (const std::string& spec : specs) {
        const std::size_t eq = spec.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
            throw Error(ErrorKind::kInvalidArgument, "--tier " + spec,
                        "expected TIER=LEVEL or TIER=LEVEL:ATTRIBUTE");
        }
        std::string rhs = spec.substr(eq + 1);
        Target t;
        const std::size_t colon = rhs.find(':');
        t.level = rhs.substr(0, colon);
        t.attribute = colon == std::string::npos ? t.level : rhs.substr(colon + 1);
        const schema::LevelDef* level = def.findLevel(t.level);
        if (!level)
            throw Error(ErrorKind::kInvalidArgument, "--tier " + spec,
                        fmt::format("the corpus has no level {}", t.level));
        bool known = false;
        for (const auto& a : level->attributes) known |= a.name == t.attribute;
        if (!known)
            throw Error(ErrorKind::kInvalidArgument, "--tier " + spec,
                        fmt::format("level {} has no attribute {}", t.level, t.attribute));
        out[spec.substr(0, eq)] = t;
    }
    return out;
}

std::optional<Target> defaultTarget(const std::string& tier, const schema::HierarchyDef& def) {
    if (def.findLevel(tier)) return Target{tier, tier};
    for (const auto& level : def.levels) {
        for (const auto& a : level.attributes) {
            if (a.name == tier) return Target{level.name, tier};
        }
    }
    return std::nullopt;
}

// Characters EQL gives a meaning of its own (db/schema_editor.cpp refuses them in new names).
constexpr const char* kTierNameReserved = "=!~&^#|[](),:\"' \t\n\r";

// The level a tier makes under --create-levels: its name with what EQL could not name replaced
// by '_', and "_<k>" for the k-th tier of that name in one file.
std::string createdLevelName(const std::string& tier, int occurrence) {
    std::string name = tier.empty() ? std::string("tier") : tier;
    for (char& c : name) {
        if (std::strchr(kTierNameReserved, c) != nullptr) c = '_';
    }
    for (std::size_t at = name.find("->"); at != std::string::npos; at = name.find("->"))
        name[at + 1] = '_';
    return occurrence > 1 ? fmt::format("{}_{}", name, occurrence) : name;
}

// Where the occurrence-th tier of this name in a file goes: the --tier map (first one only),
// the level or attribute of its name, a level --create-levels made for it; nullopt for none.
std::optional<Target> tierTarget(const std::string& tier,
                                 int occurrence,
                                 const schema::HierarchyDef& def,
                                 const std::map<std::string, Target>& explicitMap) {
    if (occurrence == 1) {
        if (auto it = explicitMap.find(tier); it != explicitMap.end()) return it->second;
        if (auto t = defaultTarget(tier, def)) return t;
    }
    const std::string created = createdLevelName(tier, occurrence);
    if (def.findLevel(created)) return Target{created, created};
    if (occurrence > 1) return defaultTarget(tier, def);
    return std::nullopt;
}

// Per tier of the grid, in order: its target.
std::vector<std::optional<Target>> gridTargets(const importers::TextGrid& grid,
                                               const schema::HierarchyDef& def,
                                               const std::map<std::string, Target>& explicitMap) {
    std::map<std::string, int> seen;
    std::vector<std::optional<Target>> out;
    for (const importers::TextGridTier& tier : grid.tiers)
        out.push_back(tierTarget(tier.name, ++seen[tier.name], def, explicitMap));
    return out;
}

// The levels --create-levels adds for the grids' tiers that have none (appended to `def` and
// `created`), or, without it, the names of those tiers (in `unmatched`).
void planTierLevels(const importers::TextGrid& grid,
                    bool create,
                    const std::map<std::string, Target>& explicitMap,
                    schema::HierarchyDef& def,
                    std::vector<schema::LevelDef>& created,
                    std::vector<std::string>& unmatched) {
    std::map<std::string, int> seen;
    for (const importers::TextGridTier& tier : grid.tiers) {
        const int occurrence = ++seen[tier.name];
        const std::optional<Target> target = tierTarget(tier.name, occurrence, def, explicitMap);
        const std::string name = createdLevelName(tier.name, occurrence);
        // A second tier of a name goes to a level of its own, when there may be one.
        const bool needed = !target || (create && occurrence > 1 && !def.findLevel(name));
        if (!needed) continue;
        if (!create) {
            if (std::find(unmatched.begin(), unmatched.end(), tier.name) == unmatched.end())
                unmatched.push_back(tier.name);
            continue;
        }
        schema::LevelDef level{
            name, tier.interval ? schema::LevelType::kSegment : schema::LevelType::kEvent, {}};
        level.attributes.push_back({name, {}, {}});
        def.levels.push_back(level);
        created.push_back(std::move(level));
    }
}

fs::path audioFor(const fs::path& grid, const std::vector<fs::path>& audio) {
    for (const fs::path& a : audio) {
        if (a.stem() == grid.stem()) return a;
    }
    return grid.parent_path() / (grid.stem().string() + ".wav");
}

schema::RowId sessionId(db::Corpus& corpus, const std::string& name) {
    if (auto s = corpus.sessions().findSession(name)) return s->id;
    schema::Session s;
    s.name = name;
    return corpus.sessions().addSession(s);
}

schema::Bundle gridBundleFor(db::Corpus& corpus,
                             schema::RowId session,
                             const std::string& sessionName,
                             const fs::path& grid,
                             const TextGridImportOptions& options,
                             bool& created) {
    const std::string name = grid.stem().string();
    if (auto b = corpus.sessions().findBundle(sessionName, name)) {
        created = false;
        return *b;
    }
    const fs::path media = audioFor(grid, options.audio);
    std::error_code ec;
    if (!fs::exists(media, ec)) {
        throw Error(
            ErrorKind::kNotFound, grid.string(),
            fmt::format(
                "session {} has no bundle {} and there is no audio {} (give it with --audio)",
                sessionName, name, media.string()));
    }
    std::vector<std::uint8_t> unused;
    schema::Bundle b = bundleFromMedia(media, corpus.mediaRoot(), false, unused);
    b.sessionId = session;
    b.name = name;
    b.id = corpus.sessions().addBundle(b);
    created = true;
    return b;
}

bool hasThesisLevels(const schema::HierarchyDef& def) {
    try {
        requireThesisLevels(def, "import textgrid");
        return true;
    } catch (const Error&) {
        return false;
    }
}

// The grid's annotation under the corpus hierarchy, with links from containment.
schema::Annotation annotate(const importers::TextGrid& grid,
                            const schema::HierarchyDef& def,
                            double rate,
                            const std::vector<std::optional<Target>>& targets,
                            const std::string& where,
                            std::vector<std::string>& skipped) {
    std::map<std::string, std::vector<Placed>> byLevel;
    std::vector<std::pair<const importers::TextGridTier*, Target>> attributeTiers;
    std::int64_t nextId = 1;
    for (std::size_t t = 0; t < grid.tiers.size(); ++t) {
        const importers::TextGridTier& tier = grid.tiers[t];
        const std::optional<Target>& target = targets[t];
        if (!target) {
            skipped.push_back(tier.name);
            continue;
        }
        const schema::LevelDef& level = *def.findLevel(target->level);
        const std::string tierAt = fmt::format("{}: tier \"{}\"", where, tier.name);
        if (tier.interval == (level.type == schema::LevelType::kEvent)) {
            throw Error(ErrorKind::kInvalidArgument, tierAt,
                        fmt::format("is {} tier but level {} is {}",
                                    tier.interval ? "an interval" : "a point", level.name,
                                    schema::levelTypeName(level.type)));
        }
        if (target->attribute != level.name) {
            attributeTiers.emplace_back(&tier, *target);
            continue;
        }
        std::vector<Placed>& items = byLevel[level.name];
        if (!items.empty())
            throw Error(ErrorKind::kInvalidArgument, tierAt,
                        fmt::format("is the second tier for level {}", level.name));
        if (tier.interval) {
            for (std::size_t k = 0; k < tier.intervals.size(); ++k) {
                const importers::TextGridInterval& iv = tier.intervals[k];
                if (iv.text.empty()) continue;
                Placed p;
                p.begin = sampleFloor(iv.xmin, rate);
                p.end = sampleFloor(iv.xmax, rate);
                if (p.end <= p.begin) {
                    throw Error(ErrorKind::kParse, fmt::format("{} interval {}", tierAt, k + 1),
                                fmt::format("from {} s to {} s is shorter than one sample at {} Hz",
                                            iv.xmin, iv.xmax, rate));
                }
                if (level.type == schema::LevelType::kSegment) {
                    p.item.sampleStart = p.begin;
                    p.item.sampleDur = p.end - p.begin - 1;
                }
                p.item.labels.push_back({level.name, iv.text});
                items.push_back(std::move(p));
            }
        } else {
            for (const importers::TextGridPoint& pt : tier.points) {
                Placed p;
                p.begin = std::llround(pt.time * rate);
                p.end = p.begin + 1;
                p.item.samplePoint = p.begin;
                p.item.labels.push_back({level.name, pt.mark});
                items.push_back(std::move(p));
            }
        }
        for (Placed& p : items) {
            p.item.level = level.name;
            p.item.localId = nextId++;
        }
    }
    auto containing = [](std::vector<Placed>& items, std::int64_t mid) -> Placed* {
        for (Placed& p : items) {
            if (p.begin <= mid && mid < p.end) return &p;
        }
        return nullptr;
    };
    for (const auto& entry : attributeTiers) {
        // Named, not structured bindings: clang 14 (the fuzz build) cannot capture those.
        const auto& tier = entry.first;
        const auto& target = entry.second;
        auto& items = byLevel[target.level];
        auto label = [&](std::int64_t mid, const std::string& text) {
            if (Placed* p = containing(items, mid))
                p->item.labels.push_back({target.attribute, text});
        };
        for (const auto& iv : tier->intervals) {
            if (!iv.text.empty())
                label((sampleFloor(iv.xmin, rate) + sampleFloor(iv.xmax, rate)) / 2, iv.text);
        }
        for (const auto& pt : tier->points) label(std::llround(pt.time * rate), pt.mark);
    }
    schema::Annotation out;
    for (const schema::LinkDef& link : def.links) {
        auto super = byLevel.find(link.superLevel);
        auto sub = byLevel.find(link.subLevel);
        if (super == byLevel.end() || sub == byLevel.end() ||
            def.findLevel(link.superLevel)->type == schema::LevelType::kEvent)
            continue;
        for (const Placed& child : sub->second) {
            if (const Placed* parent =
                    containing(super->second, (child.begin + child.end - 1) / 2)) {
                out.links.push_back({parent->item.localId, child.item.localId, {}});
            }
        }
    }
    for (const schema::LevelDef& level : def.levels) {
        for (Placed& p : byLevel[level.name]) out.items.push_back(std::move(p.item));
    }
    return out;
}

}  // namespace

TextGridImportSummary importTextGrids(db::Corpus& corpus,
                                      const std::vector<fs::path>& files,
                                      const TextGridImportOptions& options,
                                      const TextGridProgress& progress) {
    if (files.empty())
        throw Error(ErrorKind::kInvalidArgument, "import textgrid", "no files given");
    schema::HierarchyDef def = corpus.hierarchy().definitions();
    const std::map<std::string, Target> tierMap = parseTierMap(options.tierMap, def);
    TextGridImportSummary summary;
    const bool thesis = hasThesisLevels(def) && options.tierMap.empty();
    std::optional<importers::CmuDictionary> dictionary;
    const auto lexicon = [&]() -> const importers::CmuDictionary& {
        if (!dictionary) {
            dictionary = importers::CmuDictionary::read(options.dictionary.empty()
                                                            ? analysis::defaultCmuDictionaryPath()
                                                            : options.dictionary);
        }
        return *dictionary;
    };
    // Every file is read first, so that tiers without a level are refused (or their levels
    // made) before anything is written.
    struct Input {
        std::optional<importers::TextGrid> grid;
        std::optional<AlignerTranscript> aligned;
    };
    std::vector<Input> inputs;
    std::vector<schema::LevelDef> newLevels;
    std::vector<std::string> unmatched;
    for (const fs::path& file : files) {
        const bool partitur = file.extension() == ".par";
        if (partitur && !thesis) {
            throw Error(
                ErrorKind::kInvalidArgument, file.string(),
                "a Partitur file goes into a corpus with the thesis levels, without --tier");
        }
        Input& in = inputs.emplace_back();
        if (partitur) {
            in.aligned = alignerTranscript(importers::readPartitur(file));
        } else {
            in.grid = importers::readTextGrid(file);
            if (thesis) in.aligned = alignerTranscript(*in.grid);
            if (!in.aligned)
                planTierLevels(*in.grid, options.createLevels, tierMap, def, newLevels, unmatched);
        }
    }
    if (!unmatched.empty()) {
        std::vector<std::string> quoted;
        for (const std::string& t : unmatched) quoted.push_back(fmt::format("\"{}\"", t));
        throw Error(ErrorKind::kInvalidArgument, "import textgrid",
                    fmt::format("{} {} {} no level or attribute of the corpus; import with "
                                "--create-levels to make a level of each (SEGMENT for an "
                                "interval tier, EVENT for a point tier), or map them with --tier "
                                "TIER=LEVEL[:ATTRIBUTE]; nothing was imported",
                                unmatched.size() == 1 ? "tier" : "tiers", fmt::join(quoted, ", "),
                                unmatched.size() == 1 ? "matches" : "match"));
    }
    db::Transaction transaction = corpus.transaction();
    for (const schema::LevelDef& level : newLevels) {
        corpus.hierarchy().addLevel(level);
        summary.createdLevels.push_back(level);
    }
    const schema::RowId session = sessionId(corpus, options.session);
    for (std::size_t f = 0; f < files.size(); ++f) {
        const fs::path& file = files[f];
        const std::optional<importers::TextGrid>& grid = inputs[f].grid;
        const std::optional<AlignerTranscript>& aligned = inputs[f].aligned;
        bool created = false;
        const schema::Bundle bundle =
            gridBundleFor(corpus, session, options.session, file, options, created);
        const schema::Annotation annotation =
            aligned ? alignerAnnotation(*aligned, bundle.sampleRate, bundle.samples, lexicon(),
                                        file.string())
                    : annotate(*grid, def, bundle.sampleRate, gridTargets(*grid, def, tierMap),
                               file.string(), summary.skippedTiers);
        summary.alignerFiles += aligned.has_value();
        try {
            corpus.hierarchy().writeAnnotation(bundle.id, annotation);
        } catch (const Error& e) {
            throw e.within(file.string());
        }
        summary.items += annotation.items.size();
        summary.links += annotation.links.size();
        summary.newBundles += created;
        ++summary.bundles;
        if (progress) progress(summary.bundles, files.size(), file.string());
    }
    transaction.commit();
    return summary;
}

}  // namespace prosodb::pipeline
