// app/pipeline/import_festival.cpp: run Festival once over all lines, then store waves and
// hierarchies in one transaction.
#include "app/pipeline/import_festival.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/festival_run.h"
#include "app/pipeline/media_check.h"
#include "db/hierarchy_store.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "importers/audio_file.h"
#include "importers/festival_utterance.h"
#include "importers/file_hash.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

std::string readText(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec))
        throw Error(ErrorKind::kNotFound, file.string(), "no such text file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(ErrorKind::kIo, file.string(), "cannot be opened for reading");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<FestivalText> sourceLines(const std::vector<fs::path>& files) {
    std::vector<FestivalText> out;
    for (const fs::path& file : files) {
        const std::string text = readText(file);
        std::istringstream in(text);
        std::string line;
        for (std::size_t n = 1; std::getline(in, line); ++n) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            const std::size_t first = line.find_first_not_of(" \t");
            if (first == std::string::npos || line[first] == '#') continue;
            out.push_back({fmt::format("{}_{:03}", file.stem().string(), n), line.substr(first),
                           fmt::format("{}:{}", file.string(), n)});
        }
    }
    if (out.empty())
        throw Error(ErrorKind::kInvalidArgument, "import festival",
                    "the text files have no lines to synthesise");
    return out;
}

void checkTexts(const std::vector<FestivalText>& texts) {
    if (texts.empty())
        throw Error(ErrorKind::kInvalidArgument, "import festival", "no utterances to synthesise");
    std::set<std::string> names;
    for (const FestivalText& t : texts) {
        const std::string where = t.where.empty() ? "bundle " + t.bundle : t.where;
        if (t.bundle.empty()) throw Error(ErrorKind::kInvalidArgument, where, "empty bundle name");
        if (t.text.find_first_not_of(" \t") == std::string::npos)
            throw Error(ErrorKind::kInvalidArgument, where, "empty text");
        if (!names.insert(t.bundle).second)
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("another utterance also makes bundle {}", t.bundle));
    }
}

schema::RowId festivalSessionFor(db::Corpus& corpus, const FestivalImportOptions& options) {
    const std::string where = "session " + options.session;
    if (auto existing = corpus.sessions().findSession(options.session)) {
        if (!options.speaker.empty() && existing->speakerName != options.speaker) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("exists with speaker '{}'; --speaker {} contradicts it",
                                    existing->speakerName, options.speaker));
        }
        if (!options.condition.empty() && existing->condition != options.condition) {
            throw Error(ErrorKind::kConflict, where,
                        fmt::format("exists with condition '{}'; --condition {} contradicts it",
                                    existing->condition, options.condition));
        }
        return existing->id;
    }
    schema::Session s;
    s.name = options.session;
    s.speakerName = options.speaker;
    s.condition = options.condition.empty() ? "normal" : options.condition;
    return corpus.sessions().addSession(s);
}

// A scratch folder beside the final waves (so they can be renamed into place), removed on exit,
// and the final waves, removed unless the import commits.
class Staging {
public:
    explicit Staging(const fs::path& parent) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec)
            throw Error(ErrorKind::kIo, parent.string(),
                        "cannot create the folder: " + ec.message());
        std::string pattern = (parent / ".prosodb-festival-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw Error(ErrorKind::kIo, parent.string(), "cannot create a scratch folder");
        m_dir = pattern;
    }
    ~Staging() {
        std::error_code ec;
        fs::remove_all(m_dir, ec);
        if (!m_committed) {
            for (const fs::path& f : m_placed) fs::remove(f, ec);
        }
    }
    Staging(const Staging&) = delete;
    Staging& operator=(const Staging&) = delete;

    const fs::path& dir() const { return m_dir; }
    void place(const fs::path& from, const fs::path& to) {
        std::error_code ec;
        fs::rename(from, to, ec);
        if (ec)
            throw Error(ErrorKind::kIo, to.string(),
                        "cannot move the wave into place: " + ec.message());
        m_placed.push_back(to);
    }
    void commit() { m_committed = true; }

private:
    fs::path m_dir;
    std::vector<fs::path> m_placed;
    bool m_committed = false;
};

std::size_t clippedSamples(const fs::path& wave) {
    const schema::AudioData audio = importers::readAudio(wave);
    std::size_t n = 0;
    // Festival's rescale clamps to ±32766, one short of 16-bit full scale.
    for (float x : audio.samples) n += std::fabs(x) >= 32766.0f / 32768.0f;
    return n;
}

}  // namespace

FestivalImportSummary importFestival(db::Corpus& corpus,
                                     const std::vector<fs::path>& textFiles,
                                     const FestivalImportOptions& options,
                                     const FestivalProgress& progress) {
    return importFestival(corpus, sourceLines(textFiles), options, progress);
}

FestivalImportSummary importFestival(db::Corpus& corpus,
                                     const std::vector<FestivalText>& lines,
                                     const FestivalImportOptions& options,
                                     const FestivalProgress& progress) {
    if (options.session.empty())
        throw Error(ErrorKind::kInvalidArgument, "import festival", "session name is empty");
    importers::validateFestivalControls(options.controls);
    checkTexts(lines);
    const schema::HierarchyDef def = corpus.hierarchy().definitions();
    requireThesisLevels(def, "import festival");
    for (const FestivalText& line : lines) {
        if (corpus.sessions().findBundle(options.session, line.bundle)) {
            throw Error(
                ErrorKind::kConflict, line.where,
                fmt::format("session {} already has bundle {}", options.session, line.bundle));
        }
    }
    const fs::path festival = requireFestival(options.festival);
    FestivalImportSummary summary;
    const fs::path mediaDir =
        options.mediaDir.empty()
            ? corpus.mediaRoot() / (corpus.path().stem().string() + "_festival") / options.session
            : options.mediaDir;
    std::vector<fs::path> finalWaves;
    if (!options.embed) {
        summary.mediaDir = mediaDir;
        for (const FestivalText& line : lines) {
            finalWaves.push_back(mediaDir / (line.bundle + ".wav"));
            std::error_code ec;
            if (fs::exists(finalWaves.back(), ec)) {
                throw Error(ErrorKind::kConflict, finalWaves.back().string(),
                            "exists already; remove it or choose another --media-dir");
            }
        }
    }
    Staging staging(options.embed ? fs::temp_directory_path() : mediaDir);
    std::vector<std::string> texts;
    for (const FestivalText& line : lines) texts.push_back(line.text);
    if (progress) progress(0, lines.size(), "festival");
    const FestivalRun run = runFestival(festival, texts, options.controls, staging.dir());
    const std::vector<importers::FestivalUtterance>& utterances = run.utterances;

    db::Transaction transaction = corpus.transaction();
    const schema::RowId session = festivalSessionFor(corpus, options);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const FestivalText& line = lines[i];
        const fs::path& wave = run.waves[i];
        schema::Annotation annotation = importers::festivalAnnotation(utterances[i], line.where);
        keepKnownAttributes(annotation, def);
        const schema::AudioInfo info = importers::readAudioInfo(wave);
        if (std::llround(info.sampleRate) != std::llround(utterances[i].sampleRate) ||
            info.frames != utterances[i].samples) {
            throw Error(
                ErrorKind::kIo, line.where,
                fmt::format(
                    "Festival's wave ({} samples at {} Hz) is not the one it timed ({} at {} Hz)",
                    info.frames, info.sampleRate, utterances[i].samples, utterances[i].sampleRate));
        }
        summary.clippedSamples += clippedSamples(wave);
        schema::Bundle b;
        b.sessionId = session;
        b.name = line.bundle;
        b.sampleRate = info.sampleRate;
        b.samples = info.frames;
        b.channels = info.channels;
        b.media.format = info.format;
        b.media.embedded = options.embed;
        std::vector<std::uint8_t> bytes;
        if (options.embed) {
            bytes = importers::readFileBytes(wave);
            b.media.size = static_cast<std::int64_t>(bytes.size());
            b.media.sha256 = importers::sha256(bytes);
        } else {
            staging.place(wave, finalWaves[i]);
            b.media.size = static_cast<std::int64_t>(fs::file_size(finalWaves[i]));
            b.media.sha256 = importers::sha256File(finalWaves[i]);
            b.media.path = corpusMediaPath(finalWaves[i], corpus.mediaRoot());
        }
        try {
            b.id = corpus.sessions().addBundle(b, bytes);
            corpus.hierarchy().writeAnnotation(b.id, annotation);
        } catch (const Error& e) {
            throw e.within(line.where);
        }
        summary.bundles.push_back(line.bundle);
        summary.items += annotation.items.size();
        summary.links += annotation.links.size();
        if (progress) progress(i + 1, lines.size(), line.bundle);
    }
    transaction.commit();
    staging.commit();
    return summary;
}

}  // namespace prosodb::pipeline
