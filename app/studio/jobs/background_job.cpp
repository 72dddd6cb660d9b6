// app/studio/jobs/background_job.cpp: the worker thread and its hand-back to the UI thread.
#include "app/studio/jobs/background_job.h"

#include <QCoreApplication>
#include <QThread>

#include "schema/error.h"

namespace prosodb::studio {

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
    cancel();
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
}

bool BackgroundJob::running() const {
    return m_thread && !m_thread->isFinished();
}

bool BackgroundJob::start(const QString& title, Work work) {
    return start(title,
                 [work = std::move(work)](const JobProgress& progress, const std::atomic<bool>&) {
                     return work(progress);
                 });
}

bool BackgroundJob::start(const QString& title, CancellableWork work) {
    if (running()) return false;
    delete m_thread;
    m_title = title;
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto cancel = m_cancel;
    m_thread = QThread::create([this, cancel, work = std::move(work)] {
        const JobProgress progress = [this, cancel](std::size_t done, std::size_t total,
                                                    const std::string& what) {
            if (cancel->load()) throw JobCancelled{};
            emit this->progress(static_cast<int>(done), static_cast<int>(total),
                                QString::fromStdString(what));
        };
        bool ok = false, cancelled = false;
        QString message;
        try {
            if (cancel->load()) throw JobCancelled{};
            message = work(progress, *cancel);
            ok = true;
        } catch (const JobCancelled& c) {
            cancelled = true;
            message = c.message.isEmpty()
                          ? tr("%1: cancelled; the corpus is as it was").arg(m_title)
                          : c.message;
        } catch (const schema::Error& e) {
            message = QString::fromStdString(e.where() + ": " + e.message());
        } catch (const std::exception& e) {
            message = QString::fromUtf8(e.what());
        }
        emit finished(ok, message, cancelled);
    });
    m_thread->start();
    return true;
}

void BackgroundJob::cancel() {
    if (m_cancel) m_cancel->store(true);
}

bool BackgroundJob::wait(int timeoutMs) {
    return !m_thread || m_thread->wait(QDeadlineTimer(timeoutMs));
}

bool BackgroundJob::waitAndDeliver(int timeoutMs, QObject* receiver) {
    if (!wait(timeoutMs)) return false;
    QCoreApplication::sendPostedEvents(receiver);
    return true;
}

}  // namespace prosodb::studio
