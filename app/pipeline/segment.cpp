// app/pipeline/segment.cpp: prompts matched to bundles, Festival run once, bundles aligned on
// worker threads and written one transaction each.
#include "app/pipeline/segment.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <system_error>
#include <variant>

#include <fmt/format.h>
#include <stdlib.h>

#include "app/analysis/phoneme_coverage.h"
#include "app/pipeline/analyse.h"
#include "app/pipeline/festival_run.h"
#include "app/pipeline/media_check.h"
#include "app/platform/ordered_parallel.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "importers/cmu_dictionary.h"
#include "importers/sphinx_model.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

struct SegmentTask {
    schema::Bundle bundle;
    std::string label;  // "session/bundle".
    const importers::Prompt* prompt = nullptr;
    fs::path media;                   // Empty when embedded.
    std::vector<std::uint8_t> bytes;  // Embedded media.
    std::size_t text = 0;             // Index into the texts Festival speaks.
};

// A scratch folder for Festival's waves, removed with everything in it.
class SegmentScratch {
public:
    SegmentScratch() {
        std::string pattern = (fs::temp_directory_path() / "prosodb-segment-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw Error(ErrorKind::kIo, pattern, "cannot create a scratch folder");
        m_dir = pattern;
    }
    ~SegmentScratch() {
        std::error_code ec;
        fs::remove_all(m_dir, ec);
    }
    SegmentScratch(const SegmentScratch&) = delete;
    SegmentScratch& operator=(const SegmentScratch&) = delete;
    const fs::path& dir() const { return m_dir; }

private:
    fs::path m_dir;
};

struct SegmentCancelled {};

std::string lowerWord(std::string_view word) {
    std::string out(word);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Words of the prompts as Festival's tokeniser would mostly give them: letters and
// apostrophes, lower case. Used only to pick the user lexicon's entries worth handing over.
std::set<std::string> promptWords(const std::vector<std::string>& texts) {
    std::set<std::string> words;
    for (const std::string& text : texts) {
        std::string word;
        for (const char c : text + " ") {
            if (std::isalpha(static_cast<unsigned char>(c)) || c == '\'') {
                word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            } else if (!word.empty()) {
                words.insert(word);
                word.clear();
            }
        }
    }
    return words;
}

std::string handEditsReason(const std::vector<schema::EditRecord>& edits) {
    const schema::EditRecord& last = edits.back();
    return fmt::format(
        "has {} hand edit{} in the edit log (the last, {}, by {} at {}); give --replace "
        "--force to discard them",
        edits.size(), edits.size() == 1 ? "" : "s", last.operation, last.user, last.time);
}

std::vector<SegmentTask> matchPrompts(db::Corpus& corpus,
                                      const SegmentOptions& options,
                                      SegmentSummary& summary) {
    std::optional<std::regex> pattern;
    if (!options.bundlePattern.empty()) {
        try {
            pattern.emplace(options.bundlePattern);
        } catch (const std::regex_error& e) {
            throw Error(ErrorKind::kInvalidArgument, "--bundle " + options.bundlePattern,
                        fmt::format("is not a regular expression: {}", e.what()));
        }
    }
    std::multimap<std::string, schema::Bundle> byName;
    for (schema::Bundle& b : corpus.sessions().bundles()) byName.emplace(b.name, std::move(b));
    std::vector<SegmentTask> tasks;
    for (const importers::Prompt& prompt : options.prompts) {
        const std::size_t slash = prompt.bundle.find('/');
        const std::string name =
            slash == std::string::npos ? prompt.bundle : prompt.bundle.substr(slash + 1);
        const std::string session =
            slash == std::string::npos ? "" : prompt.bundle.substr(0, slash);
        bool found = false;
        const auto [first, last] = byName.equal_range(name);
        for (auto it = first; it != last; ++it) {
            if (!session.empty() && it->second.sessionName != session) continue;
            found = true;
            SegmentTask task;
            task.bundle = it->second;
            task.label = task.bundle.sessionName + "/" + task.bundle.name;
            task.prompt = &prompt;
            if (pattern && !std::regex_search(task.label, *pattern)) continue;
            tasks.push_back(std::move(task));
        }
        if (!found && (!pattern || std::regex_search(prompt.bundle, *pattern))) {
            summary.failed.push_back({prompt.bundle, fmt::format("{}: the corpus has no bundle {}",
                                                                 prompt.where, prompt.bundle)});
        }
    }
    return tasks;
}

// Refusals that need no audio; what passes gets its media located.
std::vector<SegmentTask> checkTasks(db::Corpus& corpus,
                                    std::vector<SegmentTask> tasks,
                                    const SegmentOptions& options,
                                    SegmentSummary& summary) {
    std::vector<SegmentTask> kept;
    for (SegmentTask& task : tasks) {
        const auto fail = [&](std::string reason) {
            summary.failed.push_back({task.label, std::move(reason)});
        };
        if (task.prompt->text.empty()) {
            fail(fmt::format("{}: the prompt is empty", task.prompt->where));
            continue;
        }
        std::int64_t items = 0;
        for (const db::LevelCount& c : corpus.hierarchy().itemCounts(task.bundle.id))
            items += c.items;
        std::vector<schema::EditRecord> edits;
        for (schema::EditRecord& e : corpus.editLog().entries(task.bundle.id))
            if (!e.undone) edits.push_back(std::move(e));
        if (items > 0 && !options.replace) {
            fail(fmt::format("has {} items already; give --replace to segment it again", items));
            continue;
        }
        if (!edits.empty() && !options.force) {
            fail(handEditsReason(edits));
            continue;
        }
        if (task.bundle.media.embedded) {
            task.bytes = corpus.sessions().embeddedMedia(task.bundle.id);
        } else {
            const MediaStatus media = checkMedia(corpus, task.bundle, false);
            if (media.state != MediaState::kOk) {
                fail(media.message);
                continue;
            }
            task.media = media.file;
        }
        kept.push_back(std::move(task));
    }
    return kept;
}

std::vector<importers::FestivalLexiconEntry> lexiconForFestival(
    const importers::CmuDictionary* lexicon, const std::set<std::string>& words) {
    std::vector<importers::FestivalLexiconEntry> entries;
    if (!lexicon) return entries;
    for (const std::string& word : words) {
        const auto found = lexicon->lookup(word);
        if (!found.empty()) entries.push_back({word, found.front()->syllables});
    }
    return entries;
}

struct AlignedBundle {
    schema::Annotation annotation;
    SegmentedBundle report;
};

AlignedBundle alignTask(SegmentTask& task,
                        const importers::FestivalUtterance& utterance,
                        const fs::path& festivalWave,
                        const SegmentOptions& options,
                        const schema::AcousticModel* model) {
    const dsp::Sound recording = loadMediaSound(task.media, task.bytes, task.bundle.id);
    const RetimedUtterance retimed = retimeUtterance(utterance, recording, options.aligner, model,
                                                     festivalWave, options.pauseRefinementDb);
    AlignedBundle out;
    out.annotation = importers::festivalAnnotation(retimed.utterance, task.label);
    out.report.bundle = task.label;
    std::size_t segment = 0;
    double confidenceSum = 0.0;
    std::size_t boundaries = 0;
    for (schema::Item& item : out.annotation.items) {
        if (item.level == "Word") ++out.report.words;
        if (item.level != "Phonetic") continue;
        const bool pause = item.labels.front().value == "pau";
        ++(pause ? out.report.pauses : out.report.phones);
        item.confidence = retimed.startConfidence[segment++];
        if (item.confidence) {
            confidenceSum += *item.confidence;
            ++boundaries;
            if (*item.confidence < 0.5) ++out.report.lowConfidence;
        }
    }
    out.report.meanConfidence = boundaries ? confidenceSum / static_cast<double>(boundaries) : 1.0;
    return out;
}

}  // namespace

SegmentSummary segmentBundles(db::Corpus& corpus,
                              const SegmentOptions& options,
                              const SegmentProgress& progress,
                              const std::atomic<bool>* cancel) {
    if (options.prompts.empty())
        throw Error(ErrorKind::kInvalidArgument, "segment", "no prompts were given");
    if (!(options.pauseRefinementDb >= 0 && options.pauseRefinementDb <= 100))
        throw Error(ErrorKind::kInvalidArgument,
                    fmt::format("--pause-refinement {}", options.pauseRefinementDb),
                    "is outside [0, 100] dB");
    if (options.jobs < 1)
        throw Error(ErrorKind::kInvalidArgument, fmt::format("--jobs {}", options.jobs),
                    "must be at least 1");
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    requireThesisLevels(def, "segment");
    SegmentSummary summary;
    std::vector<SegmentTask> tasks =
        checkTasks(corpus, matchPrompts(corpus, options, summary), options, summary);
    if (tasks.empty()) return summary;

    std::optional<schema::AcousticModel> model;
    if (options.aligner == AlignerKind::kHmm) {
        fs::path dir = options.model;
        if (dir.empty()) {
            const auto found = importers::findSphinxModel();
            if (!found)
                throw Error(ErrorKind::kNotFound, "the HMM aligner's acoustic model",
                            "is not installed (apt install pocketsphinx-en-us, or set "
                            "PROSODB_SPHINX_MODEL)");
            dir = *found;
        }
        model = importers::readSphinxModel(dir);
    }
    const fs::path festival = requireFestival(options.festival);
    const fs::path dictionaryPath =
        options.dictionary.empty() ? analysis::defaultCmuDictionaryPath() : options.dictionary;
    const importers::CmuDictionary dictionary = importers::CmuDictionary::read(dictionaryPath);
    std::optional<importers::CmuDictionary> lexicon;
    if (!options.lexicon.empty()) lexicon = importers::CmuDictionary::read(options.lexicon);

    // Festival speaks each distinct prompt once.
    std::vector<std::string> texts;
    std::map<std::string, std::size_t> textIndex;
    for (SegmentTask& task : tasks) {
        const auto [it, added] = textIndex.emplace(task.prompt->text, texts.size());
        if (added) texts.push_back(task.prompt->text);
        task.text = it->second;
    }
    importers::FestivalControls controls;
    controls.lexicon = lexiconForFestival(lexicon ? &*lexicon : nullptr, promptWords(texts));
    SegmentScratch scratch;
    const FestivalRun run = runFestival(festival, texts, controls, scratch.dir());
    std::set<std::string> lts;
    for (const importers::FestivalUtterance& u : run.utterances) {
        for (const importers::FestivalWord& w : u.words) {
            const bool inLexicon = lexicon && !lexicon->lookup(w.name).empty();
            if (!inLexicon && dictionary.lookup(w.name).empty()) lts.insert(lowerWord(w.name));
        }
    }
    summary.lettersToSound.assign(lts.begin(), lts.end());

    using Prepared = std::variant<AlignedBundle, std::string>;
    const schema::AcousticModel* modelPtr = model ? &*model : nullptr;
    try {
        platform::orderedParallel<Prepared>(
            tasks.size(), static_cast<std::size_t>(options.jobs),
            static_cast<std::size_t>(options.jobs) * 2,
            [&](std::size_t i) -> Prepared {
                SegmentTask& task = tasks[i];
                try {
                    return alignTask(task, run.utterances[task.text], run.waves[task.text], options,
                                     modelPtr);
                } catch (const Error& e) {
                    return std::string(e.what());
                }
            },
            [&](std::size_t i, Prepared prepared) {
                if (cancel && cancel->load()) throw SegmentCancelled{};
                const SegmentTask& task = tasks[i];
                if (auto* reason = std::get_if<std::string>(&prepared)) {
                    summary.failed.push_back({task.label, *reason});
                } else {
                    AlignedBundle& aligned = std::get<AlignedBundle>(prepared);
                    keepKnownAttributes(aligned.annotation, def);
                    try {
                        db::Transaction transaction = corpus.transaction();
                        corpus.hierarchy().writeAnnotation(task.bundle.id, aligned.annotation);
                        corpus.sessions().setPrompt(task.bundle.id, task.prompt->text);
                        transaction.commit();
                        summary.segmented.push_back(aligned.report);
                    } catch (const Error& e) {
                        summary.failed.push_back({task.label, e.what()});
                    }
                }
                if (progress) progress(i + 1, tasks.size(), task.label);
            });
    } catch (const SegmentCancelled&) {
    }
    return summary;
}

}  // namespace prosodb::pipeline
