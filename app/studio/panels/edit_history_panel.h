// app/studio/panels/edit_history_panel.h: the dock listing the corpus's edit log: who changed what,
// when.
#pragma once

#include <QDockWidget>
#include <QPointer>
#include <map>

#include "schema/session.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace prosodb::studio {

class CorpusSession;

// Newest edit first, at most kMaxRows of them; undone edits (which redo would re-apply) are
// greyed and marked. Read from the session's corpus when one opens and on refresh(), so it
// shows edits made by the CLI or another studio once refreshed; while the dock is hidden,
// refresh() only notes that the list is stale and the reading happens when it is shown. Rows
// already shown are kept, so a refresh after one edit describes only the new entry.
class EditHistoryPanel : public QDockWidget {
    Q_OBJECT
public:
    static constexpr int kMaxRows = 200;

    // Lists the log of `session`'s corpus, whichever is open: the list is cleared when it is
    // about to close and read again (now or when shown) when one opens. A session destroyed
    // before the panel reads as no corpus.
    explicit EditHistoryPanel(CorpusSession* session, QWidget* parent = nullptr);

    // Reads the log again (now or when shown), after an edit.
    void refresh();
    QTreeWidget* list() const { return m_list; }

private:
    void reload();

    QTreeWidget* m_list;
    QPointer<CorpusSession> m_session;
    bool m_stale = false;
    std::map<schema::RowId, QTreeWidgetItem*> m_rows;  // By edit id; owned by m_list.
};

}  // namespace prosodb::studio
