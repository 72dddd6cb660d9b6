// app/studio/panels/edit_history_panel.h: the dock listing the corpus's edit log: who changed what, when.
#pragma once

#include <QDockWidget>

#include <map>

#include "schema/session.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

// Newest edit first, at most kMaxRows of them; undone edits (which redo would re-apply) are
// greyed and marked. Read from the store on setCorpus() and refresh(), so it shows edits made by the CLI or
// another studio once refreshed; while the dock is hidden, refresh() only notes that the list
// is stale and the reading happens when it is shown. Rows already shown are kept, so a refresh
// after one edit describes only the new entry.
class EditHistoryPanel : public QDockWidget {
    Q_OBJECT
public:
    static constexpr int kMaxRows = 200;

    explicit EditHistoryPanel(QWidget* parent = nullptr);

    // The corpus whose log is listed (nullptr: none); it must outlive the panel or be replaced
    // by another call. Clears the list and reads the log (now or when shown).
    void setCorpus(db::Corpus* corpus);
    // Reads the log again (now or when shown), after an edit.
    void refresh();
    QTreeWidget* list() const { return m_list; }

private:
    void reload();

    QTreeWidget* m_list;
    db::Corpus* m_corpus = nullptr;
    bool m_stale = false;
    std::map<schema::RowId, QTreeWidgetItem*> m_rows;  // By edit id; owned by m_list.
};

}  // namespace prosodb::studio
