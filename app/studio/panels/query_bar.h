// app/studio/panels/query_bar.h: the EQL line: history, completion of level, attribute and label
// group names, and errors marked at the offending character.
#pragma once

#include <QStringList>
#include <QWidget>

class QCompleter;
class QLabel;
class QLineEdit;
class QStringListModel;

namespace prosodb::studio {

class QueryBar : public QWidget {
    Q_OBJECT
public:
    static constexpr int kHistoryLimit = 200;

    explicit QueryBar(QWidget* parent = nullptr);

    QString text() const;
    void setText(const QString& text);
    // The words completion offers (levels, attributes, groups, EQL's functions), sorted.
    void setVocabulary(QStringList words);
    QStringList vocabulary() const;
    // The completions of the word under the cursor that setVocabulary's words offer.
    QStringList completionsAt(int cursor) const;

    // Marks character `character` (1-based; 0 marks nothing) with a red wavy underline, puts
    // the cursor there and shows the message below the line.
    void showError(const QString& message, int character);
    void clearError();
    int errorCharacter() const { return m_errorCharacter; }
    QString errorText() const;

    // Queries run, oldest first, without repeats in a row.
    const QStringList& history() const { return m_history; }
    // Moves through the history (Up: -1, Down: +1), as the arrow keys do.
    void stepHistory(int direction);

    QLineEdit* lineEdit() const { return m_edit; }

signals:
    // The user pressed Enter or Run; the text is already in the history.
    void queryRequested(const QString& eql);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void submit();
    void updateCompletion();
    void insertCompletion(const QString& word);
    // The start of the identifier that ends at `cursor`.
    int wordStart(int cursor) const;
    void applyErrorFormat();

    QLineEdit* m_edit;
    QLabel* m_error;
    QCompleter* m_completer;
    QStringListModel* m_words;
    QStringList m_history;
    int m_historyPos = 0;
    int m_errorCharacter = 0;
};

}  // namespace prosodb::studio
