// app/pipeline/import_audio.cpp: check, hash, then store audio bundles.
#include "app/pipeline/import_audio.h"

#include <set>
#include <system_error>

#include <fmt/format.h>

#include "app/pipeline/media_check.h"
#include "db/session_store.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

namespace {

struct Prepared {
    fs::path file;
    schema::Bundle bundle;
    std::vector<std::uint8_t> bytes;  // Only when embedding.
};

Prepared prepare(const fs::path& file, const fs::path& root, bool embed) {
    Prepared p;
    p.file = file;
    p.bundle = bundleFromMedia(file, root, embed, p.bytes);
    p.bundle.name = file.stem().string();
    return p;
}

schema::RowId sessionFor(db::Corpus& corpus, const AudioImportOptions& options) {
    db::SessionStore& sessions = corpus.sessions();
    const std::string where = "session " + options.session;
    if (auto existing = sessions.findSession(options.session)) {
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
    return sessions.addSession(s);
}

}  // namespace

std::vector<schema::Bundle> importAudio(db::Corpus& corpus,
                                        const std::vector<fs::path>& files,
                                        const AudioImportOptions& options,
                                        const ImportProgress& progress) {
    if (files.empty()) throw Error(ErrorKind::kInvalidArgument, "import audio", "no files given");
    if (options.session.empty())
        throw Error(ErrorKind::kInvalidArgument, "import audio", "session name is empty");
    std::vector<Prepared> prepared;
    std::set<std::string> names;
    for (const fs::path& file : files) {
        prepared.push_back(prepare(file, corpus.mediaRoot(), options.embed));
        if (!names.insert(prepared.back().bundle.name).second) {
            throw Error(ErrorKind::kConflict, file.string(),
                        fmt::format("another file given also makes bundle {}",
                                    prepared.back().bundle.name));
        }
    }
    db::Transaction transaction = corpus.transaction();
    const schema::RowId sessionId = sessionFor(corpus, options);
    std::vector<schema::Bundle> stored;
    for (std::size_t i = 0; i < prepared.size(); ++i) {
        Prepared& p = prepared[i];
        p.bundle.sessionId = sessionId;
        try {
            p.bundle.id = corpus.sessions().addBundle(p.bundle, p.bytes);
        } catch (const Error& e) {
            throw e.within(p.file.string());
        }
        p.bundle.sessionName = options.session;
        stored.push_back(p.bundle);
        if (progress) progress(i + 1, prepared.size(), p.file);
    }
    transaction.commit();
    return stored;
}

}  // namespace prosodb::pipeline
