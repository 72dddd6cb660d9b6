// app/studio/panels/bundle_notes_panel.h: the dock with the open bundle's annotation work: its
// annotator, status and comments, edited in place.
#pragma once

#include <QDockWidget>
#include <QPointer>
#include <functional>
#include <optional>

#include "schema/bundle_list.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace prosodb::studio {

class CorpusSession;

// Shows the bundle given to setBundle: the annotator (an editable list of the corpus's
// annotators; an empty entry assigns it to nobody), the status, and its comments (time, author,
// position, text; oldest first). Changes are written at once through db::BundleListStore, each
// in its own transaction, and announced by workChanged. New comments carry `author` and, when
// "At the cursor" is checked, the position given to setPosition.
class BundleNotesPanel : public QDockWidget {
    Q_OBJECT
public:
    // The corpus is `session`'s, whichever is open; comments are signed `author`.
    BundleNotesPanel(CorpusSession* session, QString author, QWidget* parent = nullptr);

    // The bundle shown (0: none, the panel is disabled).
    void setBundle(schema::RowId bundleId);
    schema::RowId bundle() const { return m_bundle; }
    // Where a new comment points, in seconds of the bundle (the signal view's cursor).
    void setPosition(std::optional<double> seconds);

    // What a person does in the panel, callable from tests; each returns false (with the
    // reason in message()) when the store refuses, and the corpus is unchanged then.
    bool assign(const QString& annotator);
    bool setStatus(schema::BundleStatus status);
    bool addComment(const QString& text, bool atPosition = false);
    bool removeComment(int row);

    int commentCount() const;
    QTreeWidget* comments() const { return m_comments; }
    QString message() const;

signals:
    // The bundle's annotator, status or comments changed.
    void workChanged(prosodb::schema::RowId bundleId);

private:
    void reload();
    bool write(const std::function<void()>& change);

    QPointer<CorpusSession> m_session;
    QString m_author;
    schema::RowId m_bundle = 0;
    std::optional<double> m_position;
    QLabel* m_title;
    QComboBox* m_annotator;
    QComboBox* m_status;
    QTreeWidget* m_comments;
    QLineEdit* m_text;
    QPushButton* m_add;
    QPushButton* m_remove;
    QLabel* m_message;
};

}  // namespace prosodb::studio
