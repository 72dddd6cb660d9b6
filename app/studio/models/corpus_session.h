// app/studio/models/corpus_session.h: the studio's one owner of the open corpus and its query
// engine; widgets reach the corpus through it and learn from its signals when it changes.
#pragma once

#include <QObject>
#include <filesystem>
#include <memory>

namespace prosodb::db {
class Corpus;
namespace eql {
class QueryEngine;
}
}  // namespace prosodb::db

namespace prosodb::studio {

// The open corpus (at most one) of a studio window, and the EQL engine over the same file.
// Ownership rule: only the session opens, replaces and closes the corpus. Widgets keep a
// CorpusSession* (a QPointer where the session may be destroyed first) and look the corpus up
// with corpus() each time they need it, never keeping the db::Corpus* it returns past the
// call; whatever they derived from it they drop on aboutToClose(). Work on another thread
// (BackgroundJob, the compare panel, the coverage chart, the viseme library) does not share
// this connection: it opens its own db::Corpus from path(), since a connection is not shared
// between threads, so replacing the session's corpus never pulls one from under a job.
// GUI thread only.
class CorpusSession : public QObject {
    Q_OBJECT
public:
    explicit CorpusSession(QObject* parent = nullptr);
    // Closes the corpus without aboutToClose(): whoever destroys the session is tearing its
    // observers down too (MainWindow's members go before its child widgets).
    ~CorpusSession() override;

    // Opens `file` (read-write) and its query engine, then replaces the open corpus: emits
    // aboutToClose() while the old one is still open, swaps, then emits opened(). Throws
    // schema::Error when either cannot be opened, leaving the open corpus and engine as they were
    // (and emitting nothing).
    void open(const std::filesystem::path& file);
    // Emits aboutToClose() and closes the corpus; does nothing when none is open.
    void close();
    // Opens the query engine again over the same file, so that levels, attributes and tracks
    // written by another connection (a finished job) are queried. Throws schema::Error when it
    // cannot, keeping the old engine. Does nothing when no corpus is open.
    void reopenEngine();

    bool isOpen() const { return m_corpus != nullptr; }
    // The open corpus, nullptr when none. Valid until the next aboutToClose(); do not keep it.
    db::Corpus* corpus() const { return m_corpus.get(); }
    // The open corpus's engine, nullptr when none; the same validity as corpus().
    db::eql::QueryEngine* engine() const { return m_engine.get(); }
    // The open corpus's file, empty when none: what other threads open their own connection to.
    const std::filesystem::path& path() const { return m_path; }

signals:
    // The open corpus is about to be closed or replaced; corpus() still returns it.
    void aboutToClose();
    // A corpus was opened; corpus() and path() return it.
    void opened();

private:
    std::unique_ptr<db::Corpus> m_corpus;
    std::unique_ptr<db::eql::QueryEngine> m_engine;
    std::filesystem::path m_path;
};

}  // namespace prosodb::studio
