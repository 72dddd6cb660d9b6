// app/studio/edit_history_panel.cpp: the edit log as a list.
#include "app/studio/edit_history_panel.h"

#include <QHeaderView>
#include <QTreeWidget>

#include <map>

#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::studio {

EditHistoryPanel::EditHistoryPanel(QWidget* parent) : QDockWidget(tr("Edit history"), parent), m_list(new QTreeWidget) {
    setObjectName(QStringLiteral("editHistory"));
    m_list->setRootIsDecorated(false);
    m_list->setUniformRowHeights(true);
    m_list->setHeaderLabels({tr("#"), tr("When (UTC)"), tr("Who"), tr("Bundle"), tr("Edit"), tr("What changed")});
    m_list->header()->setStretchLastSection(true);
    setWidget(m_list);
}

void EditHistoryPanel::refresh(db::Corpus* corpus) {
    m_list->clear();
    if (!corpus) return;
    std::map<schema::RowId, QString> bundles;
    QList<QTreeWidgetItem*> rows;
    const auto entries = corpus->editLog().entries(std::nullopt, kMaxRows);
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
        QString bundle;
        if (it->bundleId) {
            auto known = bundles.find(*it->bundleId);
            if (known == bundles.end()) {
                QString name;
                try {
                    const schema::Bundle b = corpus->sessions().bundle(*it->bundleId);
                    name = QString::fromStdString(b.sessionName + "/" + b.name);
                } catch (const schema::Error&) {
                    name = tr("(deleted bundle %1)").arg(*it->bundleId);
                }
                known = bundles.emplace(*it->bundleId, name).first;
            }
            bundle = known->second;
        }
        auto* row = new QTreeWidgetItem(
            {QString::number(it->id), QString::fromStdString(it->time), QString::fromStdString(it->user), bundle,
             QString::fromStdString(it->operation) + (it->undone ? tr(" (undone)") : QString()),
             QString::fromStdString(db::describeEdit(*it))});
        if (it->undone) {
            for (int c = 0; c < row->columnCount(); ++c) row->setForeground(c, QColor(140, 140, 140));
        }
        rows << row;
    }
    m_list->addTopLevelItems(rows);
    for (int c = 0; c < 5; ++c) m_list->resizeColumnToContents(c);
}

}  // namespace prosodb::studio
