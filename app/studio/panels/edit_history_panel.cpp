// app/studio/panels/edit_history_panel.cpp: the edit log as a list.
#include "app/studio/panels/edit_history_panel.h"

#include <QHeaderView>
#include <QTreeWidget>
#include <set>

#include "app/studio/models/corpus_session.h"
#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

enum Column { kId, kTime, kUser, kBundle, kOperation, kChange, kColumns };

QString bundleName(db::Corpus& corpus, schema::RowId id) {
    try {
        const schema::Bundle b = corpus.sessions().bundle(id);
        return QString::fromStdString(b.sessionName + "/" + b.name);
    } catch (const schema::Error&) {
        return EditHistoryPanel::tr("(deleted bundle %1)").arg(id);
    }
}

void showState(QTreeWidgetItem* row, bool undone, const std::string& operation) {
    row->setText(kOperation, QString::fromStdString(operation) +
                                 (undone ? EditHistoryPanel::tr(" (undone)") : QString()));
    for (int c = 0; c < kColumns; ++c)
        row->setForeground(c, undone ? QColor(140, 140, 140) : QColor(20, 20, 20));
    row->setData(kOperation, Qt::UserRole, undone);
}

}  // namespace

EditHistoryPanel::EditHistoryPanel(CorpusSession* session, QWidget* parent)
    : QDockWidget(tr("Edit history"), parent), m_list(new QTreeWidget), m_session(session) {
    setObjectName(QStringLiteral("editHistory"));
    m_list->setRootIsDecorated(false);
    m_list->setUniformRowHeights(true);
    m_list->setHeaderLabels(
        {tr("#"), tr("When (UTC)"), tr("Who"), tr("Bundle"), tr("Edit"), tr("What changed")});
    m_list->header()->setStretchLastSection(true);
    setWidget(m_list);
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible && m_stale) reload();
    });
    if (!session) return;
    // The rows describe the old corpus's log: they go with it, and the new one's are read.
    connect(session, &CorpusSession::aboutToClose, this, [this] {
        m_list->clear();
        m_rows.clear();
    });
    connect(session, &CorpusSession::opened, this, &EditHistoryPanel::refresh);
    refresh();
}

void EditHistoryPanel::refresh() {
    m_stale = true;
    if (isVisible()) reload();
}

void EditHistoryPanel::reload() {
    m_stale = false;
    if (!m_session || !m_session->isOpen()) return;
    db::Corpus& corpus = *m_session->corpus();
    const bool first = m_rows.empty();
    std::set<schema::RowId> present;
    const auto entries = corpus.editLog().entries(std::nullopt, kMaxRows);
    // Newest first: entries come oldest first, so each new one goes to the top.
    for (const schema::EditRecord& e : entries) {
        present.insert(e.id);
        if (auto it = m_rows.find(e.id); it != m_rows.end()) {
            if (it->second->data(kOperation, Qt::UserRole).toBool() != e.undone)
                showState(it->second, e.undone, e.operation);
            continue;
        }
        auto* row = new QTreeWidgetItem;
        row->setText(kId, QString::number(e.id));
        row->setText(kTime, QString::fromStdString(e.time));
        row->setText(kUser, QString::fromStdString(e.user));
        row->setText(kBundle, e.bundleId ? bundleName(corpus, *e.bundleId) : QString());
        row->setText(kChange, QString::fromStdString(db::describeEdit(e)));
        showState(row, e.undone, e.operation);
        m_list->insertTopLevelItem(0, row);
        m_rows[e.id] = row;
    }
    for (auto it = m_rows.begin(); it != m_rows.end();) {
        if (present.count(it->first)) {
            ++it;
            continue;
        }
        delete it->second;
        it = m_rows.erase(it);
    }
    if (first) {
        for (int c = 0; c < kChange; ++c) m_list->resizeColumnToContents(c);
    }
}

}  // namespace prosodb::studio
