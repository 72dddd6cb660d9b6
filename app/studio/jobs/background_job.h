// app/studio/jobs/background_job.h: long work (analyse, import, fit) off the UI thread, with
// progress and cancel.
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>

class QThread;

namespace prosodb::studio {

// What a job's work calls after each step: (done, total, what). It throws JobCancelled once
// cancel() was asked for, so the work stops there and its transaction rolls back.
using JobProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

// `message`, when not empty, replaces the job's "cancelled; the corpus is as it was": for work
// that commits step by step and stops between steps, it says what was written.
struct JobCancelled {
    QString message;
};

// One job at a time per object. The work runs on its own thread and must open its own
// db::Corpus (a Corpus is not shared between threads); its result message or the
// schema::Error it throws comes back through finished().
class BackgroundJob : public QObject {
    Q_OBJECT
public:
    using Work = std::function<QString(const JobProgress&)>;
    // Work that also watches the cancel flag itself, between steps that progress does not
    // separate (a pipeline function taking a `const std::atomic<bool>* cancel`).
    using CancellableWork = std::function<QString(const JobProgress&, const std::atomic<bool>&)>;

    explicit BackgroundJob(QObject* parent = nullptr);
    ~BackgroundJob() override;  // Cancels and waits for a running job.

    // false when a job is already running.
    bool start(const QString& title, Work work);
    bool start(const QString& title, CancellableWork work);
    void cancel();
    bool running() const;
    const QString& title() const { return m_title; }
    // Blocks until the running job ends (for tests and shutdown); true when it did in time.
    bool wait(int timeoutMs);
    // wait(), then delivers the finished() signal queued to `receiver`'s thread, so that its slot
    // has run on return; true when the job ended in time.
    bool waitAndDeliver(int timeoutMs, QObject* receiver);

signals:
    void progress(int done, int total, const QString& what);
    // ok false: failed or cancelled (then `cancelled` is true); message says which and why:
    // the summary the work returned, or the error's "where: message".
    void finished(bool ok, const QString& message, bool cancelled);

private:
    QString m_title;
    QThread* m_thread = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancel;
};

}  // namespace prosodb::studio
