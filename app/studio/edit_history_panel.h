// app/studio/edit_history_panel.h: the dock listing the corpus's edit log: who changed what, when.
#pragma once

#include <QDockWidget>

class QTreeWidget;

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

// Newest edit first, at most kMaxRows of them; undone edits (which redo would re-apply) are
// greyed and marked. Read from the store on refresh() only, so it shows edits made by the CLI
// or another studio once refreshed.
class EditHistoryPanel : public QDockWidget {
    Q_OBJECT
public:
    static constexpr int kMaxRows = 500;

    explicit EditHistoryPanel(QWidget* parent = nullptr);

    // Reads the log again; nullptr empties the list.
    void refresh(db::Corpus* corpus);
    QTreeWidget* list() const { return m_list; }

private:
    QTreeWidget* m_list;
};

}  // namespace prosodb::studio
