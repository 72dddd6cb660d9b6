// app/studio/models/corpus_session.cpp: opening, replacing and closing the studio's corpus.
#include "app/studio/models/corpus_session.h"

#include "db/corpus.h"
#include "db/eql/query_engine.h"

namespace prosodb::studio {

CorpusSession::CorpusSession(QObject* parent) : QObject(parent) {}

CorpusSession::~CorpusSession() = default;

void CorpusSession::open(const std::filesystem::path& file) {
    // Both first: a corpus that cannot be opened leaves the open one, and its observers, alone.
    auto corpus = std::make_unique<db::Corpus>(db::Corpus::open(file));
    auto engine = std::make_unique<db::eql::QueryEngine>(file);
    close();
    m_engine = std::move(engine);
    m_corpus = std::move(corpus);
    m_path = m_corpus->path();
    emit opened();
}

void CorpusSession::close() {
    if (!m_corpus) return;
    emit aboutToClose();
    m_engine.reset();
    m_corpus.reset();
    m_path.clear();
}

void CorpusSession::reopenEngine() {
    if (!m_corpus) return;
    m_engine = std::make_unique<db::eql::QueryEngine>(m_corpus->path());
}

}  // namespace prosodb::studio
